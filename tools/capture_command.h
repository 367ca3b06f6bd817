#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include "tools/cli_flags.h"

namespace corridor::tools {

/// What `corridor-sim capture` is asked to do: one Kinect frame from a pose in a world.
struct CaptureOptions {
  std::string world_file;
  std::string robot_file;
  std::string lighting_file;  ///< empty: the night preset's physics (ambient only, no sun)
  double x_m = 2.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  std::string resolution = "vga";  ///< vga | qvga
  std::string caster = "raster";   ///< raster | embree | bullet
  bool faults = true;
  std::uint64_t seed = 1;
  std::string out_dir;
  bool overwrite = false;  ///< replace the results already in out_dir (else refused)
};

/// Captures the frame and writes depth.png (16-bit mm), preview.png (false colour), cloud.pcd and
/// stats.txt into out_dir. Returns 0, or 2 for a bad input (one line on `errors`).
int runCapture(const CaptureOptions& options, std::ostream& out, std::ostream& errors);

/// Adds `capture WORLD ROBOT --out DIR [--lighting --x --y --yaw-deg --resolution --caster
/// --no-faults --seed --overwrite]` to `app`.
Subcommand addCaptureCommand(CLI::App& app);

}  // namespace corridor::tools
