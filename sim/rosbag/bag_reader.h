#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/rosbag/bag_messages.h"

namespace corridor::sim::rosbag {

/// A bag that cannot be read as asked: its message names the file and what is wrong.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One topic of a bag: its message type and how many messages it holds.
struct BagTopic {
  std::string name;
  std::string type;
  std::size_t messages = 0;
};

/// What to do with each message read, by type; a missing function skips that type. Stamps are the
/// header's (the bag time for a Twist, which has none), in seconds.
struct BagVisitor {
  std::function<void(const std::string& topic, double stamp_s, const BagDepthImage&)> depth_image;
  std::function<void(const std::string& topic, double stamp_s, const BagCameraInfo&)> camera_info;
  std::function<void(const std::string& topic, double stamp_s, const BagOdometry&)> odometry;
  /// Each transform with its own stamp.
  std::function<void(const std::string& topic, double stamp_s, const BagTransform&)> transform;
  std::function<void(const std::string& topic, double stamp_s, double linear_x_m_s,
                     double angular_z_rad_s)>
      twist;
  std::function<void(const std::string& topic, double stamp_s, const std::vector<BagMarker>&)>
      markers;
  std::function<void(const std::string& topic, double stamp_s, const BagGrid&)> grid;
};

/// A ROS 1 bag opened for reading with Debian's librosbag.
class BagReader {
 public:
  /// Throws BagError naming the file when it is missing, truncated or not a bag.
  explicit BagReader(const std::string& path);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  /// The topics, in name order.
  [[nodiscard]] std::vector<BagTopic> topics() const;
  /// Visits the messages of `topic_names` in the bag's time order. A depth image must be 16UC1
  /// or 32FC1, little-endian, with rows of width pixels; else BagError names the topic and what
  /// it holds; io::IoError when the system fails a read. Exceptions from the visitor pass through.
  void read(const std::vector<std::string>& topic_names, const BagVisitor& visitor) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace corridor::sim::rosbag
