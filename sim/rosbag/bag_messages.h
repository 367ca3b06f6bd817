#pragma once

// The messages corridor-sim writes to and reads from ROS 1 bags, as plain structs. ROS 1's
// message headers need C++17 (their allocators use std::allocator<void>::rebind, gone in C++20),
// so only bag_file.cpp includes them, built as C++17; this header is valid in both standards and
// is all the rest of the project sees.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace corridor::sim::rosbag {

/// A rigid transform: translation (m) and unit quaternion (x, y, z, w), as geometry_msgs has it.
struct BagPose {
  std::array<double, 3> position{0.0, 0.0, 0.0};
  std::array<double, 4> orientation{0.0, 0.0, 0.0, 1.0};
};

/// One tf2 edge: `child` expressed in `parent` (geometry_msgs/TransformStamped).
struct BagTransform {
  std::string parent;
  std::string child;
  BagPose pose;
};

/// A depth image (sensor_msgs/Image): 16UC1 millimetres (0: no depth) or 32FC1 metres (NaN: no
/// depth), row-major.
struct BagDepthImage {
  std::string frame_id;
  int width = 0;
  int height = 0;
  std::vector<std::uint16_t> millimetres;  ///< for 16UC1
  std::vector<float> metres;               ///< for 32FC1 (written when millimetres is empty)
};

/// Any image (sensor_msgs/Image), as bytes: rows `step` bytes apart, little-endian.
struct BagImage {
  std::string frame_id;
  int width = 0;
  int height = 0;
  std::string encoding;  ///< sensor_msgs/image_encodings: "16UC1", "32FC1", "rgb8", ...
  int step = 0;
  std::vector<std::uint8_t> data;
};

/// A pinhole camera without distortion (sensor_msgs/CameraInfo, plumb_bob, D = 0).
struct BagCameraInfo {
  std::string frame_id;
  int width = 0;
  int height = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
};

/// An organised cloud of x, y, z float32 fields (sensor_msgs/PointCloud2), NaN where a pixel has
/// no depth, as the openni drivers publish depth/points.
struct BagCloud {
  std::string frame_id;
  int width = 0;
  int height = 0;
  std::vector<float> xyz;  ///< 3 per point, row-major
};

/// Dead-reckoned pose and velocity (nav_msgs/Odometry), the twist in the child frame.
struct BagOdometry {
  std::string frame_id;
  std::string child_frame_id;
  BagPose pose;
  double linear_x_m_s = 0.0;
  double angular_z_rad_s = 0.0;
};

/// An occupancy grid (nav_msgs/OccupancyGrid): cells row-major from `origin`, x fastest, each
/// -1 (unknown) or an occupancy probability in percent.
struct BagGrid {
  std::string frame_id;
  double resolution_m = 0.05;
  int width = 0;
  int height = 0;
  BagPose origin;
  std::vector<std::int8_t> cells;
};

/// One visualization_msgs/Marker of the kinds corridor-sim draws.
struct BagMarker {
  enum class Type { kArrow, kSphere, kLineStrip, kLineList, kText, kDeleteAll };
  Type type = Type::kLineList;
  std::string frame_id;
  std::string ns;
  int id = 0;
  BagPose pose;
  std::array<double, 3> scale{0.02, 0.02, 0.02};
  std::array<float, 4> rgba{1.0f, 1.0f, 1.0f, 1.0f};
  std::vector<std::array<double, 3>> points;
  std::string text;
};

}  // namespace corridor::sim::rosbag
