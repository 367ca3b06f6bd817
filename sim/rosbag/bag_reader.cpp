#include "sim/rosbag/bag_reader.h"

#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/exception.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>

#include "sim/io/io_error.h"

namespace corridor::sim::rosbag {

namespace {

BagPose bagPose(const geometry_msgs::Point& p, const geometry_msgs::Quaternion& q) {
  return {{p.x, p.y, p.z}, {q.x, q.y, q.z, q.w}};
}

// The rows of an image's data, each `row_bytes` long, copied out of rows `step` apart.
template <class T>
std::vector<T> pixelsOf(const sensor_msgs::Image& image, const std::string& where) {
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * sizeof(T);
  if (image.step < row_bytes ||
      image.data.size() < static_cast<std::size_t>(image.step) * image.height) {
    throw BagError(where + ": the image's data is shorter than its width, height and step say");
  }
  std::vector<T> pixels(static_cast<std::size_t>(image.width) * image.height);
  for (std::uint32_t v = 0; v < image.height; ++v) {
    std::memcpy(pixels.data() + static_cast<std::size_t>(v) * image.width,
                image.data.data() + static_cast<std::size_t>(v) * image.step, row_bytes);
  }
  return pixels;
}

BagDepthImage depthImage(const sensor_msgs::Image& image, const std::string& where) {
  BagDepthImage out;
  out.frame_id = image.header.frame_id;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  if (image.is_bigendian != 0) throw BagError(where + ": big-endian depth images are not read");
  if (image.encoding == "16UC1" || image.encoding == "mono16") {
    out.millimetres = pixelsOf<std::uint16_t>(image, where);
  } else if (image.encoding == "32FC1") {
    out.metres = pixelsOf<float>(image, where);
  } else {
    throw BagError(where + ": depth encoding " + image.encoding + " (16UC1 or 32FC1 expected)");
  }
  return out;
}

BagMarker::Type markerType(const visualization_msgs::Marker& m) {
  if (m.action == visualization_msgs::Marker::DELETEALL) return BagMarker::Type::kDeleteAll;
  switch (m.type) {
    case visualization_msgs::Marker::SPHERE:
      return BagMarker::Type::kSphere;
    case visualization_msgs::Marker::LINE_STRIP:
      return BagMarker::Type::kLineStrip;
    case visualization_msgs::Marker::LINE_LIST:
      return BagMarker::Type::kLineList;
    case visualization_msgs::Marker::TEXT_VIEW_FACING:
      return BagMarker::Type::kText;
    default:
      return BagMarker::Type::kArrow;
  }
}

std::vector<BagMarker> markers(const visualization_msgs::MarkerArray& array) {
  std::vector<BagMarker> out;
  for (const auto& m : array.markers) {
    BagMarker marker;
    marker.type = markerType(m);
    marker.frame_id = m.header.frame_id;
    marker.ns = m.ns;
    marker.id = m.id;
    marker.pose = bagPose(m.pose.position, m.pose.orientation);
    marker.scale = {m.scale.x, m.scale.y, m.scale.z};
    marker.rgba = {m.color.r, m.color.g, m.color.b, m.color.a};
    for (const auto& p : m.points) marker.points.push_back({p.x, p.y, p.z});
    marker.text = m.text;
    out.push_back(marker);
  }
  return out;
}

}  // namespace

namespace {

// The errno a failed read of the bag left, when it is the system's refusal (permission, an I/O
// error, a folder, no descriptors left) rather than a file that is not there or not a bag; 0
// otherwise. errno is cleared before each read rosbag makes.
int readError() {
  const int error = errno;
  return error == ENOENT || error == ENOTDIR ? 0 : error;
}

io::IoError readFailure(const std::string& path, int error) {
  return io::IoError(path, "cannot read", error, std::strerror(error),
                     io::IoError::Direction::kRead);
}

}  // namespace

struct BagReader::Impl {
  std::string path;
  mutable ::rosbag::Bag bag;
};

BagReader::BagReader(const std::string& path) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  errno = 0;
  try {
    impl_->bag.open(path, ::rosbag::bagmode::Read);
  } catch (const std::exception& e) {
    if (const int error = readError()) throw readFailure(path, error);
    throw BagError(path + ": not a readable ROS bag (" + e.what() + ")");
  }
}

