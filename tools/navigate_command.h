#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "tools/cli_flags.h"

namespace corridor::tools {

/// What `corridor-sim navigate` is asked to do: the navigation stack offline on a recorded bag.
struct NavigateOptions {
  std::string bag_file;
  std::string out_dir;
  bool overwrite = false;
  std::string depth_topic = "/camera/depth/image_raw";
  std::string camera_info_topic = "/camera/depth/camera_info";
  std::string odometry_topic = "/odom";  ///< nav_msgs/Odometry, or /tf
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  /// The navigation parameters and camera mount of this scenario (default: the paper's).
  std::string scenario_file;
  std::string robot_file;                  ///< the camera mount of this robot instead
  std::optional<double> camera_height_m;   ///< overrides the mount's height
  std::optional<double> camera_pitch_deg;  ///< overrides the mount's downward pitch
  std::string bag_out;                     ///< empty: none; else the commands and markers as a bag
};

/// Runs the navigator over the bag's depth frames and writes out_dir/nav.jsonl, one record per
/// frame (see sim/io/navigator_record_json.h), and with bag_out a bag of its commands, local maps
/// and markers with the odometry it used on /tf. Returns 0, or 2 for a bad input (a flag, a file,
/// the bag: one line on `errors`).
int navigateCommand(const NavigateOptions& options, std::ostream& out, std::ostream& errors);

/// Adds `navigate BAG --out DIR [topics, frames, --scenario | --robot, mount, --bag-out]`.
Subcommand addNavigateCommand(CLI::App& app);

}  // namespace corridor::tools
