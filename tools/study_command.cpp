#include "tools/study_command.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "sim/render/gl_canvas.h"
#include "sim/render/trial_views.h"
#include "sim/spec_error.h"
#include "sim/study.h"
#include "sim/study_merge.h"
#include "sim/study_report.h"
#include "sim/trial_record_json.h"
#include "tools/output_folder.h"

namespace corridor::tools {

namespace {

// What merge needs to rebuild the report: the study's name, its conditions in order, the paper,
// and the study file (absolute), to draw the top views again over all the merged trials.
struct StudyMeta {
  std::string name;
  std::vector<std::string> conditions;
  std::map<std::string, sim::PaperCount> paper;
  std::string study_file;
};

std::string metaJson(const StudyMeta& meta) {
  nlohmann::ordered_json j;
  j["name"] = meta.name;
  j["conditions"] = meta.conditions;
  nlohmann::ordered_json paper = nlohmann::ordered_json::object();
  for (const auto& [name, count] : meta.paper)
    paper[name] = {{"successes", count.successes}, {"trials", count.trials}};
  j["paper"] = paper;
  if (!meta.study_file.empty()) j["study_file"] = meta.study_file;
  return j.dump(2) + "\n";
}

StudyMeta readMeta(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read (is this a study output folder?)");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error(path + ": not valid JSON");
  StudyMeta meta;
  meta.name = j.at("name").get<std::string>();
  meta.conditions = j.at("conditions").get<std::vector<std::string>>();
  for (const auto& [name, count] : j.at("paper").items()) {
    meta.paper[name] = {count.at("successes").get<int>(), count.at("trials").get<int>()};
  }
  // Absent in folders written before the top views existed.
  if (j.contains("study_file")) meta.study_file = j.at("study_file").get<std::string>();
  return meta;
}

void writeResults(const std::filesystem::path& dir, const StudyMeta& meta,
                  const std::vector<sim::TrialRecord>& records,
                  const std::vector<std::string>& report_extra = {}) {
  std::string lines;
  for (const auto& r : records) lines += sim::toJsonLine(r) + "\n";
  sim::writeFileAtomically((dir / "trials.jsonl").string(), lines);
  const auto summaries = sim::summarise(records, meta.conditions, meta.paper);
  sim::writeFileAtomically((dir / "summary.csv").string(), sim::summaryCsv(summaries));
  sim::writeFileAtomically((dir / "report.md").string(),
                           sim::reportMarkdown(meta.name, summaries, report_extra));
  sim::writeFileAtomically((dir / "study.json").string(), metaJson(meta));
}

// Draws one top view per condition into `dir` and returns the report's lines linking them; adds
// the file names to `pictures`. Throws std::runtime_error if OSMesa or a file write fails.
std::vector<std::string> drawTopViews(const std::filesystem::path& dir, const sim::StudySpec& study,
                                      const std::vector<sim::TrialRecord>& records,
                                      std::vector<std::string>& pictures) {
  std::vector<std::string> lines = {"## Top views", ""};
  sim::render::GlCanvas canvas;
  for (const auto& condition : study.conditions) {
    const std::string file = "top_" + sim::render::fileStem(condition.name) + ".png";
    sim::render::conditionTopView(canvas, study, condition, records)
        .writePng((dir / file).string());
    lines.insert(lines.end(),
                 {"### " + condition.name, "", "![" + condition.name + "](" + file + ")", ""});
    pictures.push_back(file);
  }
  return lines;
}

}  // namespace

int runStudyCommand(const StudyOptions& options, std::ostream& out, std::ostream& errors) {
  int shard = 0, shards = 1;
  try {
    std::tie(shard, shards) = sim::parseShard(options.shard);
  } catch (const std::invalid_argument& e) {
    errors << "corridor-sim: " << e.what() << '\n';
    return 2;
  }
  sim::StudySpec study;
  try {
    study = sim::loadStudySpec(options.study_file);
  } catch (const sim::SpecError& e) {
    errors << e.what() << '\n';
    return 2;
  }
  if (options.trials > 0) study.trials = options.trials;
  if (!makeOutputFolder(options.out_dir, errors)) return 2;
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  StudyMeta meta;
  meta.name = study.name;
  meta.study_file = std::filesystem::absolute(options.study_file).lexically_normal().string();
  for (const auto& c : study.conditions) {
    meta.conditions.push_back(c.name);
    if (c.paper.successes >= 0) meta.paper[c.name] = c.paper;
  }
  nlohmann::ordered_json timing;
  timing["threads"] = threads;
  nlohmann::ordered_json per_trial = nlohmann::ordered_json::array();
  const auto start = std::chrono::steady_clock::now();
  const auto records =
      sim::runStudy(study, threads, shard, shards, [&](const sim::TrialRecord& r, double seconds) {
        out << r.condition << " #" << r.trial << " (" << r.world << "): " << r.outcome
            << (r.collision_body.empty() ? "" : " with " + r.collision_body) << " at " << std::fixed
            << std::setprecision(1) << r.time_s << " s" << std::endl;  // flushed: progress shows
        per_trial.push_back({{"condition", r.condition},
                             {"trial", r.trial},
                             {"wall_s", seconds},
                             {"sim_s", r.time_s}});
      });
  timing["total_wall_s"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  timing["trials"] = per_trial;

  const std::filesystem::path dir(options.out_dir);
  // One top view per condition, linked from the report.
  std::vector<std::string> report_extra;
  std::vector<std::string> pictures;
  try {
    report_extra = drawTopViews(dir, study, records, pictures);
  } catch (const std::runtime_error& e) {
    errors << "corridor-sim: study: cannot draw the top views: " << e.what() << '\n';
    report_extra.clear();
    pictures.clear();
  }
  writeResults(dir, meta, records, report_extra);
  sim::writeFileAtomically((dir / "timing.json").string(), timing.dump(2) + "\n");
  out << "wrote trials.jsonl, summary.csv, report.md, study.json, timing.json";
  for (const auto& file : pictures) out << ", " << file;
  out << " in " << options.out_dir << '\n';
  return pictures.size() == study.conditions.size() ? 0 : 2;
}

int runMergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                    std::ostream& out, std::ostream& errors) {
  try {
    StudyMeta meta;
    std::vector<std::vector<sim::TrialRecord>> shards;
    for (std::size_t i = 0; i < shard_dirs.size(); ++i) {
      const std::filesystem::path dir(shard_dirs[i]);
      const StudyMeta m = readMeta((dir / "study.json").string());
      if (i == 0) {
        meta = m;
      } else if (m.name != meta.name || m.conditions != meta.conditions) {
        errors << shard_dirs[i] << ": comes from another study than " << shard_dirs[0] << '\n';
        return 2;
      }
      shards.push_back(sim::readTrialsJsonl((dir / "trials.jsonl").string()));
    }
    const auto merged = sim::mergeTrials(shards, meta.conditions);
    if (!makeOutputFolder(out_dir, errors)) return 2;
    // The shards' top views each hold their own trials: draw them again over all of them, when
    // the study file is still where it was run from.
    std::vector<std::string> report_extra;
    std::vector<std::string> pictures;
    if (!meta.study_file.empty()) {
      try {
        report_extra = drawTopViews(std::filesystem::path(out_dir),
                                    sim::loadStudySpec(meta.study_file), merged, pictures);
      } catch (const std::exception& e) {
        errors << "corridor-sim: merge: no top views: " << e.what() << '\n';
        report_extra.clear();
        pictures.clear();
      }
    }
    writeResults(std::filesystem::path(out_dir), meta, merged, report_extra);
    out << "merged " << merged.size() << " trials from " << shard_dirs.size() << " folders into "
        << out_dir << (pictures.empty() ? "" : " with top views") << '\n';
    return 0;
  } catch (const std::exception& e) {
    errors << "corridor-sim: merge: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace corridor::tools
