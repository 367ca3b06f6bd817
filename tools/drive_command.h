#pragma once

#include <ostream>
#include <string>
#include "tools/cli_flags.h"

namespace corridor::tools {

/// What `corridor-sim drive` is asked to do: hold one (v, w) command in a world, open loop.
struct DriveOptions {
  std::string world_file;
  std::string robot_file;
  double linear_mps = 0.5;
  double angular_radps = 0.0;
  double duration_s = 10.0;
  double start_x_m = 0.0;  ///< NaN: the world's entrance line
  double start_y_m = 0.0;
  double start_yaw_rad = 0.0;
  std::string trajectory_csv;  ///< empty: no file
};

/// Runs the drive and prints a summary (where the robot ended, odometry error, contacts).
/// Returns 0, or 2 when an input is bad (with one line on `errors`).
int runDrive(const DriveOptions& options, std::ostream& out, std::ostream& errors);

/// Adds `drive WORLD ROBOT [--v --w --seconds --start-x --start-y --start-yaw-deg
/// --trajectory]` to `app`.
Subcommand addDriveCommand(CLI::App& app);

}  // namespace corridor::tools