BagReader::~BagReader() = default;

std::vector<BagTopic> BagReader::topics() const {
  std::map<std::string, BagTopic> by_name;
  ::rosbag::View view(impl_->bag);
  for (const ::rosbag::ConnectionInfo* c : view.getConnections()) {
    by_name[c->topic] = {c->topic, c->datatype, 0};
  }
  for (auto& [name, topic] : by_name) {
    topic.messages = ::rosbag::View(impl_->bag, ::rosbag::TopicQuery(name)).size();
  }
  std::vector<BagTopic> out;
  for (auto& [name, topic] : by_name) out.push_back(topic);
  return out;
}

void BagReader::read(const std::vector<std::string>& topic_names, const BagVisitor& visitor) const {
  ::rosbag::View view(impl_->bag, ::rosbag::TopicQuery(topic_names));
  errno = 0;
  try {
    for (const ::rosbag::MessageInstance& m : view) {
      const std::string& topic = m.getTopic();
      const std::string where = impl_->path + ": " + topic;
      const std::string& type = m.getDataType();
      if (type == "sensor_msgs/Image" && visitor.depth_image) {
        const auto image = m.instantiate<sensor_msgs::Image>();
        visitor.depth_image(topic, image->header.stamp.toSec(), depthImage(*image, where));
      } else if (type == "sensor_msgs/CameraInfo" && visitor.camera_info) {
        const auto info = m.instantiate<sensor_msgs::CameraInfo>();
        visitor.camera_info(
            topic, info->header.stamp.toSec(),
            {info->header.frame_id, static_cast<int>(info->width), static_cast<int>(info->height),
             info->K[0], info->K[4], info->K[2], info->K[5]});
      } else if (type == "nav_msgs/Odometry" && visitor.odometry) {
        const auto o = m.instantiate<nav_msgs::Odometry>();
        visitor.odometry(topic, o->header.stamp.toSec(),
                         {o->header.frame_id, o->child_frame_id,
                          bagPose(o->pose.pose.position, o->pose.pose.orientation),
                          o->twist.twist.linear.x, o->twist.twist.angular.z});
      } else if (type == "tf2_msgs/TFMessage" && visitor.transform) {
        const auto tf = m.instantiate<tf2_msgs::TFMessage>();
        for (const auto& t : tf->transforms) {
          const auto& p = t.transform.translation;
          geometry_msgs::Point point;
          point.x = p.x;
          point.y = p.y;
          point.z = p.z;
          visitor.transform(
              topic, t.header.stamp.toSec(),
              {t.header.frame_id, t.child_frame_id, bagPose(point, t.transform.rotation)});
        }
      } else if (type == "geometry_msgs/Twist" && visitor.twist) {
        const auto twist = m.instantiate<geometry_msgs::Twist>();
        visitor.twist(topic, m.getTime().toSec(), twist->linear.x, twist->angular.z);
      } else if (type == "nav_msgs/OccupancyGrid" && visitor.grid) {
        const auto g = m.instantiate<nav_msgs::OccupancyGrid>();
        visitor.grid(topic, g->header.stamp.toSec(),
                     {g->header.frame_id, g->info.resolution, static_cast<int>(g->info.width),
                      static_cast<int>(g->info.height),
                      bagPose(g->info.origin.position, g->info.origin.orientation), g->data});
      } else if (type == "visualization_msgs/MarkerArray" && visitor.markers) {
        const auto array = m.instantiate<visualization_msgs::MarkerArray>();
        visitor.markers(topic, m.getTime().toSec(), markers(*array));
      }
      errno = 0;  // what the visitor left is not the next read's
    }
  } catch (const ros::Exception& e) {  // librosbag's and its deserialiser's errors
    if (const int error = readError()) throw readFailure(impl_->path, error);
    throw BagError(impl_->path + ": cannot read the bag (" + e.what() + ")");
  }
}

}  // namespace corridor::sim::rosbag
