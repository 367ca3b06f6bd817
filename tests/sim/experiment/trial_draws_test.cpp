// The trial's random draws: a pure function of the scenario and the seed, bounded by the
// scenario's ranges, and what the Trial is built from.
#include "sim/experiment/trial_draws.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>

#include "sim/experiment/trial.h"

namespace corridor::sim {
namespace {

const std::string kScenarios = std::string(CORRIDOR_SOURCE_DIR) + "/scenarios/";

// The paper's trial (start, heading and box jitter) with the sun drawn too.
spec::ScenarioSpec randomisedScenario() {
  spec::ScenarioSpec s = spec::loadScenarioSpec(kScenarios + "paper_trial.yaml");
  s.randomise.sun_azimuth = true;
  s.randomise.sun_azimuth_rad = {1.6, 2.2};
  s.randomise.sun_elevation = true;
  s.randomise.sun_elevation_rad = {0.6, 0.95};
  return s;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Bit for bit: "the same draws" means the same doubles, not nearly.
bool sameDraws(const experiment::TrialDraws& a, const experiment::TrialDraws& b) {
  if (a.boxes.size() != b.boxes.size()) return false;
  for (std::size_t i = 0; i < a.boxes.size(); ++i) {
    if (!sameBits(a.boxes[i].x_m, b.boxes[i].x_m) || !sameBits(a.boxes[i].y_m, b.boxes[i].y_m)) {
      return false;
    }
  }
  return sameBits(a.start.x_m, b.start.x_m) && sameBits(a.start.y_m, b.start.y_m) &&
         sameBits(a.start.yaw_rad, b.start.yaw_rad) &&
         a.sun_azimuth_rad.has_value() == b.sun_azimuth_rad.has_value() &&
         a.sun_elevation_rad.has_value() == b.sun_elevation_rad.has_value() &&
         (!a.sun_azimuth_rad || sameBits(*a.sun_azimuth_rad, *b.sun_azimuth_rad)) &&
         (!a.sun_elevation_rad || sameBits(*a.sun_elevation_rad, *b.sun_elevation_rad));
}

TEST(TrialDraws, TheSameScenarioAndSeedGiveTheSameDraws) {
  const spec::ScenarioSpec scenario = randomisedScenario();
  ASSERT_FALSE(scenario.world.boxes.empty());
  for (const std::uint64_t seed : {0ULL, 1ULL, 42ULL, 0xffffffffffffffffULL}) {
    const experiment::TrialDraws first = experiment::drawTrial(scenario, seed);
    // Other draws in between must not matter: nothing is carried from call to call.
    (void)experiment::drawTrial(scenario, seed + 1);
    EXPECT_TRUE(sameDraws(first, experiment::drawTrial(scenario, seed))) << seed;
    EXPECT_TRUE(sameDraws(first, experiment::drawTrial(spec::ScenarioSpec(scenario), seed)));
  }
}

TEST(TrialDraws, TheDrawsChangeWithTheSeed) {
  const spec::ScenarioSpec scenario = randomisedScenario();
  std::set<double> start_x, box_y, azimuth, elevation;
  constexpr int kSeeds = 50;
  for (std::uint64_t seed = 1; seed <= kSeeds; ++seed) {
    const experiment::TrialDraws d = experiment::drawTrial(scenario, seed);
    start_x.insert(d.start.x_m);
    box_y.insert(d.boxes.back().y_m);
    azimuth.insert(*d.sun_azimuth_rad);
    elevation.insert(*d.sun_elevation_rad);
  }
  // Continuous draws: every seed its own value (a clamped box could repeat, the start cannot).
  EXPECT_EQ(start_x.size(), static_cast<std::size_t>(kSeeds));
  EXPECT_GT(box_y.size(), static_cast<std::size_t>(kSeeds / 2));
  EXPECT_EQ(azimuth.size(), static_cast<std::size_t>(kSeeds));
  EXPECT_EQ(elevation.size(), static_cast<std::size_t>(kSeeds));
}

TEST(TrialDraws, TheScenariosRangesBoundTheDraws) {
  const spec::ScenarioSpec scenario = randomisedScenario();
  const spec::RandomisationSpec& r = scenario.randomise;
  const spec::WorldSpec& world = scenario.world;
  const double half_free = 0.5 * world.corridor.width_m - world.skirting.thickness_m;
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const experiment::TrialDraws d = experiment::drawTrial(scenario, seed);
    EXPECT_LE(std::abs(d.start.x_m - scenario.start.x_m), r.start_x_jitter_m);
    EXPECT_LE(std::abs(d.start.y_m - scenario.start.y_m), r.start_y_jitter_m);
    EXPECT_LE(std::abs(d.start.yaw_rad - scenario.start.yaw_rad), r.heading_jitter_rad);
    ASSERT_EQ(d.boxes.size(), world.boxes.size());
    for (std::size_t i = 0; i < d.boxes.size(); ++i) {
      const spec::BoxSpec& box = world.boxes[i];
      const double reach = 0.5 * std::hypot(box.size_m[0], box.size_m[1]);
      // Within the jitter of where the world puts it, unless the clamp moved it back...
      EXPECT_LE(std::abs(d.boxes[i].x_m - box.x_m), r.box_jitter_m + 1e-12) << box.name;
      // ...and always wholly on the free floor, whatever its yaw.
      EXPECT_GE(d.boxes[i].x_m, reach) << box.name;
      EXPECT_LE(d.boxes[i].x_m, world.corridor.length_m - reach) << box.name;
      EXPECT_LE(std::abs(d.boxes[i].y_m), std::max(0.0, half_free - reach)) << box.name;
    }
    EXPECT_GE(*d.sun_azimuth_rad, r.sun_azimuth_rad.min);
    EXPECT_LT(*d.sun_azimuth_rad, r.sun_azimuth_rad.max);
    EXPECT_GE(*d.sun_elevation_rad, r.sun_elevation_rad.min);
    EXPECT_LT(*d.sun_elevation_rad, r.sun_elevation_rad.max);
  }
}

TEST(TrialDraws, BoxesJitteredFarStayWhollyOnTheFreeFloor) {
  // A jitter of 2 m would push boxes into the walls and past the ends: the clamp holds them.
  spec::ScenarioSpec scenario = randomisedScenario();
  scenario.randomise.box_jitter_m = 2.0;
  const spec::WorldSpec& world = scenario.world;
  const double half_free = 0.5 * world.corridor.width_m - world.skirting.thickness_m;
  int clamped = 0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const experiment::TrialDraws d = experiment::drawTrial(scenario, seed);
    for (std::size_t i = 0; i < d.boxes.size(); ++i) {
      const spec::BoxSpec& box = world.boxes[i];
      const double reach = 0.5 * std::hypot(box.size_m[0], box.size_m[1]);
      const double y_limit = std::max(0.0, half_free - reach);
      // Rounding of box + jitter aside, never further than the jitter (the box starts inside).
      EXPECT_LE(std::abs(d.boxes[i].x_m - box.x_m), scenario.randomise.box_jitter_m + 1e-12);
      EXPECT_LE(std::abs(d.boxes[i].y_m - box.y_m), scenario.randomise.box_jitter_m + 1e-12);
      EXPECT_GE(d.boxes[i].x_m, reach) << box.name;
      EXPECT_LE(d.boxes[i].x_m, world.corridor.length_m - reach) << box.name;
      EXPECT_LE(std::abs(d.boxes[i].y_m), y_limit) << box.name;
      clamped += std::abs(d.boxes[i].y_m) == y_limit ? 1 : 0;
    }
  }
  EXPECT_GT(clamped, 0);  // the clamp was exercised, not only never needed
}

TEST(TrialDraws, NothingRandomisedDrawsNothing) {
  spec::ScenarioSpec scenario = randomisedScenario();
  scenario.randomise = {};
  const experiment::TrialDraws d = experiment::drawTrial(scenario, 7);
  EXPECT_TRUE(sameBits(d.start.x_m, scenario.start.x_m));
  EXPECT_TRUE(sameBits(d.start.y_m, scenario.start.y_m));
  EXPECT_TRUE(sameBits(d.start.yaw_rad, scenario.start.yaw_rad));
  EXPECT_FALSE(d.sun_azimuth_rad.has_value());
  EXPECT_FALSE(d.sun_elevation_rad.has_value());
}

TEST(TrialDraws, AZeroJitterTakesNoNumberFromTheStream) {
  // Without box jitter the start takes the stream's first numbers, as in a world without boxes:
  // a scenario's draws do not shift because a range it does not use is listed before them.
  spec::ScenarioSpec still_boxes = randomisedScenario();
  still_boxes.randomise.box_jitter_m = 0.0;
  spec::ScenarioSpec no_boxes = still_boxes;
  no_boxes.world.boxes.clear();
  const experiment::TrialDraws a = experiment::drawTrial(still_boxes, 3);
  experiment::TrialDraws b = experiment::drawTrial(no_boxes, 3);
  b.boxes = a.boxes;
  EXPECT_TRUE(sameDraws(a, b));
}

TEST(TrialDraws, TheTrialIsBuiltFromItsDraws) {
  const spec::ScenarioSpec scenario = randomisedScenario();
  const std::uint64_t seed = 11;
  const experiment::TrialDraws d = experiment::drawTrial(scenario, seed);
  const experiment::Trial trial(scenario, seed);
  const auto& boxes = trial.world().spec().boxes;
  ASSERT_EQ(boxes.size(), d.boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_TRUE(sameBits(boxes[i].x_m, d.boxes[i].x_m)) << boxes[i].name;
    EXPECT_TRUE(sameBits(boxes[i].y_m, d.boxes[i].y_m)) << boxes[i].name;
  }
  // Odometry starts at the start pose as given (the chassis' pose has passed through Bullet).
  const nav::Pose2& start = trial.robot().odometry().pose();
  EXPECT_TRUE(sameBits(start.x_m, d.start.x_m));
  EXPECT_TRUE(sameBits(start.y_m, d.start.y_m));
  EXPECT_TRUE(sameBits(start.yaw_rad, d.start.yaw_rad));
  EXPECT_TRUE(sameBits(trial.lighting().sun_azimuth_rad, *d.sun_azimuth_rad));
  EXPECT_TRUE(sameBits(trial.lighting().sun_elevation_rad, *d.sun_elevation_rad));
}

}  // namespace
}  // namespace corridor::sim
