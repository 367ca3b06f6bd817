// The catalogue of failed writes and reads, as bad_input_catalogue_test.cpp is of bad input: for
// every writer of every subcommand, a write that fails, answered with exit 74, one line naming
// the file and the system's reason, no abort and nothing half-written; a study so stopped
// finishes with `study --resume` in the bytes of an uninterrupted run. Each writer's failure is
// injected with the CORRIDOR_TEST_FAIL_WRITE hook; the full disk and the read-only folder are
// also real ones (tmpfs) where the machine lets the test mount them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tests/support/small_disk.h"
#include "tests/tools/cli_runner.h"

namespace corridor::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kIoFailure = 74;
const std::string kFull = "cannot write: No space left on device";

// The lines of `text` that start with `prefix`.
std::vector<std::string> linesStartingWith(const std::string& text, const std::string& prefix) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string line = text.substr(begin, end - begin);
    if (line.rfind(prefix, 0) == 0) lines.push_back(line);
    begin = end + 1;
  }
  return lines;
}

// The files of `dir` (none when it does not exist) whose names end in ".partial".
std::vector<std::string> partialFiles(const fs::path& dir) {
  std::vector<std::string> partial;
  std::error_code ec;
  for (const auto& entry : fs::recursive_directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".partial") partial.push_back(entry.path().string());
  }
  return partial;
}

// The files in which two result folders differ (missing from one, or other bytes), but
// timing.json, which holds wall-clock times: "" when they hold the same results.
std::string differingFiles(const fs::path& a, const fs::path& b) {
  auto in_a = folderContents(a);
  auto in_b = folderContents(b);
  std::string names;
  for (const auto& [name, bytes] : in_a) {
    const auto other = in_b.find(name);
    if (name != "timing.json" && (other == in_b.end() || other->second != bytes))
      names += name + " ";
  }
  for (const auto& [name, bytes] : in_b) {
    if (in_a.count(name) == 0) names += name + " (only in " + b.string() + ") ";
  }
  return names;
}

class WriteFailureCatalogue : public ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    scenario_ = write("short.yaml", shortNightScenarioYaml("0.5"));
    // A sweep and a map, so that every picture a study draws is drawn.
    study_ = write("study.yaml",
                   "name: tiny\nscenario: short.yaml\ntrials: 2\nseed: 4\n"
                   "sweep_axis: a number\nmap_axes: {x: x, y: y}\nconditions:\n"
                   "  - {name: a, sweep_value: 0, map: {panel: p, x: 0, y: 0}}\n"
                   "  - {name: b, sweep_value: 1, map: {panel: p, x: 1, y: 0}}\n");
  }

  // Checks one answer: exit 74, the one error line starting with `line`, no crash report and no
  // partial file left in `folder`.
  static void expectIoFailure(const CliResult& r, const std::string& line, const fs::path& folder,
                              const std::string& what) {
    EXPECT_EQ(r.status, kIoFailure) << what << ": " << r.output;
    const auto errors = linesStartingWith(r.output, "corridor-sim:");
    ASSERT_EQ(errors.size(), 1u) << what << ": one line: " << r.output;
    EXPECT_EQ(errors[0].rfind(line, 0), 0u) << what << ": " << errors[0];
    for (const char* crash : {"terminate", "what()", "Aborted", "Segmentation", "runtime error"})
      EXPECT_EQ(r.output.find(crash), std::string::npos) << what << ": " << r.output;
    EXPECT_TRUE(partialFiles(folder).empty()) << what << ": " << partialFiles(folder)[0];
  }

  std::string study(const fs::path& out) const {
    return "study " + study_ + " --threads 1 --out " + out.string();
  }

  std::string scenario_;
  std::string study_;
};

std::string failing(const std::string& file) { return "CORRIDOR_TEST_FAIL_WRITE=" + file; }

