// `corridor-sim snapshot`, `frames`, and the pictures of `run --out` and `study`, run as a user
// would; the frames output is checked against the same trial replayed in-process.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "sim/experiment/trial.h"
#include "sim/io/depth_export.h"
#include "sim/render/rgb_image.h"
#include "sim/spec/scenario_spec.h"
#include "tests/tools/cli_runner.h"

namespace {

using corridor::testing::CliResult;
using corridor::testing::runCli;
namespace fs = std::filesystem;

const std::string kSource = CORRIDOR_SOURCE_DIR;
const std::string kScenario = kSource + "/scenarios/paper_trial.yaml";

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

class SnapshotCli : public corridor::testing::ScratchFolderTest {
 protected:
  // The paper's scenario, but a trial that times out after `seconds`: a quick failure.
  [[nodiscard]] std::string shortScenario(double seconds) const {
    std::ifstream in(kScenario);
    std::stringstream text;
    text << in.rdbuf();
    std::string yaml = text.str();
    const auto replace = [&yaml](const std::string& from, const std::string& to) {
      yaml.replace(yaml.find(from), from.size(), to);
    };
    replace("../worlds/", kSource + "/worlds/");
    replace("../worlds/", kSource + "/worlds/");
    replace("lighting/daylight.yaml", kSource + "/scenarios/lighting/daylight.yaml");
    replace("time_limit_s: 60", "time_limit_s: " + std::to_string(seconds));
    const std::string file = path("short.yaml");
    std::ofstream(file) << yaml;
    return file;
  }
};

TEST_F(SnapshotCli, TopAndChaseViewsHaveTheirSizes) {
  const CliResult top = runCli("snapshot " + kScenario + " --at 0.3 --out " + path("top.png"));
  ASSERT_EQ(top.status, 0) << top.output;
  const auto top_image = corridor::sim::render::readRgbPng(path("top.png"));
  EXPECT_EQ(top_image.width(), 1280);
  EXPECT_EQ(top_image.height(), 720);
  const CliResult chase = runCli("snapshot " + kScenario +
                                 " --view chase --at 0.3 --seed 5 --out " + path("sub/chase.png"));
  ASSERT_EQ(chase.status, 0) << chase.output;
  const auto chase_image = corridor::sim::render::readRgbPng(path("sub/chase.png"));
  EXPECT_EQ(chase_image.width(), 960);
  EXPECT_EQ(chase_image.height(), 540);
}

TEST_F(SnapshotCli, BadFlagsGetOneLineNamingTheFlagExitTwoAndWriteNothing) {
  struct Case {
    std::string arguments;
    std::string flag;
  };
  const std::string out = " --out " + path("x/never.png");
  const Case cases[] = {
      {"snapshot " + kScenario + " --view side" + out, "--view"},
      {"snapshot " + kScenario + " --at -1" + out, "--at"},
      {"snapshot " + kScenario + " --at nan" + out, "--at"},
      {"snapshot " + kScenario + " --at soon" + out, "--at"},
      {"snapshot " + kScenario + " --seed -3" + out, "--seed"},
      {"snapshot " + kScenario + " --out " + path("x/never.jpg"), "--out"},
      {"snapshot " + kScenario, "--out"},
      {"frames " + kScenario + " --out " + path("x"), "--at"},
      {"frames " + kScenario + " --at inf --out " + path("x"), "--at"},
  };
  for (const Case& c : cases) {
    const CliResult r = runCli(c.arguments);
    EXPECT_EQ(r.status, 2) << c.arguments << "\n" << r.output;
    EXPECT_EQ(lines(r.output), 1) << c.arguments << "\n" << r.output;
    EXPECT_NE(r.output.find(c.flag), std::string::npos) << c.arguments << "\n" << r.output;
    EXPECT_FALSE(fs::exists(path("x"))) << c.arguments;
  }
}

TEST_F(SnapshotCli, ANonScenarioFileIsRefused) {
  const CliResult r =
      runCli("snapshot " + kSource + "/worlds/paper_corridor.yaml --out " + path("x/never.png"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.output), 1) << r.output;
  EXPECT_NE(r.output.find("expected a scenario or a study file, got a world file"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(path("x")));
}

TEST_F(SnapshotCli, FramesWritesTheFrameOfThatMoment) {
  const CliResult r = runCli("frames " + kScenario + " --at 0.4 --out " + path("frames"));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* file : {"depth.png", "cloud.pcd", "panel.png", "nav.json", "stats.txt"}) {
    EXPECT_TRUE(fs::exists(dir_ / "frames" / file)) << file;
  }
  // The same trial, replayed here: trials are deterministic, so the files must match it.
  const auto scenario = corridor::sim::spec::loadScenarioSpec(kScenario);
  corridor::sim::experiment::Trial trial(scenario, scenario.seed);
  trial.runUntil(0.4);
  const auto& frame = trial.lastFrame();
  const auto depth = corridor::sim::io::readDepthPng(path("frames/depth.png"), frame.intrinsics);
  ASSERT_EQ(depth.depth_m.size(), frame.depth_m.size());
  for (std::size_t i = 0; i < depth.depth_m.size(); ++i) {
    if (std::isfinite(frame.depth_m[i])) {
      ASSERT_NEAR(depth.depth_m[i], frame.depth_m[i], 0.0005) << i;
    } else {
      ASSERT_TRUE(std::isnan(depth.depth_m[i])) << i;
    }
  }
  std::ifstream in(path("frames/nav.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_DOUBLE_EQ(j.at("stamp_s").get<double>(), frame.stamp_s);
  EXPECT_DOUBLE_EQ(j.at("command").at("v_mps").get<double>(),
                   trial.navigation().command.linear_mps);
  EXPECT_EQ(j.at("nd").at("situation").get<std::string>(),
            std::string(trial.navigation().situationName()));
  const auto panel = corridor::sim::render::readRgbPng(path("frames/panel.png"));
  EXPECT_EQ(panel.width(), 1280);
  EXPECT_EQ(panel.height(), 540);
}

TEST_F(SnapshotCli, FramesAndSnapshotTakeAFailedStudyTrialAsRunDoes) {
  // A trial that fails: the sun 30 deg up through the paper corridor's windows restarts the
  // Kinect's projector again and again, and the robot is stuck at 20.42 s, its last slot without
  // a frame (sun_geometry_sweep.yaml, its trial 0 of elevation_30, with the study's own 64-bit
  // trial seed).
  const std::string trial = kSource +
                            "/scenarios/sun_geometry_sweep.yaml --condition elevation_30 --seed "
                            "5045431960897872630";
  const CliResult frames = runCli("frames " + trial + " --at 60 --out " + path("frames"));
  ASSERT_EQ(frames.status, 0) << frames.output;
  EXPECT_NE(frames.output.find("the trial ended (stuck) at 20.42 s"), std::string::npos)
      << frames.output;
  std::ifstream in(path("frames/nav.json"));
  EXPECT_NE(frames.output.find("no frame at 20.400 s"), std::string::npos) << frames.output;
  std::ifstream stats_file(path("frames/stats.txt"));
  const std::string stats((std::istreambuf_iterator<char>(stats_file)),
                          std::istreambuf_iterator<char>());
  EXPECT_NE(stats.find("\nframe_delivered 0\n"), std::string::npos) << stats;
  EXPECT_NEAR(nlohmann::json::parse(in).at("stamp_s").get<double>(), 20.40, 0.01);
  const CliResult before = runCli("frames " + trial + " --at 7 --out " + path("before"));
  ASSERT_EQ(before.status, 0) << before.output;
  EXPECT_TRUE(fs::exists(dir_ / "before" / "panel.png"));
  const CliResult snapshot = runCli("snapshot " + trial + " --view chase --out " + path("c.png"));
  ASSERT_EQ(snapshot.status, 0) << snapshot.output;
  EXPECT_NE(snapshot.output.find("at 20.42 s"), std::string::npos) << snapshot.output;
  // A seed that is no trial of the condition, and a condition a scenario does not have.
  const CliResult wrong = runCli("frames " + kSource +
                                 "/tests/golden/golden_study.yaml --condition night --seed "
                                 "13887118946941569128 --at 1 --out " +
                                 path("wrong"));
  EXPECT_EQ(wrong.status, 2);
  EXPECT_NE(wrong.output.find("--seed: no trial of condition 'night'"), std::string::npos);
  const CliResult scenario =
      runCli("snapshot " + kScenario + " --condition night --out " + path("s.png"));
  EXPECT_EQ(scenario.status, 2);
  EXPECT_NE(scenario.output.find("--condition night: only a study file has conditions"),
            std::string::npos)
      << scenario.output;
  EXPECT_FALSE(fs::exists(dir_ / "wrong"));
}

TEST_F(SnapshotCli, RunOutDrawsTheTopViewAndForAFailureTheChaseView) {
  const CliResult r = runCli("run " + shortScenario(0.5) + " --out " + path("run"));
  ASSERT_EQ(r.status, 1) << r.output;  // a timeout: a failed trial
  EXPECT_TRUE(fs::exists(dir_ / "run" / "trial.json"));
  EXPECT_EQ(corridor::sim::render::readRgbPng(path("run/top.png")).width(), 1280);
  EXPECT_EQ(corridor::sim::render::readRgbPng(path("run/chase.png")).width(), 960);
  EXPECT_NE(r.output.find("chase.png"), std::string::npos) << r.output;
}

TEST_F(SnapshotCli, StudyLinksOneTopViewPerConditionFromTheReport) {
  const std::string study = path("study.yaml");
  std::ofstream(study) << "name: tiny\nscenario: " << shortScenario(0.3)
                       << "\ntrials: 2\nseed: 3\nconditions:\n"
                          "  - {name: day-light, lighting: "
                       << kSource << "/scenarios/lighting/daylight.yaml}\n"
                       << "  - {name: night, lighting: " << kSource
                       << "/scenarios/lighting/night.yaml}\n";
  const CliResult r = runCli("study " + study + " --threads 1 --out " + path("study"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(path("study/report.md"));
  std::stringstream report;
  report << in.rdbuf();
  for (const char* file : {"top_day-light.png", "top_night.png"}) {
    EXPECT_NE(report.str().find(std::string("](") + file + ")"), std::string::npos) << file;
    EXPECT_EQ(corridor::sim::render::readRgbPng(path(std::string("study/") + file)).height(), 720);
  }
}

}  // namespace
