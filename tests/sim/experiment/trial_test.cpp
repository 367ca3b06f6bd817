// The closed loop: scenario files, one trial, a small study (threads, shards, merge).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "sim/experiment/study.h"
#include "sim/experiment/study_merge.h"
#include "sim/experiment/trial.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/spec/lighting_spec.h"
#include "sim/spec/spec_error.h"

namespace corridor::sim {
namespace {

const std::string kScenarios = std::string(CORRIDOR_SOURCE_DIR) + "/scenarios/";

std::string jsonOf(const std::vector<experiment::TrialRecord>& records) {
  std::string out;
  for (const auto& r : records) out += experiment::toJsonLine(r) + "\n";
  return out;
}

TEST(ScenarioSpec, PaperTrialLoadsWithThePapersSettings) {
  const spec::ScenarioSpec s = spec::loadScenarioSpec(kScenarios + "paper_trial.yaml");
  EXPECT_EQ(s.robot.name, "pioneer2at");
  EXPECT_EQ(s.world.name, "paper_corridor");
  EXPECT_EQ(s.lighting_name, "daylight");
  EXPECT_DOUBLE_EQ(s.robot.kinect.height_m, 0.39);
  EXPECT_DOUBLE_EQ(s.navigation.velocity.max_linear_mps, 0.75);
  // w_max of Eq. 10 is the robot's maximum rotational velocity (300 deg/s for the P2-AT).
  EXPECT_NEAR(s.navigation.velocity.max_angular_radps, 300.0 * 3.14159265358979323846 / 180.0,
              1e-9);
  EXPECT_DOUBLE_EQ(s.navigation.follow_wall.target_distance_m, 0.3);
  EXPECT_EQ(s.navigation.follow_wall.side, nav::WallSide::kRight);
  EXPECT_DOUBLE_EQ(s.navigation.nd.footprint.front_m, 0.313);  // from the robot file
  EXPECT_NEAR(s.start.y_m + 0.5 * s.world.corridor.width_m, 0.6,
              1e-9);  // 0.6 m from the right wall
  EXPECT_EQ(s.kinect.resolution, sensors::KinectResolution::kQvga);
}

class BadScenario : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(kScenarios);  // relative paths resolve beside the shipped files
    path_ = dir_ / ("bad_scenario_" + std::to_string(::getpid()) + ".yaml");
  }
  void TearDown() override { std::filesystem::remove(path_); }
  void expectError(const std::string& text, int line, const std::string& key,
                   const std::string& problem) {
    std::ofstream(path_) << text;
    try {
      (void)spec::loadScenarioSpec(path_.string());
      FAIL() << "accepted: " << problem;
    } catch (const spec::SpecError& e) {
      EXPECT_EQ(e.where().line, line) << e.what();
      EXPECT_EQ(e.where().key_path, key) << e.what();
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  }
  std::filesystem::path dir_, path_;
};

const std::string kHead =
    "name: t\nworld: ../worlds/paper_corridor.yaml\nrobot: ../worlds/robots/pioneer2at.yaml\n"
    "lighting: lighting/night.yaml\n";

TEST_F(BadScenario, EveryMistakeIsNamed) {
  expectError(kHead + "start: {x_m: 1, y_m: -0.65}\ncolour: red\n", 6, "colour", "unknown key");
  expectError("name: t\nworld: ../worlds/nowhere.yaml\n", 2, "world", "no such file");
  expectError(kHead + "start: {x_m: 1, y_m: -1.1}\n", 5, "start", "overlaps a wall");
  expectError(kHead + "start: {x_m: 5.7, y_m: -0.95}\n", 5, "start",
              "inside or against box 'box_on_path'");
  expectError(
      kHead + "navigation: {follow_wall: {target_distance_m: 2.2}}\nstart: {x_m: 1, y_m: -0.65}\n",
      5, "navigation.follow_wall.target_distance_m", "leaves no room");
  expectError(kHead + "kinect: {resolution: xga}\nstart: {x_m: 1, y_m: -0.65}\n", 5,
              "kinect.resolution", "must be one of vga, qvga");
  expectError(kHead + "navigation: {nd: {sectors: 2}}\nstart: {x_m: 1, y_m: -0.65}\n", 5,
              "navigation.nd.sectors", "must lie in [8, 3600]");
  expectError(kHead + "start: {x_m: 1, y_m: -0.65}\nrandomise: {sun_elevation_deg: [50, 20]}\n", 6,
              "randomise.sun_elevation_deg", "min <= max");
}

// The navigation and Kinect mappings are read through the structs' field lists
// (nav/param_fields.h): a bound or a rule fails at the key written, or at the nearest mapping the
// file wrote when the key is left out; keys that only code sets stay unknown.
TEST_F(BadScenario, ParameterFieldsFailAtTheirKeys) {
  const std::string start = "start: {x_m: 1, y_m: -0.65}\n";
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"navigation: {nd: {security_distance_m: 3}}", "navigation.nd.security_distance_m",
       "must be < max_range_m, got 3"},
      {"navigation: {nd: {sectors: 9}}", "navigation.nd.sectors", "must be even, got 9"},
      {"navigation: {follow_wall: {perpendicular_angle_deg: 30}}",
       "navigation.follow_wall.perpendicular_angle_deg", "must lie in (45, 90], got 30"},
      {"navigation: {perception: {floor_normal_tolerance_deg: 45}}",
       "navigation.perception.floor_normal_tolerance_deg", "must lie in (0, 45), got 45"},
      {"navigation: {perception: {lines: {min_votes: 1}}}", "navigation.perception.lines.min_votes",
       "must lie in [2, 1000000], got 1"},
      {"navigation: {perception: {grid: {log_odds_hit: 1e300}}}",
       "navigation.perception.grid.log_odds_hit", "must be > 0, got 1e+300"},
      {"navigation: {perception: {grid: {log_odds_max: 0.4}}}", "navigation.perception.grid",
       "occupied_log_odds: must lie in [log_odds_min, log_odds_max), got 0.5"},
      {"navigation: {perception: {obstacle_max_height_m: 0.01}}",
       "navigation.perception.obstacle_max_height_m", "must be > floor_band_m, got 0.01"},
      {"navigation: {follow_wall: {robot_half_width_m: 0.1}}",
       "navigation.follow_wall.robot_half_width_m", "unknown key"},
      {"navigation: {nd: {footprint: {front_m: 1}}}", "navigation.nd.footprint", "unknown key"},
      {"navigation: {follow_wall: {side: middle}}", "navigation.follow_wall.side",
       "must be one of left, right"},
      {"navigation: {paper_strict: true, additions: {turn_back: true}}",
       "navigation.additions.turn_back",
       "cannot be true beside paper_strict: true, which turns every addition off"},
      {"navigation: {additions: {held_goal: false}}", "navigation.additions.held_goal",
       "unknown key"},
      {"navigation: {paper_strict: 1}", "navigation.paper_strict", "expected true or false"},
      {"navigation: {paper_strict: true, frame_loss: {client_timeout_s: 0.5}}",
       "navigation.frame_loss.client_timeout_s",
       "cannot be set beside paper_strict: true (the paper states no client timeout)"},
      {"navigation: {frame_loss: {client_timeout_s: -1}}", "navigation.frame_loss.client_timeout_s",
       "must lie in [0, 60], got -1"},
      {"kinect: {firmware: {pattern_lost_fraction: 1}}", "kinect.firmware.pattern_lost_fraction",
       "must lie in [0, 1), got 1"},
      {"kinect: {firmware: {restart_s: 0}}", "kinect.firmware.restart_s",
       "must lie in (0, 60], got 0"},
      {"navigation: {follow_wall: {turn_back: false}}", "navigation.follow_wall.turn_back",
       "unknown key"},
      {"kinect: {min_depth_m: 5}", "kinect", "max_depth_m: must be > min_depth_m, got 4"},
      {"kinect: {min_depth_m: 1, max_depth_m: 0.9}", "kinect.max_depth_m",
       "must be > min_depth_m, got 0.9"},
      {"kinect: {threads: 65}", "kinect.threads", "must lie in [1, 64], got 65"},
      {"kinect: {faults: {light: maybe}}", "kinect.faults.light", "expected true or false"},
      {"kinect: {grazing_start_deg: 60}", "kinect.grazing_start_deg", "unknown key"},
  };
  for (const auto& [line, key, problem] : cases)
    expectError(kHead + line + "\n" + start, 5, key, problem);
}