TEST_F(WriteFailureCatalogue, EveryFileOfAStudyThatCannotBeWrittenStopsItForAResume) {
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(runCli(study(whole)).status, 0);
  struct Case {
    std::string fault;
    int kept;  // trials the line says the journal keeps
  };
  // One thread: the journal's third write is the third trial's.
  const std::vector<Case> cases = {{"trials.journal.jsonl", 0},
                                   {"trials.journal.jsonl:3", 2},
                                   {"trials.jsonl", 4},
                                   {"summary.csv", 4},
                                   {"report.md", 4},
                                   {"timing.json", 4}};
  for (const Case& c : cases) {
    const fs::path out = dir_ / ("out_" + c.fault);
    const std::string file = fs::path(c.fault.substr(0, c.fault.find(':'))).string();
    expectIoFailure(runCli(study(out), failing(c.fault)),
                    "corridor-sim: study: " + (out / file).string() + ": " + kFull + "; " +
                        std::to_string(c.kept) +
                        " finished trials are kept; free space and run: corridor-sim study "
                        "--resume " +
                        out.string(),
                    out, c.fault);
    EXPECT_TRUE(fs::exists(out / "trials.journal.jsonl")) << c.fault;
    const CliResult resumed = runCli("study --resume " + out.string());
    EXPECT_EQ(resumed.status, 0) << c.fault << ": " << resumed.output;
    EXPECT_EQ(differingFiles(out, whole), "") << c.fault << ": resumed";
  }
}

TEST_F(WriteFailureCatalogue, AJournalThatFailsUnderTwoThreadsStopsBoth) {
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(runCli(study(whole)).status, 0);
  const fs::path out = dir_ / "out";
  // The trial running beside the refused one may still be kept: the count is not fixed.
  expectIoFailure(
      runCli("study " + study_ + " --threads 2 --out " + out.string(),
             failing("trials.journal.jsonl:2")),
      "corridor-sim: study: " + (out / "trials.journal.jsonl").string() + ": " + kFull + "; ", out,
      "two threads");
  EXPECT_EQ(runCli("study --resume " + out.string() + " --threads 2").status, 0);
  EXPECT_EQ(differingFiles(out, whole), "");
}

TEST_F(WriteFailureCatalogue, AStudyWhoseDescriptionCannotBeWrittenLeavesNothing) {
  const fs::path out = dir_ / "out";
  expectIoFailure(runCli(study(out), failing("study.json")),
                  "corridor-sim: study: " + (out / "study.json").string() + ": " + kFull, out,
                  "study.json");
  EXPECT_TRUE(fs::is_empty(out));
}

TEST_F(WriteFailureCatalogue, EveryPictureOfAStudyThatCannotBeWrittenIsNamedAfterTheRecords) {
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(runCli(study(whole)).status, 0);
  for (const std::string picture : {"sweep.png", "sweep.svg", "sweep.pdf", "success_map.png",
                                    "success_map.svg", "success_map.pdf", "top_b.png"}) {
    const fs::path out = dir_ / ("out_" + picture);
    const std::string error = (out / picture).string() + ": " + kFull;
    expectIoFailure(runCli(study(out), failing(picture)),
                    "corridor-sim: study: pictures not written: " + error, out, picture);
    EXPECT_FALSE(fs::exists(out / picture)) << picture;
    for (const char* record : {"trials.jsonl", "summary.csv", "study.json"})
      EXPECT_EQ(readWholeFile(out / record), readWholeFile(whole / record)) << picture;
    EXPECT_NE(readWholeFile(out / "report.md").find("Not written: " + error), std::string::npos)
        << picture;
    EXPECT_EQ(runCli("study --resume " + out.string()).status, 0) << picture;
    EXPECT_EQ(differingFiles(out, whole), "") << picture << ": resumed";
  }
}

TEST_F(WriteFailureCatalogue, MergeNamesTheFileItCannotWrite) {
  const fs::path shard = dir_ / "shard";
  ASSERT_EQ(runCli(study(shard)).status, 0);
  for (const std::string file : {"trials.jsonl", "summary.csv", "study.json", "report.md"}) {
    const fs::path out = dir_ / ("merged_" + file);
    expectIoFailure(runCli("merge " + shard.string() + " --out " + out.string(), failing(file)),
                    "corridor-sim: merge: " + (out / file).string() + ": " + kFull, out, file);
  }
  for (const std::string picture : {"top_a.png", "sweep.svg", "success_map.pdf"}) {
    const fs::path out = dir_ / ("merged_" + picture);
    expectIoFailure(
        runCli("merge " + shard.string() + " --out " + out.string(), failing(picture)),
        "corridor-sim: merge: pictures not written: " + (out / picture).string() + ": " + kFull,
        out, picture);
    EXPECT_EQ(readWholeFile(out / "trials.jsonl"), readWholeFile(shard / "trials.jsonl"));
  }
}

