#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "nav/navigator.h"

namespace corridor::sim::rosbag {

/// Where `navigateBag` finds its inputs in a bag, and the robot it runs for.
struct BagNavigationOptions {
  std::string depth_topic = "/camera/depth/image_raw";  ///< sensor_msgs/Image, 16UC1 mm or 32FC1 m
  std::string camera_info_topic = "/camera/depth/camera_info";  ///< sensor_msgs/CameraInfo
  /// nav_msgs/Odometry, or tf2_msgs/TFMessage whose odom_frame -> base_frame edges are the pose.
  std::string odometry_topic = "/odom";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  nav::CameraMount mount;           ///< the camera on the robot (the nominal mount)
  nav::NavigatorParams navigation;  ///< the stack's parameters
};

/// One depth frame of the bag as the navigator took it.
struct BagNavigationStep {
  const nav::DepthFrame& frame;
  const nav::Pose2& odometry;       ///< the pose at the frame's stamp
  const nav::Navigator& navigator;  ///< its output() is this frame's
};

/// How many of the bag's depth frames the navigator took, and how many it could not: frames
/// before the first odometry or after the last have no pose.
struct BagNavigationCounts {
  std::size_t frames = 0;
  std::size_t without_odometry = 0;
};

/// Runs the paper's navigation stack offline over a bag's depth frames, in stamp order, each with
/// the intrinsics of the camera info at or before it and the odometry at its stamp (the message
/// of that stamp, else interpolated between the two around it), calling `on_frame` after each.
/// Throws BagError, naming the bag, the topic and what is wrong, for a missing topic, a topic of
/// the wrong type, a depth encoding other than 16UC1 or 32FC1, an image whose size differs from
/// its camera info, stamps that go back, no camera info before a frame, or a truncated bag.
BagNavigationCounts navigateBag(const std::string& path, const BagNavigationOptions& options,
                                const std::function<void(const BagNavigationStep&)>& on_frame);

}  // namespace corridor::sim::rosbag
