#include "sim/rosbag/bag_writer.h"

#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/Bool.h>
#include <tf2_msgs/TFMessage.h>
#include <visualization_msgs/MarkerArray.h>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

#include "sim/io/io_error.h"
#include "sim/rosbag/ros_time.h"

namespace corridor::sim::rosbag {

namespace {

geometry_msgs::Pose poseMessage(const BagPose& pose) {
  geometry_msgs::Pose m;
  m.position.x = pose.position[0];
  m.position.y = pose.position[1];
  m.position.z = pose.position[2];
  m.orientation.x = pose.orientation[0];
  m.orientation.y = pose.orientation[1];
  m.orientation.z = pose.orientation[2];
  m.orientation.w = pose.orientation[3];
  return m;
}

std_msgs::Header header(double stamp_s, const std::string& frame_id) {
  std_msgs::Header h;
  h.stamp = rosTime(stamp_s);
  h.frame_id = frame_id;
  return h;
}

// The pixels of a vector as the little-endian bytes an Image or PointCloud2 carries (x86 is
// little-endian, so a copy).
template <class T>
std::vector<std::uint8_t> bytesOf(const std::vector<T>& values) {
  std::vector<std::uint8_t> bytes(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

std::uint8_t markerType(BagMarker::Type type) {
  switch (type) {
    case BagMarker::Type::kArrow:
      return visualization_msgs::Marker::ARROW;
    case BagMarker::Type::kSphere:
      return visualization_msgs::Marker::SPHERE;
    case BagMarker::Type::kLineStrip:
      return visualization_msgs::Marker::LINE_STRIP;
    case BagMarker::Type::kLineList:
      return visualization_msgs::Marker::LINE_LIST;
    case BagMarker::Type::kText:
      return visualization_msgs::Marker::TEXT_VIEW_FACING;
    case BagMarker::Type::kDeleteAll:
      break;
  }
  return visualization_msgs::Marker::ARROW;
}

visualization_msgs::Marker markerMessage(double stamp_s, const BagMarker& marker) {
  visualization_msgs::Marker m;
  m.header = header(stamp_s, marker.frame_id);
  m.ns = marker.ns;
  m.id = marker.id;
  m.type = markerType(marker.type);
  m.action = marker.type == BagMarker::Type::kDeleteAll ? visualization_msgs::Marker::DELETEALL
                                                        : visualization_msgs::Marker::ADD;
  m.pose = poseMessage(marker.pose);
  m.scale.x = marker.scale[0];
  m.scale.y = marker.scale[1];
  m.scale.z = marker.scale[2];
  m.color.r = marker.rgba[0];
  m.color.g = marker.rgba[1];
  m.color.b = marker.rgba[2];
  m.color.a = marker.rgba[3];
  for (const auto& p : marker.points) {
    geometry_msgs::Point point;
    point.x = p[0];
    point.y = p[1];
    point.z = p[2];
    m.points.push_back(point);
  }
  m.text = marker.text;
  return m;
}

}  // namespace

namespace {

// What a failed rosbag call threw, as the error to throw on: io::IoError with errno, which the
// failed fopen, fwrite or fclose set (errno was cleared before the call), or std::runtime_error
// with rosbag's words when it set none (not a failure of the disk).
[[noreturn]] void throwBagError(const std::string& path, const std::string& action,
                                const std::exception& e, int error) {
  if (error == 0) throw std::runtime_error(path + ": " + action + ": " + e.what());
  throw io::IoError(path, action, error, std::strerror(error));
}

// Points every descriptor of this process open on the file (device, inode) at /dev/null; whether
// there was one.
bool redirectToNull(dev_t device, ino_t inode) {
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  DIR* fds = ::opendir("/proc/self/fd");
  bool found = false;
  while (null >= 0 && fds != nullptr) {
    const dirent* entry = ::readdir(fds);
    if (entry == nullptr) break;
    const int fd = std::atoi(entry->d_name);
    struct stat s {};
    if (fd > 2 && fd != null && ::fstat(fd, &s) == 0 && s.st_dev == device && s.st_ino == inode) {
      found = ::dup3(null, fd, O_CLOEXEC) == fd || found;
    }
  }
  if (fds != nullptr) ::closedir(fds);
  if (null >= 0) ::close(null);
  return found;
}

// Keeps a failed Bag for the rest of the process, never closed or destroyed again: its close
// would use a FILE that fclose already freed. It holds a few buffers; this happens once a failed
// bag at most.
void keepForever(std::unique_ptr<::rosbag::Bag> bag) {
  static std::mutex mutex;
  static auto* const kept = new std::vector<std::unique_ptr<::rosbag::Bag>>();
  const std::lock_guard<std::mutex> lock(mutex);
  kept->push_back(std::move(bag));
}

}  // namespace

struct BagWriter::Impl {
  std::string path;
  std::string partial_path;
  std::unique_ptr<::rosbag::Bag> bag = std::make_unique<::rosbag::Bag>();
  bool closed = false;
  std::optional<double> next_receipt_s;
  struct stat file {};  ///< the partial file's identity, to find its descriptor after a failure

  template <class Message>
  void write(const std::string& topic, double stamp_s, const Message& message) {
    if (closed) throw io::IoError(path, "cannot write " + topic, EIO, "an earlier write failed");
    const double filed_s = next_receipt_s.value_or(stamp_s);
    next_receipt_s.reset();
    errno = 0;
    try {
      bag->write(topic, bagTime(filed_s), message);
    } catch (const std::exception& e) {
      const int error = errno;
      discard();
      throwBagError(path, "cannot write " + topic, e, error);
    }
  }

  // Gives up the bag after a failed call and removes its partial file. rosbag still believes its
  // file open, and both close() and ~Bag() would write the index again, the destructor's throw
  // ending in std::terminate: with the file's descriptor pointed at /dev/null that close succeeds
  // and writes nothing. With no descriptor left (fclose itself failed) or a close that fails
  // anyway, the Bag is kept, never touched again.
  void discard() {
    if (closed) return;
    closed = true;
    std::remove(partial_path.c_str());
    if (redirectToNull(file.st_dev, file.st_ino) || !bag->isOpen()) {
      try {
        bag->close();
        return;
      } catch (...) {  // falls through to keeping it
      }
    }
    keepForever(std::move(bag));
  }
};

BagWriter::BagWriter(const std::string& path) : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  w.path = path;
  w.partial_path = path + ".partial";
  errno = 0;
  try {
    w.bag->open(w.partial_path, ::rosbag::bagmode::Write);
  } catch (const std::exception& e) {
    const int error = errno;
    ::stat(w.partial_path.c_str(), &w.file);  // a file begun, to let go of
    w.discard();
    throwBagError(path, "cannot create the bag", e, error);
  }
  if (::stat(w.partial_path.c_str(), &w.file) != 0) {
    io::IoError error = io::IoError::fromErrno(path, "cannot create the bag");
    w.discard();
    throw error;
  }
}

BagWriter::~BagWriter() {
  if (impl_->closed) return;
  try {
    impl_->bag->close();
  } catch (...) {  // a destructor reports nothing: the partial file goes either way
    impl_->discard();
  }
  std::remove(impl_->partial_path.c_str());
}

void BagWriter::fileNextAt(double receipt_s) { impl_->next_receipt_s = receipt_s; }

void BagWriter::writeTransforms(const std::string& topic, double stamp_s,
                                const std::vector<BagTransform>& transforms) {
  tf2_msgs::TFMessage m;
  for (const auto& t : transforms) {
    geometry_msgs::TransformStamped edge;
    edge.header = header(stamp_s, t.parent);
    edge.child_frame_id = t.child;
    edge.transform.translation.x = t.pose.position[0];
    edge.transform.translation.y = t.pose.position[1];
    edge.transform.translation.z = t.pose.position[2];
    edge.transform.rotation = poseMessage(t.pose).orientation;
    m.transforms.push_back(edge);
  }
  impl_->write(topic, stamp_s, m);
}

void BagWriter::writeImage(const std::string& topic, double stamp_s, const BagImage& image) {
  sensor_msgs::Image m;
  m.header = header(stamp_s, image.frame_id);
  m.width = static_cast<std::uint32_t>(image.width);
  m.height = static_cast<std::uint32_t>(image.height);
  m.encoding = image.encoding;
  m.is_bigendian = 0;
  m.step = static_cast<std::uint32_t>(image.step);
  m.data = image.data;
  impl_->write(topic, stamp_s, m);
}

void BagWriter::writeDepthImage(const std::string& topic, double stamp_s,
                                const BagDepthImage& image) {
  const bool millimetres = !image.millimetres.empty();
  const int bytes_per_pixel = millimetres ? 2 : 4;
  writeImage(topic, stamp_s,
             {image.frame_id, image.width, image.height, millimetres ? "16UC1" : "32FC1",
              image.width * bytes_per_pixel,
              millimetres ? bytesOf(image.millimetres) : bytesOf(image.metres)});
}

void BagWriter::writeCameraInfo(const std::string& topic, double stamp_s,
                                const BagCameraInfo& info) {
  sensor_msgs::CameraInfo m;
  m.header = header(stamp_s, info.frame_id);
  m.width = static_cast<std::uint32_t>(info.width);
  m.height = static_cast<std::uint32_t>(info.height);
  m.distortion_model = "plumb_bob";
  m.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  m.K = {info.fx_px, 0.0, info.cx_px, 0.0, info.fy_px, info.cy_px, 0.0, 0.0, 1.0};
  m.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  m.P = {info.fx_px, 0.0, info.cx_px, 0.0, 0.0, info.fy_px, info.cy_px, 0.0, 0.0, 0.0, 1.0, 0.0};
  impl_->write(topic, stamp_s, m);
}

void BagWriter::writeCloud(const std::string& topic, double stamp_s, const BagCloud& cloud) {
  sensor_msgs::PointCloud2 m;
  m.header = header(stamp_s, cloud.frame_id);
  m.width = static_cast<std::uint32_t>(cloud.width);
  m.height = static_cast<std::uint32_t>(cloud.height);
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t k = 0; k < 3; ++k) {
    sensor_msgs::PointField field;
    field.name = names[k];
    field.offset = 4 * k;
    field.datatype = sensor_msgs::PointField::FLOAT32;
    field.count = 1;
    m.fields.push_back(field);
  }
  m.is_bigendian = false;
  m.point_step = 12;
  m.row_step = m.point_step * m.width;
  m.data = bytesOf(cloud.xyz);
  m.is_dense = false;  // organised, with NaN points where a pixel has no depth
  impl_->write(topic, stamp_s, m);
}

void BagWriter::writeOdometry(const std::string& topic, double stamp_s,
                              const BagOdometry& odometry) {
  nav_msgs::Odometry m;
  m.header = header(stamp_s, odometry.frame_id);
  m.child_frame_id = odometry.child_frame_id;
  m.pose.pose = poseMessage(odometry.pose);
  m.twist.twist.linear.x = odometry.linear_x_m_s;
  m.twist.twist.angular.z = odometry.angular_z_rad_s;
  impl_->write(topic, stamp_s, m);
}

void BagWriter::writeTwist(const std::string& topic, double stamp_s, double linear_x_m_s,
                           double angular_z_rad_s) {
  geometry_msgs::Twist m;
  m.linear.x = linear_x_m_s;
  m.angular.z = angular_z_rad_s;
  impl_->write(topic, stamp_s, m);
}

void BagWriter::writeBool(const std::string& topic, double stamp_s, bool value) {
  std_msgs::Bool m;
  m.data = value;
  impl_->write(topic, stamp_s, m);
}

void BagWriter::writePose(const std::string& topic, double stamp_s, const std::string& frame_id,
                          const BagPose& pose) {
  geometry_msgs::PoseStamped m;
  m.header = header(stamp_s, frame_id);
  m.pose = poseMessage(pose);
  impl_->write(topic, stamp_s, m);
}

void BagWriter::writeGrid(const std::string& topic, double stamp_s, const BagGrid& grid) {
  nav_msgs::OccupancyGrid m;
  m.header = header(stamp_s, grid.frame_id);
  m.info.map_load_time = rosTime(stamp_s);
  m.info.resolution = static_cast<float>(grid.resolution_m);
  m.info.width = static_cast<std::uint32_t>(grid.width);
  m.info.height = static_cast<std::uint32_t>(grid.height);
  m.info.origin = poseMessage(grid.origin);
  m.data = grid.cells;
  impl_->write(topic, stamp_s, m);
}

void BagWriter::writeMarkers(const std::string& topic, double stamp_s,
                             const std::vector<BagMarker>& markers) {
  visualization_msgs::MarkerArray m;
  for (const auto& marker : markers) m.markers.push_back(markerMessage(stamp_s, marker));
  impl_->write(topic, stamp_s, m);
}

void BagWriter::close() {
  Impl& w = *impl_;
  if (w.closed) throw io::IoError(w.path, "cannot finish the bag", EIO, "an earlier write failed");
  errno = 0;
  try {
    w.bag->close();
  } catch (const std::exception& e) {
    const int error = errno;
    w.discard();
    throwBagError(w.path, "cannot finish the bag", e, error);
  }
  w.closed = true;
  if (std::rename(w.partial_path.c_str(), w.path.c_str()) != 0) {
    io::IoError error = io::IoError::fromErrno(w.path, "cannot move the finished bag into place");
    std::remove(w.partial_path.c_str());
    throw error;
  }
}

}  // namespace corridor::sim::rosbag