TEST_F(WriteFailureCatalogue, EveryFileOfTheOneTrialCommandsIsNamedAndTheTrialStillReported) {
  const std::string world = kSource + "/worlds/paper_corridor.yaml";
  const std::string robot = kSource + "/worlds/robots/pioneer2at.yaml";
  struct Case {
    std::string command;  // with OUT for the output folder
    std::string name;     // the subcommand in the error line
    std::string file;
    std::string reported;  // what the output still says before the error ("" for nothing)
  };
  const std::vector<Case> cases = {
      {"run " + scenario_ + " --out OUT", "run", "trial.json", "short (seed "},
      {"run " + scenario_ + " --out OUT", "run", "trajectory.csv", "short (seed "},
      {"run " + scenario_ + " --out OUT", "run", "top.png", "short (seed "},
      {"run " + scenario_ + " --out OUT", "run", "chase.png", "short (seed "},
      {"frames " + scenario_ + " --at 0.2 --out OUT", "frames", "depth.png", ""},
      {"frames " + scenario_ + " --at 0.2 --out OUT", "frames", "cloud.pcd", ""},
      {"frames " + scenario_ + " --at 0.2 --out OUT", "frames", "panel.png", ""},
      {"frames " + scenario_ + " --at 0.2 --out OUT", "frames", "nav.json", ""},
      {"frames " + scenario_ + " --at 0.2 --out OUT", "frames", "stats.txt", ""},
      {"capture " + world + " " + robot + " --out OUT", "capture", "depth.png", ""},
      {"capture " + world + " " + robot + " --out OUT", "capture", "preview.png", ""},
      {"capture " + world + " " + robot + " --out OUT", "capture", "cloud.pcd", ""},
      {"capture " + world + " " + robot + " --out OUT", "capture", "stats.txt", ""},
      {"snapshot " + scenario_ + " --out OUT/view.png", "snapshot", "view.png", ""},
      {"drive " + world + " " + robot + " --seconds 0.5 --trajectory OUT/t.csv",
       "drive: --trajectory", "t.csv", ""},
  };
  for (const Case& c : cases) {
    const fs::path out = dir_ / ("out_" + c.name.substr(0, c.name.find(':')) + "_" + c.file);
    fs::create_directories(out);
    std::string command = c.command;
    command.replace(command.find("OUT"), 3, out.string());
    const CliResult r = runCli(command, failing(c.file));
    expectIoFailure(r, "corridor-sim: " + c.name + ": " + (out / c.file).string() + ": " + kFull,
                    out, c.command + " / " + c.file);
    EXPECT_FALSE(fs::exists(out / c.file)) << c.file;
    if (!c.reported.empty()) {
      EXPECT_NE(r.output.find(c.reported), std::string::npos) << r.output;
    }
  }
}

TEST_F(WriteFailureCatalogue, NavigateNamesTheRecordsItCannotWrite) {
  const std::string bag = (dir_ / "t.bag").string();
  ASSERT_EQ(runCli("run " + scenario_ + " --bag " + bag).status, 1);  // the short trial times out
  const fs::path out = dir_ / "nav";
  expectIoFailure(runCli("navigate " + bag + " --out " + out.string(), failing("nav.jsonl")),
                  "corridor-sim: navigate: " + (out / "nav.jsonl").string() + ": " + kFull, out,
                  "nav.jsonl");
}

// The real thing: a disk of a few kilobytes that fills while the command writes.
class FullDisk : public WriteFailureCatalogue {
 protected:
  void SetUp() override {
    WriteFailureCatalogue::SetUp();
    disk_ = std::make_unique<SmallDisk>(dir_ / "disk", 24);
    if (!disk_->mounted()) {
      GTEST_SKIP() << disk_->refusal();
    }
  }
  void TearDown() override {
    disk_.reset();
    WriteFailureCatalogue::TearDown();
  }
  fs::path disk() const { return dir_ / "disk"; }
  std::unique_ptr<SmallDisk> disk_;
};

