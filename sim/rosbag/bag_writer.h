#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/rosbag/bag_messages.h"

namespace corridor::sim::rosbag {

/// A ROS 1 bag being written with Debian's librosbag. Every message carries the given stamp in its
/// header (the simulated clock) and is filed under it in the bag (1 ns for a stamp of 0: a bag
/// cannot hold time 0), unless fileNextAt() says otherwise. The file is written beside `path` and
/// renamed on close(), so that a bag appears whole or not at all; an unclosed writer removes its
/// partial file. Every failure to write is an io::IoError naming the bag and the system's reason;
/// after one, the partial file is gone and every later call throws.
class BagWriter {
 public:
  /// Throws io::IoError when the file cannot be created.
  explicit BagWriter(const std::string& path);
  ~BagWriter();
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  /// Files the next message under `receipt_s` instead of its stamp, as a recorder files a
  /// message when it arrives, which may be out of the stamps' order.
  void fileNextAt(double receipt_s);

  /// tf2_msgs/TFMessage.
  void writeTransforms(const std::string& topic, double stamp_s,
                       const std::vector<BagTransform>& transforms);
  /// sensor_msgs/Image of any encoding.
  void writeImage(const std::string& topic, double stamp_s, const BagImage& image);
  /// sensor_msgs/Image, 16UC1 or 32FC1 (see BagDepthImage).
  void writeDepthImage(const std::string& topic, double stamp_s, const BagDepthImage& image);
  /// sensor_msgs/CameraInfo.
  void writeCameraInfo(const std::string& topic, double stamp_s, const BagCameraInfo& info);
  /// sensor_msgs/PointCloud2.
  void writeCloud(const std::string& topic, double stamp_s, const BagCloud& cloud);
  /// nav_msgs/Odometry.
  void writeOdometry(const std::string& topic, double stamp_s, const BagOdometry& odometry);
  /// geometry_msgs/Twist (no header: filed under the stamp).
  void writeTwist(const std::string& topic, double stamp_s, double linear_x_m_s,
                  double angular_z_rad_s);
  /// A std_msgs/Bool (it has no header: the stamp is the bag time).
  void writeBool(const std::string& topic, double stamp_s, bool value);
  /// geometry_msgs/PoseStamped.
  void writePose(const std::string& topic, double stamp_s, const std::string& frame_id,
                 const BagPose& pose);
  /// nav_msgs/OccupancyGrid.
  void writeGrid(const std::string& topic, double stamp_s, const BagGrid& grid);
  /// visualization_msgs/MarkerArray.
  void writeMarkers(const std::string& topic, double stamp_s,
                    const std::vector<BagMarker>& markers);

  /// Finishes the bag and moves it to its path. Throws io::IoError.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace corridor::sim::rosbag
