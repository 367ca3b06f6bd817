#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "nav/navigator.h"
#include "nav/pose2.h"
#include "sensors/kinect.h"
#include "sensors/lighting.h"
#include "sim/spec/controller_spec.h"
#include "sim/spec/robot_spec.h"
#include "sim/spec/world_spec.h"

namespace corridor::sim::spec {

/// A closed interval a value is drawn from uniformly; min == max is a fixed value.
struct UniformRange {
  double min = 0.0;
  double max = 0.0;
};

/// What varies from trial to trial, each drawn from the trial seed.
struct RandomisationSpec {
  double start_x_jitter_m = 0.0;    ///< the start moves by U(-j, j) along x
  double start_y_jitter_m = 0.0;    ///< and across
  double heading_jitter_rad = 0.0;  ///< the start heading turns by U(-j, j)
  double box_jitter_m = 0.0;        ///< every box moves by U(-j, j) in x and y (kept on the floor)
  bool sun_azimuth = false;         ///< draw the sun's azimuth from sun_azimuth_rad
  UniformRange sun_azimuth_rad;
  /// sun_azimuth_rad is a compass azimuth (clockwise from north), turned into each trial's
  /// world by its bearing, so that one sky serves corridors of different bearings.
  bool sun_azimuth_compass = false;
  bool sun_elevation = false;  ///< draw the sun's elevation from sun_elevation_rad
  UniformRange sun_elevation_rad;
};

/// When a trial passes or fails.
struct SuccessRule {
  double time_limit_s = 60.0;       ///< not past the exit by then: timeout
  double stuck_time_s = 10.0;       ///< no progress along the corridor for this long: stuck
  double stuck_progress_m = 0.2;    ///< progress smaller than this does not count
  double tipped_uprightness = 0.5;  ///< chassis up-axis cosine below this: tipped
};

/// Everything a scenario YAML file says, with the files it names loaded.
struct ScenarioSpec {
  std::string name;
  std::string source_file;
  std::string world_file;
  WorldSpec world;
  std::string robot_file;
  RobotSpec robot;
  sensors::KinectParams kinect;
  std::string lighting_name;
  /// The light in `world`'s frame (a sun placed by place and time already turned by its bearing).
  sensors::Lighting lighting;
  /// For a sun the lighting file placed by latitude, date and solar time: its azimuth clockwise
  /// from north, kept so that the scenario can be moved to another world; else empty.
  std::optional<double> sun_compass_azimuth_rad;
  nav::NavigatorParams navigation;
  /// What drives the robot: the paper's stack (set by `navigation`) unless the file names another.
  ControllerSpec controller;
  nav::Pose2 start;
  SuccessRule success;
  std::uint64_t seed = 1;
  RandomisationSpec randomise;
  double physics_dt_s = 1.0 / 240.0;
};

/// Points the scenario's sun for its `world`: a sun placed by latitude, date and solar time
/// (sun_compass_azimuth_rad) gets that world's azimuth; any other sun stays as it is. Call it after
/// giving the scenario another world.
void turnSunToWorld(ScenarioSpec& scenario);

/// Reads and checks a scenario file and the world, robot and lighting files it names (paths
/// relative to the scenario file). Throws SpecError (`FILE:LINE:COL: key.path: problem`).
ScenarioSpec loadScenarioSpec(const std::string& path);

/// Same as loadScenarioSpec, from text, naming it `file_name` in messages; the files it names are
/// found relative to `file_name`'s folder.
ScenarioSpec parseScenarioSpec(const std::string& text, const std::string& file_name);

}  // namespace corridor::sim::spec