TEST_F(FullDisk, AStudyStopsWithItsJournalAndResumesInPlaceOnceSpaceIsFreed) {
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(runCli(study(whole)).status, 0);
  // tmpfs gives out 4 KiB pages: the first disk fills at the journal's first trial, the second
  // when trials.jsonl is written, the third while the pictures are drawn.
  for (const auto& [kib, first_line] :
       std::vector<std::pair<int, std::string>>{{4, "trials.journal.jsonl: " + kFull},
                                                {8, "trials.jsonl: " + kFull},
                                                {24, "pictures not written: "}}) {
    const fs::path mount = dir_ / ("disk_" + std::to_string(kib));
    SmallDisk small(mount, kib);
    ASSERT_TRUE(small.mounted());
    const fs::path out = mount / "study";
    const CliResult r = runCli(study(out));
    EXPECT_EQ(r.status, kIoFailure) << r.output;
    const auto errors = linesStartingWith(r.output, "corridor-sim: study: ");
    ASSERT_EQ(errors.size(), 1u) << r.output;
    EXPECT_NE(errors[0].find(first_line), std::string::npos) << kib << " KiB: " << errors[0];
    EXPECT_TRUE(partialFiles(out).empty()) << kib << " KiB";
    ASSERT_TRUE(small.grow(16384));
    const CliResult resumed = runCli("study --resume " + out.string());
    EXPECT_EQ(resumed.status, 0) << resumed.output;
    EXPECT_EQ(differingFiles(out, whole), "") << kib << " KiB";
  }
}

TEST_F(FullDisk, ABagOrVideoThatFillsTheDiskIsRemovedAndTheTrialStillReported) {
  for (const std::string& command :
       {"run " + scenario_ + " --bag " + (disk() / "t.bag").string(),
        "video " + scenario_ + " --out " + (disk() / "v.mp4").string()}) {
    const CliResult r = runCli(command);
    const std::string name = command.substr(0, command.find(' '));
    expectIoFailure(r, "corridor-sim: " + name, disk(), command);
    EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("timeout at 0.5"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(disk())) << command;
  }
}

// The tmpfs pages (4 KiB each, at least one a file) the files of `dir` take.
int pagesOf(const fs::path& dir) {
  int pages = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    pages += static_cast<int>((fs::file_size(entry.path()) + 4095) / 4096);
  return pages;
}

TEST_F(FullDisk, AStudysBagsAndVideosThatFillTheDiskAreNamedAfterItsResults) {
  const fs::path whole = dir_ / "whole";
  ASSERT_EQ(runCli(study(whole)).status, 0);
  // Room for the results and a few pages more, not for a trial's bag or video.
  const int kib = 4 * (pagesOf(whole) + 3);
  for (const std::string flag : {"--bags", "--videos"}) {
    const fs::path mount = dir_ / ("disk" + flag);
    SmallDisk small(mount, kib);
    ASSERT_TRUE(small.mounted());
    const fs::path out = mount / "s";
    const CliResult r = runCli(study(out) + " " + flag + " all");
    expectIoFailure(r, "corridor-sim: study: " + flag + ": " + (out / "").string(), out, flag);
    EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
    EXPECT_EQ(differingFiles(out, whole), "") << flag << ": the results are whole";
  }
}

TEST_F(FullDisk, NavigateNamesTheBagItCannotFinish) {
  const std::string bag = (dir_ / "t.bag").string();
  ASSERT_EQ(runCli("run " + scenario_ + " --bag " + bag).status, 1);
  const std::string bag_out = (disk() / "nav.bag").string();
  const CliResult r =
      runCli("navigate " + bag + " --out " + (dir_ / "nav").string() + " --bag-out " + bag_out);
  expectIoFailure(r, "corridor-sim: navigate: " + bag_out + ": ", disk(), "--bag-out");
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(disk()));
}

