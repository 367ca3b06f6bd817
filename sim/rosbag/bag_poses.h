#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "nav/pose2.h"
#include "sim/rosbag/bag_messages.h"

namespace corridor::sim::rosbag {

/// Frame names: REP-105's map, odom and base_link, and the openni drivers' depth optical frame.
inline constexpr const char* kMapFrame = "map";
inline constexpr const char* kOdomFrame = "odom";
inline constexpr const char* kBaseFrame = "base_link";
inline constexpr const char* kDepthFrame = "camera_depth_optical_frame";

/// A transform as a bag's translation and unit quaternion (normalised: Bullet's single-precision
/// rotations are orthonormal to about 1e-7, and RViz warns of quaternions that are not unit).
inline BagPose bagPose(const Eigen::Isometry3d& transform) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(transform.rotation()).normalized();
  const Eigen::Vector3d t = transform.translation();
  return {{t.x(), t.y(), t.z()}, {q.x(), q.y(), q.z(), q.w()}};
}

/// A planar pose as a transform of the floor's frame: z = 0, turned about z.
inline Eigen::Isometry3d isometryOf(const nav::Pose2& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(pose.x_m, pose.y_m, 0.0));
  t.rotate(Eigen::AngleAxisd(pose.yaw_rad, Eigen::Vector3d::UnitZ()));
  return t;
}

/// A planar pose as a bag pose.
inline BagPose bagPose(const nav::Pose2& pose) { return bagPose(isometryOf(pose)); }

/// A bag pose seen from above: its position on the floor and its heading about z (a ground
/// robot's odometry has no other turn).
inline nav::Pose2 planarPose(const BagPose& pose) {
  const auto& q = pose.orientation;  // x, y, z, w
  const double yaw =
      std::atan2(2.0 * (q[3] * q[2] + q[0] * q[1]), 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]));
  return {pose.position[0], pose.position[1], yaw};
}

}  // namespace corridor::sim::rosbag
