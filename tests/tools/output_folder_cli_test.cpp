// Results are never lost to a typo: every subcommand that writes results into --out refuses a
// folder that already holds results (one line, exit 2, nothing touched) unless --overwrite is
// given, which removes the old results first. Run as a user would, on the real binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <utility>

#include "tests/tools/cli_runner.h"

namespace corridor::testing {
namespace {

namespace fs = std::filesystem;

// A scratch folder with a short scenario and a one-condition study of it.
class OutputFolderTest : public ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    // Half a simulated second at QVGA: a trial of a few frames that times out.
    const std::string world = kSource + "/worlds/paper_corridor.yaml";
    const std::string robot = kSource + "/worlds/robots/pioneer2at.yaml";
    const std::string night = kSource + "/scenarios/lighting/night.yaml";
    scenario_ = write("short.yaml", "name: short\nworld: " + world + "\nrobot: " + robot +
                                        "\nlighting: " + night +
                                        "\nkinect: {resolution: qvga}\n"
                                        "start: {x_m: 1, y_m: -0.65}\n"
                                        "success: {time_limit_s: 0.5}\n");
    study_ = write("study.yaml",
                   "name: tiny\nscenario: short.yaml\ntrials: 2\nseed: 4\nconditions:\n"
                   "  - {name: night}\n");
  }
  std::string scenario_;
  std::string study_;
};

struct Subcommand {
  std::string name;
  int success_status;    // run's short trial times out: a failed trial, 1
  std::string a_result;  // one of the files it writes
};

void PrintTo(const Subcommand& subcommand, std::ostream* out) { *out << subcommand.name; }

class OutputFolderCli : public OutputFolderTest, public ::testing::WithParamInterface<Subcommand> {
 protected:
  void SetUp() override {
    OutputFolderTest::SetUp();
    if (GetParam().name == "merge") {
      for (const char* shard : {"0/2", "1/2"}) {
        const std::string out = (dir_ / ("shard" + std::string(1, shard[0]))).string();
        ASSERT_EQ(
            runCli("study " + study_ + " --threads 1 --shard " + shard + " --out " + out).status,
            0);
      }
    }
  }

  // The subcommand's command line writing into `out`.
  [[nodiscard]] std::string command(const fs::path& out) const {
    const std::string& name = GetParam().name;
    std::string args;
    if (name == "study") args = "study " + study_ + " --threads 1";
    if (name == "merge")
      args = "merge " + (dir_ / "shard0").string() + " " + (dir_ / "shard1").string();
    if (name == "run") args = "run " + scenario_ + " --seed 5";
    if (name == "frames") args = "frames " + scenario_ + " --at 0.2";
    if (name == "capture") {
      args = "capture " + kSource + "/worlds/paper_corridor.yaml " + kSource +
             "/worlds/robots/pioneer2at.yaml --resolution qvga";
    }
    return args + " --out " + out.string();
  }

  // Fills `out` with the subcommand's own results, as a finished earlier run leaves them.
  void runOnceInto(const fs::path& out) const {
    const CliResult first = runCli(command(out));
    ASSERT_EQ(first.status, GetParam().success_status) << first.output;
    ASSERT_TRUE(fs::exists(out / GetParam().a_result)) << first.output;
  }
};

TEST_P(OutputFolderCli, WritesIntoANewFolder) {
  const fs::path out = dir_ / "new" / "deeper";
  const CliResult r = runCli(command(out));
  EXPECT_EQ(r.status, GetParam().success_status) << r.output;
  EXPECT_TRUE(fs::exists(out / GetParam().a_result)) << r.output;
}

TEST_P(OutputFolderCli, WritesIntoAnEmptyFolder) {
  const fs::path out = dir_ / "empty";
  fs::create_directories(out);
  const CliResult r = runCli(command(out));
  EXPECT_EQ(r.status, GetParam().success_status) << r.output;
  EXPECT_TRUE(fs::exists(out / GetParam().a_result)) << r.output;
}

TEST_P(OutputFolderCli, RefusesAFolderWithResultsInOneLineAndTouchesNothing) {
  const fs::path out = dir_ / "done";
  ASSERT_NO_FATAL_FAILURE(runOnceInto(out));
  write("done/notes.txt", "the user's own file\n");
  const auto before = folderContents(out);

  const CliResult r = runCli(command(out));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  const std::string head = "corridor-sim: --out: '" + out.string() + "' already holds results (";
  EXPECT_EQ(r.output.rfind(head, 0), 0u) << r.output;
  EXPECT_NE(r.output.find(GetParam().a_result), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("notes.txt"), std::string::npos) << "not a result: " << r.output;
  EXPECT_TRUE(r.output.ends_with("); pass --overwrite to replace them\n")) << r.output;
  EXPECT_EQ(folderContents(out), before);
}