TEST(ScenarioSpec, ParameterFieldsReadEveryKindOfKey) {
  const std::string text =
      "name: t\nworld: ../worlds/paper_corridor.yaml\nrobot: ../worlds/robots/pioneer2at.yaml\n"
      "lighting: lighting/night.yaml\nstart: {x_m: 1, y_m: -0.65}\n"
      "kinect: {resolution: vga, threads: 4, faults: {light: false}}\n"
      "navigation:\n"
      "  stop_when_lost: false\n"
      "  additions: {turn_back: false, symmetric_velocity: false}\n"
      "  follow_wall: {side: left, perpendicular_angle_deg: 60}\n"
      "  nd: {sectors: 90}\n"
      "  velocity: {max_angular_deg_s: 57.29577951308232}\n"
      "  perception: {floor_normal_tolerance_deg: 7, lines: {n_rho: 300}, grid: {log_odds_hit: "
      "0.7}}\n";
  const spec::ScenarioSpec s = spec::parseScenarioSpec(text, kScenarios + "inline.yaml");
  EXPECT_EQ(s.kinect.resolution, sensors::KinectResolution::kVga);
  EXPECT_EQ(s.kinect.threads, 4);
  EXPECT_FALSE(s.kinect.faults.light);
  EXPECT_TRUE(s.kinect.faults.axial_noise);
  EXPECT_FALSE(s.navigation.stop_when_lost);
  EXPECT_FALSE(s.navigation.additions.turn_back);
  EXPECT_FALSE(s.navigation.additions.symmetric_velocity);
  EXPECT_TRUE(s.navigation.additions.hold_goal_without_walls);
  EXPECT_FALSE(s.navigation.paper_strict);
  EXPECT_EQ(s.navigation.follow_wall.side, nav::WallSide::kLeft);
  // Degrees become radians by one product with pi/180, as before the field lists.
  constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
  EXPECT_EQ(s.navigation.follow_wall.perpendicular_angle_rad, 60.0 * kDegToRad);
  EXPECT_EQ(s.navigation.perception.floor_normal_tolerance_rad, 7.0 * kDegToRad);
  EXPECT_EQ(s.navigation.nd.sectors, 90);
  // The key is in degrees per second: 57.2957795... deg/s is one radian per second.
  EXPECT_NEAR(s.navigation.velocity.max_angular_radps, 1.0, 1e-12);
  EXPECT_EQ(s.navigation.perception.lines.n_rho, 300);
  EXPECT_EQ(s.navigation.perception.grid.log_odds_hit, 0.7f);
}

