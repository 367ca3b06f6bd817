#include "tools/output_folder.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <string_view>
#include <vector>

#include "tools/cli_flags.h"

namespace corridor::tools {

namespace {

// Every name a subcommand writes into its --out folder; a study's top views are top_*.png.
const std::set<std::string> kResultNames = {"trials.jsonl",    "trials.journal.jsonl",
                                            "summary.csv",     "report.md",
                                            "study.json",      "timing.json",
                                            "sweep.png",       "trial.json",
                                            "trajectory.csv",  "top.png",
                                            "chase.png",       "depth.png",
                                            "preview.png",     "cloud.pcd",
                                            "stats.txt",       "panel.png",
                                            "nav.json",        "nav.jsonl",
                                            "sweep.svg",       "sweep.pdf",
                                            "success_map.png", "success_map.svg",
                                            "success_map.pdf"};

bool isResultName(std::string name) {
  // writeFileAtomically's NAME.partial, left behind by a crash, is that result cut short.
  constexpr std::string_view kPartial = ".partial";
  if (name.ends_with(kPartial)) name.resize(name.size() - kPartial.size());
  const bool top_view = name.starts_with("top_") && name.ends_with(".png");
  const bool trial_bag = name.starts_with("bag_") && name.ends_with(".bag");
  const bool trial_video = name.starts_with("video_") && name.ends_with(".mp4");
  return top_view || trial_bag || trial_video || kResultNames.count(name) != 0;
}

// The result files in `dir`, sorted; none when it does not exist.
std::vector<std::string> resultFilesIn(const std::filesystem::path& dir) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory(ec) && isResultName(name)) files.push_back(name);
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

int createOutputFolder(const std::string& dir, std::ostream& errors) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    errors << "corridor-sim: --out: " << dir << ": is a file, not a folder\n";
    return kBadInput;
  }
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec)) {
    errors << "corridor-sim: --out: " << dir
           << ": cannot create the folder: " << (ec ? ec.message() : "it is not a folder") << '\n';
    return kIoFailure;
  }
  return 0;
}

int prepareResultFolder(const std::string& dir, bool overwrite, std::ostream& errors) {
  const std::vector<std::string> files = resultFilesIn(dir);
  if (!files.empty() && !overwrite) {
    // One line however many top views a study drew: the first few names, then a count.
    constexpr std::size_t kNamed = 6;
    std::string names;
    for (std::size_t i = 0; i < std::min(files.size(), kNamed); ++i)
      names += (i == 0 ? "" : ", ") + files[i];
    if (files.size() > kNamed) names += " and " + std::to_string(files.size() - kNamed) + " more";
    errors << "corridor-sim: --out: '" << dir << "' already holds results (" << names
           << "); pass --overwrite to replace them\n";
    return kBadInput;
  }
  for (const auto& name : files) {
    std::error_code ec;
    std::filesystem::remove(std::filesystem::path(dir) / name, ec);
    if (ec) {
      errors << "corridor-sim: --out: " << dir << "/" << name
             << ": cannot remove it to overwrite it: " << ec.message() << '\n';
      return kIoFailure;
    }
  }
  return createOutputFolder(dir, errors);
}

bool outputFileWritable(const std::string& what, const std::string& path, bool overwrite,
                        std::ostream& errors) {
  namespace fs = std::filesystem;
  const fs::path file(path);
  const fs::path parent = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::error_code ec;
  if (fs::is_directory(file, ec)) {
    errors << "corridor-sim: " << what << " " << path << ": is a folder, not a file\n";
    return false;
  }
  if (!fs::is_directory(parent, ec)) {
    errors << "corridor-sim: " << what << " " << path << ": no folder " << parent.string() << '\n';
    return false;
  }
  if (fs::exists(file, ec) && !overwrite) {
    errors << "corridor-sim: " << what << " " << path
           << ": the file exists (--overwrite replaces it)\n";
    return false;
  }
  return true;
}

}  // namespace corridor::tools