TEST_P(OutputFolderCli, OverwriteRemovesTheOldResultsFirstAndKeepsOtherFiles) {
  const fs::path out = dir_ / "done";
  ASSERT_NO_FATAL_FAILURE(runOnceInto(out));
  // A top view of a condition this run does not have: a stale picture if left behind.
  write("done/top_another_condition.png", "stale");
  write("done/notes.txt", "the user's own file\n");

  const CliResult r = runCli(command(out) + " --overwrite");
  EXPECT_EQ(r.status, GetParam().success_status) << r.output;
  EXPECT_FALSE(fs::exists(out / "top_another_condition.png"));
  EXPECT_TRUE(fs::exists(out / GetParam().a_result));
  EXPECT_EQ(readWholeFile(out / "notes.txt"), "the user's own file\n");
}

INSTANTIATE_TEST_SUITE_P(EverySubcommandWritingResults, OutputFolderCli,
                         ::testing::Values(Subcommand{"study", 0, "trials.jsonl"},
                                           Subcommand{"merge", 0, "trials.jsonl"},
                                           Subcommand{"run", 1, "trial.json"},
                                           Subcommand{"frames", 0, "nav.json"},
                                           Subcommand{"capture", 0, "stats.txt"}),
                         [](const auto& info) { return info.param.name; });

class OutputFolderRule : public OutputFolderTest {};

// What counts is any subcommand's results, not only the one about to run: a study would mix its
// report with a frame's pictures. A folder of other files is no result and is written into.
TEST_F(OutputFolderRule, AnotherSubcommandsResultsCountOtherFilesDoNot) {
  fs::create_directories(dir_ / "frames");
  write("frames/nav.json", "{}\n");
  const CliResult refused = runCli("study " + study_ + " --out " + (dir_ / "frames").string());
  EXPECT_EQ(refused.status, 2) << refused.output;
  EXPECT_NE(refused.output.find("(nav.json)"), std::string::npos) << refused.output;
  EXPECT_FALSE(fs::exists(dir_ / "frames" / "trials.jsonl"));

  fs::create_directories(dir_ / "mine");
  write("mine/notes.txt", "kept\n");
  const CliResult r = runCli("study " + study_ + " --threads 1 --out " + (dir_ / "mine").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir_ / "mine" / "trials.jsonl"));
  EXPECT_EQ(readWholeFile(dir_ / "mine" / "notes.txt"), "kept\n");
}

// A merge may write over one of its own shards: they are read before the folder is cleared.
TEST_F(OutputFolderRule, MergeOverwritesOneOfItsShards) {
  const fs::path s0 = dir_ / "s0", s1 = dir_ / "s1", fresh = dir_ / "fresh";
  for (const auto& [shard, out] : {std::pair{"0/2", s0}, std::pair{"1/2", s1}}) {
    ASSERT_EQ(runCli("study " + study_ + " --threads 1 --shard " + shard + " --out " + out.string())
                  .status,
              0);
  }
  ASSERT_EQ(runCli("merge " + s0.string() + " " + s1.string() + " --out " + fresh.string()).status,
            0);
  const CliResult r =
      runCli("merge " + s0.string() + " " + s1.string() + " --out " + s0.string() + " --overwrite");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(readWholeFile(s0 / "trials.jsonl"), readWholeFile(fresh / "trials.jsonl"));
  EXPECT_EQ(readWholeFile(s0 / "summary.csv"), readWholeFile(fresh / "summary.csv"));
}

// Resuming continues a study in place: its folder holds results by definition.
TEST_F(OutputFolderRule, ResumeIsNotRefusedAndTakesNoOverwrite) {
  const fs::path out = dir_ / "study";
  ASSERT_EQ(runCli("study " + study_ + " --threads 1 --out " + out.string()).status, 0);
  const CliResult resumed = runCli("study --resume " + out.string());
  EXPECT_EQ(resumed.status, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("0 to run"), std::string::npos) << resumed.output;
  EXPECT_EQ(runCli("study --resume " + out.string() + " --overwrite").status, 2);
}

}  // namespace
}  // namespace corridor::testing
