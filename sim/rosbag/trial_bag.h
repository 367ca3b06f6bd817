#pragma once

#include <memory>
#include <string>

#include "sim/experiment/trial.h"
#include "sim/rosbag/navigator_messages.h"

namespace corridor::sim::rosbag {

/// The topics of a trial's bag (docs/rosbags.md lists each with its type).
struct TrialBagTopics {
  std::string tf = "/tf";
  std::string depth_image = "/camera/depth/image_raw";
  std::string camera_info = "/camera/depth/camera_info";
  std::string points = "/camera/depth/points";
  std::string odometry = "/odom";
  std::string ground_truth = "/ground_truth/pose";
  /// std_msgs/Bool true in each frame slot in which the Kinect delivered no frame (its firmware
  /// restarting the projector); such a slot has no depth image and no navigator messages.
  std::string stalled = "/corridor/kinect_stalled";
  NavigatorTopics navigator;  ///< /cmd_vel and the /corridor/ topics
};

/// What a trial's bag holds beyond the messages every frame has.
struct TrialBagOptions {
  /// The point cloud of every n-th frame, from the first; 0: none (a VGA cloud is 3.7 MB).
  int points_every = 10;
  /// The depth image as 32FC1 metres (the navigator's own floats) instead of 16UC1 millimetres.
  bool depth_in_metres = false;
};

/// Records a trial into a ROS 1 bag, one set of messages per Kinect frame, stamped with the
/// frame's simulated time: the transforms map -> odom (ground truth against odometry), odom ->
/// base_link (the wheel odometry the navigator received) and base_link -> the camera (the
/// nominal mount the navigator uses), the depth image (16UC1 mm) and camera info, the cloud
/// every n-th frame, the odometry, the command, the true pose, the navigator's local obstacle
/// map and its skirting lines and Nearness Diagram as markers.
class TrialBagRecorder {
 public:
  /// Starts the bag at `path` (it appears on finish()). Throws std::invalid_argument for a
  /// negative points_every, io::IoError when the file cannot be made.
  TrialBagRecorder(const std::string& path, const TrialBagOptions& options = {});
  ~TrialBagRecorder();
  TrialBagRecorder(const TrialBagRecorder&) = delete;
  TrialBagRecorder& operator=(const TrialBagRecorder&) = delete;

  /// Writes the frame `trial` has just sensed and decided on (call it from the trial's frame
  /// observer, when the robot stands where the frame was taken). Throws io::IoError when the bag
  /// cannot take it (the partial file is then gone).
  void addFrame(const experiment::Trial& trial);
  /// Closes the bag and moves it into place. Throws io::IoError.
  void finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs `trial` to its end, recording its frames into a bag at `path`, and returns its record.
/// A bag that cannot be created throws io::IoError at once, before the trial runs; when a later
/// write fails, recording stops and the partial file goes, the trial runs on to its end
/// (trial.record() then holds the outcome) and the io::IoError is thrown.
const experiment::TrialRecord& runTrialIntoBag(experiment::Trial& trial, const std::string& path,
                                               const TrialBagOptions& options = {});

}  // namespace corridor::sim::rosbag
