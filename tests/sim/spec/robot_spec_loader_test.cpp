#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "sim/spec/robot_spec.h"
#include "sim/spec/spec_error.h"

namespace corridor::sim {
namespace {

const std::string kRobots = std::string(CORRIDOR_SOURCE_DIR) + "/worlds/robots/";
constexpr double kDeg = std::numbers::pi / 180.0;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string replaceFirst(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

void expectError(const std::string& text, int line, const std::string& key_path,
                 const std::string& problem) {
  try {
    (void)spec::parseRobotSpec(text, "r.yaml");
    FAIL() << "accepted a bad robot; expected " << problem;
  } catch (const spec::SpecError& e) {
    EXPECT_EQ(e.where().line, line) << e.what();
    EXPECT_EQ(e.where().key_path, key_path) << e.what();
    EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
  }
}

TEST(RobotSpecLoader, Pioneer3dxLoadsWithPublishedFigures) {
  const spec::RobotSpec r = spec::loadRobotSpec(kRobots + "pioneer3dx.yaml");
  EXPECT_EQ(r.name, "pioneer3dx");
  EXPECT_EQ(r.drive, spec::DriveType::kDifferential);
  EXPECT_DOUBLE_EQ(r.footprint.front_m + r.footprint.rear_m, 0.511);
  EXPECT_DOUBLE_EQ(r.footprint.width_m, 0.425);
  EXPECT_DOUBLE_EQ(r.chassis.mass_kg, 9.0);
  EXPECT_DOUBLE_EQ(r.wheels.diameter_m, 0.195);
  EXPECT_DOUBLE_EQ(r.wheels.track_m, 0.33);
  EXPECT_DOUBLE_EQ(r.effective_track_m, 0.33);
  EXPECT_DOUBLE_EQ(r.limits.max_speed_mps, 1.2);
  EXPECT_NEAR(r.limits.max_turn_rate_radps, 300 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(r.limits.accel_mps2, 0.3);
  EXPECT_DOUBLE_EQ(r.limits.decel_mps2, 0.6);
  EXPECT_DOUBLE_EQ(r.kinect.height_m, 0.39);
  EXPECT_NEAR(r.kinect.pitch_down_rad, 12 * kDeg, 1e-12);
}

TEST(RobotSpecLoader, Pioneer2atIsASkidSteerAtThePapersSpeed) {
  const spec::RobotSpec r = spec::loadRobotSpec(kRobots + "pioneer2at.yaml");
  EXPECT_EQ(r.drive, spec::DriveType::kSkidSteer);
  EXPECT_DOUBLE_EQ(r.footprint.front_m + r.footprint.rear_m, 0.626);
  EXPECT_DOUBLE_EQ(r.footprint.width_m, 0.505);
  EXPECT_DOUBLE_EQ(r.wheels.diameter_m, 0.215);
  EXPECT_DOUBLE_EQ(r.limits.max_speed_mps, 0.75);
  EXPECT_GT(r.effective_track_m, r.wheels.track_m);
}

TEST(RobotSpecLoader, BadRobotsAreRejectedWithTheirLine) {
  const std::string dx = readFile(kRobots + "pioneer3dx.yaml");
  const std::string at = readFile(kRobots + "pioneer2at.yaml");
  expectError(replaceFirst(dx, "drive: differential", "drive: tracks"), lineOf(dx, "drive:"),
              "drive", "must be one of differential, skid_steer");
  expectError(replaceFirst(dx, "mass_kg: 9.0", "mass_kg: -9.0"), lineOf(dx, "mass_kg: 9.0"),
              "chassis.mass_kg", "must be > 0");
  expectError(replaceFirst(dx, "track_m: 0.330", "track_m: 0.60"), lineOf(dx, "track_m: 0.330"),
              "wheels.track_m", "stick out of the footprint");
  expectError(replaceFirst(dx, "pitch_deg: 12", "pitch_deg: 95"), lineOf(dx, "pitch_deg: 12"),
              "kinect.pitch_deg", "must lie in [-80, 80]");
  expectError(replaceFirst(dx, "height_m: 0.39", "height_m: 0.1"), lineOf(dx, "height_m: 0.39"),
              "kinect.height_m", "on top of the chassis");
  expectError(replaceFirst(dx, "caster:", "castor:"), lineOf(dx, "caster:"), "caster",
              "required key is missing");
  expectError(replaceFirst(at, "odometry:", "caster: {diameter_m: 0.1}\nodometry:"),
              lineOf(at, "odometry:"), "caster", "a skid-steer robot has no caster");
  expectError(replaceFirst(at, "effective_track_m: 0.56", "effective_track_m: 0.2"),
              lineOf(at, "effective_track_m: 0.56"), "odometry.effective_track_m",
              "cannot be below wheels.track_m");
  expectError(replaceFirst(at, "wheelbase_m: 0.250", "wheel_base_m: 0.250"),
              lineOf(at, "wheelbase_m"), "wheels.wheelbase_m", "is 'wheel_base_m' a misspelling?");
}

}  // namespace
}  // namespace corridor::sim
