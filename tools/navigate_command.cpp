#include "tools/navigate_command.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>

#include "sim/io/atomic_file.h"
#include "sim/io/navigator_record_json.h"
#include "sim/rosbag/bag_navigation.h"
#include "sim/rosbag/bag_poses.h"
#include "sim/rosbag/bag_reader.h"
#include "sim/rosbag/navigator_messages.h"
#include "sim/spec/robot_spec.h"
#include "sim/spec/scenario_spec.h"
#include "sim/spec/spec_error.h"
#include "tools/io_failure.h"
#include "tools/output_folder.h"

namespace corridor::tools {

namespace {

// The stack's parameters and the mount: the scenario's or the robot file's, then the flags'.
bool robotSetUp(const NavigateOptions& o, sim::rosbag::BagNavigationOptions& setup,
                std::ostream& errors) {
  try {
    if (!o.scenario_file.empty()) {
      const sim::spec::ScenarioSpec scenario = sim::spec::loadScenarioSpec(o.scenario_file);
      setup.navigation = scenario.navigation;
      setup.mount = scenario.robot.kinect;
    }
    if (!o.robot_file.empty()) setup.mount = sim::spec::loadRobotSpec(o.robot_file).kinect;
  } catch (const sim::spec::SpecError& e) {
    errors << e.what() << '\n';
    return false;
  }
  if (o.camera_height_m) setup.mount.height_m = *o.camera_height_m;
  if (o.camera_pitch_deg) setup.mount.pitch_down_rad = *o.camera_pitch_deg * std::numbers::pi / 180;
  try {
    setup.mount.validate();
  } catch (const std::invalid_argument& e) {
    errors << "corridor-sim: navigate: --camera-height/--camera-pitch-deg: " << e.what() << '\n';
    return false;
  }
  return true;
}

}  // namespace

int navigateCommand(const NavigateOptions& o, std::ostream& out, std::ostream& errors) {
  sim::rosbag::BagNavigationOptions setup;
  setup.depth_topic = o.depth_topic;
  setup.camera_info_topic = o.camera_info_topic;
  setup.odometry_topic = o.odometry_topic;
  setup.odom_frame = o.odom_frame;
  setup.base_frame = o.base_frame;
  if (!robotSetUp(o, setup, errors)) return kBadInput;
  if (!o.bag_out.empty() &&
      !outputFileWritable("navigate: --bag-out", o.bag_out, o.overwrite, errors))
    return kBadInput;
  // A folder holding results is refused before the bag is read; with --overwrite its results are
  // removed only once the bag has been navigated, so that a bad bag leaves them as they were.
  if (!o.overwrite) {
    const int made = prepareResultFolder(o.out_dir, false, errors);
    if (made != 0) return made;
  }
  std::ostringstream records;
  sim::rosbag::BagNavigationCounts counts;
  try {
    std::unique_ptr<sim::rosbag::BagWriter> bag_out;
    if (!o.bag_out.empty()) bag_out = std::make_unique<sim::rosbag::BagWriter>(o.bag_out);
    const sim::rosbag::NavigatorTopics topics;
    counts = sim::rosbag::navigateBag(o.bag_file, setup, [&](const auto& step) {
      records << sim::io::navigatorRecordJson(step.navigator.output(),
                                              step.navigator.perception().result(),
                                              sim::io::JsonLayout::kOneLine);
      if (bag_out) {
        // The pose it navigated at, so that the markers (base_link) stand in odom on their own.
        bag_out->writeTransforms(
            "/tf", step.frame.stamp_s,
            {{o.odom_frame, o.base_frame, sim::rosbag::bagPose(step.odometry)}});
        sim::rosbag::writeNavigatorMessages(*bag_out, topics, step.frame.stamp_s, step.navigator);
      }
    });
    if (bag_out) bag_out->close();
  } catch (const sim::io::IoError& e) {  // the --bag-out file, or the bag cannot be read
    return reportIoError("navigate", e, errors);
  } catch (const std::runtime_error& e) {  // BagError: not a bag, or not one it can navigate
    errors << "corridor-sim: navigate: " << e.what() << '\n';
    return kBadInput;
  }
  if (o.overwrite) {
    const int made = prepareResultFolder(o.out_dir, true, errors);
    if (made != 0) return made;
  }
  const std::string nav_path = (std::filesystem::path(o.out_dir) / "nav.jsonl").string();
  try {
    sim::io::writeFileAtomically(nav_path, records.str());
  } catch (const sim::io::IoError& e) {
    return reportIoError("navigate", e, errors);
  }
  out << counts.frames << " frames navigated";
  if (counts.without_odometry > 0) out << ", " << counts.without_odometry << " without odometry";
  out << "; wrote " << nav_path << (o.bag_out.empty() ? "" : " and " + o.bag_out) << '\n';
  return 0;
}

Subcommand addNavigateCommand(CLI::App& app) {
  auto options = std::make_shared<NavigateOptions>();
  NavigateOptions& o = *options;
  auto* command = app.add_subcommand(
      "navigate", "Run the navigation stack offline on a ROS bag; write nav.jsonl (and a bag)");
  command->add_option("bag", o.bag_file, "ROS 1 bag with depth images, camera info, odometry")
      ->required();
  command->add_option("--out", o.out_dir, "write nav.jsonl here")->required();
  addOverwriteFlag(*command, o.overwrite);
  command->add_option("--depth-topic", o.depth_topic, "sensor_msgs/Image, 16UC1 mm or 32FC1 m")
      ->capture_default_str();
  command->add_option("--camera-info-topic", o.camera_info_topic, "sensor_msgs/CameraInfo")
      ->capture_default_str();
  command->add_option("--odom-topic", o.odometry_topic, "nav_msgs/Odometry, or a /tf topic")
      ->capture_default_str();
  command->add_option("--odom-frame", o.odom_frame, "odometry frame of /tf")->capture_default_str();
  command->add_option("--base-frame", o.base_frame, "robot frame of /tf")->capture_default_str();
  auto* scenario = command->add_option("--scenario", o.scenario_file,
                                       "navigation parameters and camera mount of this scenario");
  command->add_option("--robot", o.robot_file, "camera mount of this robot file")
      ->excludes(scenario);
  command->add_option("--camera-height", o.camera_height_m, "camera height above the floor, m")
      ->check(finiteNumber());
  command->add_option("--camera-pitch-deg", o.camera_pitch_deg, "camera pitch down, degrees")
      ->check(finiteNumber());
  command->add_option("--bag-out", o.bag_out, "write the commands and markers as a bag");
  return {command, [options] { return navigateCommand(*options, std::cout, std::cerr); }};
}

}  // namespace corridor::tools