// A shortened paper trial, to keep tests quick.
spec::ScenarioSpec shortScenario(double seconds) {
  spec::ScenarioSpec s = spec::loadScenarioSpec(kScenarios + "paper_trial.yaml");
  s.success.time_limit_s = seconds;
  return s;
}

TEST(Trial, RecordsAtTheirRatesAndEndsWithANamedOutcome) {
  experiment::Trial trial(shortScenario(2.0), 7);
  const experiment::TrialRecord& r = trial.run();
  EXPECT_NE(r.outcome, experiment::TrialOutcome::kRunning);
  EXPECT_EQ(r.outcome,
            experiment::TrialOutcome::kTimeout);  // 2 s is far too short to traverse 13 m
  EXPECT_NEAR(r.time_s, 2.0, 1e-6);
  EXPECT_EQ(r.frames, 60);              // 30 Hz
  EXPECT_EQ(r.trajectory.size(), 21u);  // 10 Hz, both ends
  // The profile ramps at 0.3 m/s^2: 0.6 m in the first 2 s.
  EXPECT_GT(r.path_length_m, 0.5);
  EXPECT_LT(r.path_length_m, 0.62);
  EXPECT_GT(r.min_clearance_m, 0.1);
  EXPECT_EQ(r.seed, 7u);
}

