// `study --bags` and `--videos`, and `video`: the failed trials (or all) replayed into bags that
// hold the trials the study judged, named by condition and index, and replaced with the study's
// other results.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "sim/rosbag/bag_reader.h"
#include "tests/tools/cli_runner.h"

namespace corridor::testing {
namespace {

class TrialReplaysCli : public ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    // 1 s of a corridor that takes 20: every trial times out, so every trial is a failure.
    write("short.yaml", shortNightScenarioYaml("1"));
    study_ = write("study.yaml",
                   "name: bags\nscenario: short.yaml\ntrials: 2\nseed: 3\nconditions:\n"
                   "  - {name: night-one}\n");
  }
  std::set<std::string> bagsIn(const std::filesystem::path& dir) const {
    std::set<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ".bag") names.insert(e.path().filename().string());
    }
    return names;
  }
  std::string study_;
};

TEST_F(TrialReplaysCli, FailedTrialsAreReplayedIntoBagsNamedByConditionAndIndex) {
  const auto out = dir_ / "out";
  const CliResult r =
      runCli("study " + study_ + " --threads 2 --bags failed --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(bagsIn(out), (std::set<std::string>{"bag_night-one_0.bag", "bag_night-one_1.bag"}));
  const sim::rosbag::BagReader bag((out / "bag_night-one_1.bag").string());
  std::size_t images = 0;
  for (const auto& topic : bag.topics()) {
    if (topic.name == "/camera/depth/image_raw") images = topic.messages;
  }
  EXPECT_EQ(images, 30u);  // 1 s at 30 Hz
  // A second study into the folder replaces the bags with the other results; none is left over.
  const CliResult again =
      runCli("study " + study_ + " --threads 1 --bags none --overwrite --out " + out.string());
  ASSERT_EQ(again.status, 0) << again.output;
  EXPECT_TRUE(bagsIn(out).empty());
}

TEST_F(TrialReplaysCli, FailedTrialsAreReplayedIntoVideosBesideTheBags) {
  const auto out = dir_ / "out";
  const CliResult r =
      runCli("study " + study_ + " --threads 2 --bags all --videos failed --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* name : {"bag_night-one_0.bag", "video_night-one_0.mp4", "video_night-one_1.mp4"})
    EXPECT_GT(std::filesystem::file_size(out / name), 1000u) << name;
}

TEST_F(TrialReplaysCli, AVideoOfOneTrialEndsWithItsOutcome) {
  const std::string video = (dir_ / "trial.mp4").string();
  const CliResult r =
      runCli("video " + (dir_ / "short.yaml").string() + " --view chase --fps 5 --out " + video);
  EXPECT_EQ(r.status, 1) << r.output;  // a timeout is a failed trial
  EXPECT_NE(r.output.find("wrote " + video + ": timeout at 1.00 s, chase view at 5 fps"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("video: 1.0 s of at most 1.0 s simulated"), std::string::npos)
      << r.output;
}

TEST_F(TrialReplaysCli, NoBagsWhenEveryTrialSucceededAndOnlyFailedAreAsked) {
  write("long.yaml", shortNightScenarioYaml("60"));
  const std::string study = write("ok.yaml",
                                  "name: ok\nscenario: long.yaml\ntrials: 1\nseed: 3\n"
                                  "conditions:\n  - {name: night}\n");
  const auto out = dir_ / "ok";
  const CliResult r = runCli("study " + study + " --bags failed --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_NE(r.output.find("1 of 1 trials succeeded"), std::string::npos) << r.output;
  EXPECT_TRUE(bagsIn(out).empty());
}

}  // namespace
}  // namespace corridor::testing