TEST_F(WriteFailureCatalogue, StandardOutputThatCannotBeWrittenIsNamed) {
  const std::string command = kExe + " run " + scenario_ + " --json 2>&1 >/dev/full";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 4096> buffer{};
  for (std::size_t n = 0; (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
    output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  ASSERT_TRUE(WIFEXITED(raw));
  expectIoFailure({WEXITSTATUS(raw), output},
                  "corridor-sim: run: standard output: cannot write: No space left on device", dir_,
                  "stdout");
}

TEST_F(FullDisk, AFrameThatFillsTheDiskIsNamed) {
  const CliResult r = runCli("frames " + scenario_ + " --at 0.2 --out " + (disk() / "f").string());
  expectIoFailure(r, "corridor-sim: frames: " + (disk() / "f").string(), disk(), "frames");
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
}

TEST_F(WriteFailureCatalogue, AReadOnlyFolderNamesTheReason) {
  SmallDisk read_only(dir_ / "ro", 16, true);
  if (!read_only.mounted()) {
    GTEST_SKIP() << read_only.refusal();
  }
  const std::string ro = (dir_ / "ro").string();
  struct Case {
    std::string command;
    std::string line;
  };
  const std::vector<Case> cases = {
      {study(ro + "/s"),
       "corridor-sim: --out: " + ro + "/s: cannot create the folder: Read-only file system"},
      {study(ro),
       "corridor-sim: study: " + ro + "/study.json: cannot create: Read-only file system"},
      {"run " + scenario_ + " --out " + ro,
       "corridor-sim: run: " + ro + "/trial.json: cannot create: Read-only file system"},
      {"run " + scenario_ + " --bag " + ro + "/t.bag",
       "corridor-sim: run: --bag: " + ro + "/t.bag: cannot create the bag: Read-only file system"},
      {"video " + scenario_ + " --out " + ro + "/v.mp4",
       "corridor-sim: video: " + ro + "/v.mp4: cannot create: Read-only file system"},
  };
  for (const Case& c : cases) expectIoFailure(runCli(c.command), c.line, ro, c.command);
}

TEST_F(WriteFailureCatalogue, AnOutFolderUnderAFileNamesTheReason) {
  const std::string file = write("a_file", "x");
  expectIoFailure(runCli(study(file + "/s")),
                  "corridor-sim: --out: " + file + "/s: cannot create the folder: Not a directory",
                  dir_, "under a file");
}

// A shell prefix that runs the command with files limited to `bytes` (RLIMIT_FSIZE, SIGXFSZ
// ignored): without a disk to mount, it fails the writes of librosbag and FFmpeg as a full disk
// would, at any byte.
std::string fileSizeLimit(std::uintmax_t bytes) {
  const std::string n = std::to_string(bytes);
  return "trap '' XFSZ; prlimit --fsize=" + n + ":" + n;
}

TEST_F(WriteFailureCatalogue, ABagOrVideoPastTheFileSizeLimitIsRemovedAndTheTrialStillReported) {
  const std::string limit = fileSizeLimit(40000);
  const fs::path out = dir_ / "limited";
  fs::create_directories(out);
  for (const std::string& command : {"run " + scenario_ + " --bag " + (out / "t.bag").string(),
                                     "video " + scenario_ + " --out " + (out / "v.mp4").string()}) {
    const CliResult r = runCli(command, limit);
    const std::string name = command.substr(0, command.find(' '));
    expectIoFailure(r, "corridor-sim: " + name, out, command);
    EXPECT_NE(r.output.find("File too large"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("timeout at 0.5"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::is_empty(out)) << command;
  }
}

TEST_F(WriteFailureCatalogue, ABagCutShortWhileItsIndexIsWrittenIsRemoved) {
  const fs::path whole = dir_ / "whole.bag";
  ASSERT_EQ(runCli("run " + scenario_ + " --bag " + whole.string()).status, 1);
  const std::uintmax_t size = fs::file_size(whole);
  const fs::path out = dir_ / "short";
  fs::create_directories(out);
  // One byte short: the last buffered bytes fail as the file closes; 3000 short: the index fails.
  for (const std::uintmax_t missing : {1u, 3000u}) {
    const CliResult r = runCli("run " + scenario_ + " --bag " + (out / "t.bag").string(),
                               fileSizeLimit(size - missing));
    expectIoFailure(r,
                    "corridor-sim: run: --bag: " + (out / "t.bag").string() +
                        ": cannot finish the bag: File too large",
                    out, std::to_string(missing) + " bytes short");
    EXPECT_TRUE(fs::is_empty(out)) << missing;
  }
}

TEST_F(WriteFailureCatalogue, AFolderOrFileThisUserMayNotUseNamesTheReason) {
  const fs::path done = dir_ / "done";
  ASSERT_EQ(runCli(study(done)).status, 0);
  // Root passes every file mode: run as nobody then, so that the modes hold.
  const bool root = ::geteuid() == 0;
  if (root && std::system("command -v setpriv > /dev/null") != 0) {
    GTEST_SKIP() << "running as root without setpriv to drop to another user";
  }
  const std::string other_user = root ? "setpriv --reuid=65534 --regid=65534 --clear-groups" : "";
  // Nobody must reach the binary, the shipped worlds and this study (a checkout in /root, or a
  // umask of 077, would hide them).
  if (root && runCli("validate " + study_, other_user).status != 0) {
    GTEST_SKIP() << "user nobody cannot run " << kExe << " on " << study_;
  }
  const fs::path locked = dir_ / "locked";  // root's own, or read-only for its owner
  fs::create_directories(locked);
  if (!root) fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  fs::permissions(done / "study.json", fs::perms::none);
  expectIoFailure(runCli(study(locked / "s"), other_user),
                  "corridor-sim: --out: " + (locked / "s").string() +
                      ": cannot create the folder: Permission denied",
                  locked, "a folder it may not write");
  expectIoFailure(runCli("merge " + done.string() + " --out " + (dir_ / "m").string(), other_user),
                  "corridor-sim: merge: " + (done / "study.json").string() +
                      ": cannot open for reading: Permission denied",
                  dir_, "a file it may not read");
  fs::permissions(locked, fs::perms::owner_all);
}

TEST_F(WriteFailureCatalogue, AResultsFolderJournalOrBagThatCannotBeReadIsNamed) {
  const fs::path done = dir_ / "done";
  ASSERT_EQ(runCli(study(done)).status, 0);
  // Reading this process's memory from offset 0, which no page maps, is an I/O error.
  const fs::path unreadable = dir_ / "unreadable";
  fs::create_directories(unreadable);
  fs::copy_file(done / "study.json", unreadable / "study.json");
  fs::create_symlink("/proc/self/mem", unreadable / "trials.jsonl");
  const fs::path journal_folder = dir_ / "journal_folder";
  fs::create_directories(journal_folder / "trials.journal.jsonl");
  fs::copy_file(done / "study.json", journal_folder / "study.json");
  const fs::path shard = dir_ / "shard";
  fs::create_directories(shard);
  fs::create_symlink("/proc/self/mem", shard / "study.json");
  const std::string bag = (dir_ / "mem.bag").string();
  fs::create_symlink("/proc/self/mem", bag);
  const std::string out = (dir_ / "out").string();
  struct Case {
    std::string command;
    std::string line;
  };
  const std::vector<Case> cases = {
      {"study --resume " + unreadable.string(),
       "corridor-sim: study: --resume: " + (unreadable / "trials.jsonl").string() +
           ": cannot read: Input/output error"},
      {"study --resume " + journal_folder.string(),
       "corridor-sim: study: --resume: " + (journal_folder / "trials.journal.jsonl").string() +
           ": cannot open the journal: Is a directory"},
      {"merge " + shard.string() + " --out " + out,
       "corridor-sim: merge: " + (shard / "study.json").string() +
           ": cannot read: Input/output error"},
      {"navigate " + bag + " --out " + out,
       "corridor-sim: navigate: " + bag + ": cannot read: Input/output error"},
      {"navigate " + dir_.string() + " --out " + out,
       "corridor-sim: navigate: " + dir_.string() + ": cannot read: Is a directory"},
  };
  for (const Case& c : cases) expectIoFailure(runCli(c.command), c.line, dir_ / "out", c.command);
  EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "a refused read writes nothing";
}

}  // namespace
}  // namespace corridor::testing