TEST(Trial, SameSeedSameRecordOtherSeedOtherStart) {
  const spec::ScenarioSpec s = shortScenario(0.75);
  experiment::Trial a(s, 11), b(s, 11), c(s, 12);
  const std::string ja = experiment::toJsonLine(a.run()), jb = experiment::toJsonLine(b.run()),
                    jc = experiment::toJsonLine(c.run());
  EXPECT_EQ(ja, jb);
  EXPECT_NE(ja, jc);
}

TEST(Trial, TheKinectsThreadCountLeavesTheRecordAlone) {
  // The z-buffer draws each thread's rows on their own: a trial in direct sun (segments through
  // Embree too) with its frames over 1 and 3 threads gives the same record.
  spec::ScenarioSpec s = shortScenario(1.5);
  s.lighting = spec::loadLighting(kScenarios + "lighting/direct_sunlight.yaml", s.world);
  s.kinect.threads = 1;
  const std::string one = experiment::toJsonLine(experiment::Trial(s, 5).run());
  s.kinect.threads = 3;
  EXPECT_EQ(one, experiment::toJsonLine(experiment::Trial(s, 5).run()));
}

TEST(Study, TrialSeedsAreFixedByStudySeedConditionAndIndex) {
  EXPECT_EQ(experiment::trialSeed(5, "night", 3), experiment::trialSeed(5, "night", 3));
  EXPECT_NE(experiment::trialSeed(5, "night", 3), experiment::trialSeed(5, "night", 4));
  EXPECT_NE(experiment::trialSeed(5, "night", 3), experiment::trialSeed(5, "daylight", 3));
  EXPECT_NE(experiment::trialSeed(5, "night", 3), experiment::trialSeed(6, "night", 3));
}

TEST(Study, OneOrTwoThreadsAndShardsGiveTheSameBytes) {
  spec::StudySpec study = spec::loadStudySpec(kScenarios + "table1.yaml");
  study.trials = 3;            // 6 trials in all
  study.conditions.resize(2);  // daylight, direct_sunlight
  for (auto& c : study.conditions) c.scenario.success.time_limit_s = 0.5;
  const auto serial = experiment::runStudy(study, 1, 0, 1);
  const auto parallel = experiment::runStudy(study, 2, 0, 1);
  ASSERT_EQ(serial.size(), 6u);
  EXPECT_EQ(jsonOf(serial), jsonOf(parallel));
  const auto shard0 = experiment::runStudy(study, 2, 0, 2);
  const auto shard1 = experiment::runStudy(study, 1, 1, 2);
  EXPECT_EQ(shard0.size(), 4u);  // indices 0 and 2 of each condition
  const auto merged = experiment::mergeTrials({shard1, shard0}, {"daylight", "direct_sunlight"});
  EXPECT_EQ(jsonOf(serial), jsonOf(merged));
  // Trials cycle over the study's corridors.
  EXPECT_EQ(serial[0].world, "paper_corridor");
  EXPECT_EQ(serial[1].world, "narrow_doors_corridor");
}

TEST(Study, AFailedProgressCallbackStopsEveryThreadAndIsThrownOnce) {
  // What a journal that can no longer be written does: the first error is the study's.
  spec::StudySpec study = spec::loadStudySpec(kScenarios + "table1.yaml");
  study.trials = 4;  // 12 trials in all
  for (auto& c : study.conditions) c.scenario.success.time_limit_s = 0.3;
  experiment::StudyRunOptions options;
  options.threads = 2;
  int calls = 0;
  options.progress = [&calls](const experiment::TrialRecord&, double) {
    if (++calls >= 2) throw std::runtime_error("journal " + std::to_string(calls));
  };
  try {
    (void)experiment::runStudy(study, options);
    ADD_FAILURE() << "the failure was not thrown";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "journal 2");
  }
  // The trial running beside the failed one finishes; none starts after.
  EXPECT_GE(calls, 2);
  EXPECT_LE(calls, 3);
}

}  // namespace
}  // namespace corridor::sim
