#include "sim/rosbag/bag_navigation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "sim/io/depth_export.h"
#include "sim/rosbag/bag_poses.h"
#include "sim/rosbag/bag_reader.h"

namespace corridor::sim::rosbag {

namespace {

// The odometry poses in stamp order; the pose at a time is the sample of that stamp, else the
// straight line between the samples around it.
class OdometryTrack {
 public:
  explicit OdometryTrack(std::string where) : where_(std::move(where)) {}

  void add(double t, const nav::Pose2& pose) {
    if (!samples_.empty() && t < samples_.back().t) {
      throw BagError(where_ + ": odometry stamps go back (" + std::to_string(t) + " s after " +
                     std::to_string(samples_.back().t) + " s)");
    }
    samples_.push_back({t, pose});
  }
  [[nodiscard]] bool empty() const { return samples_.empty(); }

  [[nodiscard]] std::optional<nav::Pose2> at(double t) const {
    const auto after = std::lower_bound(samples_.begin(), samples_.end(), t,
                                        [](const Sample& s, double time) { return s.t < time; });
    if (after == samples_.end()) return std::nullopt;
    if (after->t == t) return after->pose;
    if (after == samples_.begin()) return std::nullopt;
    const Sample& before = *(after - 1);
    const double f = (t - before.t) / (after->t - before.t);
    const nav::Pose2 step = before.pose.inverse().compose(after->pose);
    return before.pose.compose({f * step.x_m, f * step.y_m, f * step.yaw_rad});
  }

 private:
  struct Sample {
    double t;
    nav::Pose2 pose;
  };
  std::string where_;
  std::vector<Sample> samples_;
};

// Refuses a bag without `topic`, or with it holding another type than one of `types`.
void requireTopic(const std::vector<BagTopic>& topics, const std::string& path,
                  const std::string& topic, const std::vector<std::string>& types) {
  const auto it = std::find_if(topics.begin(), topics.end(),
                               [&](const BagTopic& t) { return t.name == topic; });
  if (it == topics.end()) throw BagError(path + ": no topic " + topic);
  if (std::find(types.begin(), types.end(), it->type) == types.end()) {
    std::string expected = types.front();
    for (std::size_t k = 1; k < types.size(); ++k) expected += " or " + types[k];
    throw BagError(path + ": topic " + topic + " holds " + it->type + ", not " + expected);
  }
}

struct StampedInfo {
  double t;
  nav::CameraIntrinsics intrinsics;
};

OdometryTrack readOdometry(const BagReader& bag, const std::string& path,
                           const BagNavigationOptions& o) {
  OdometryTrack track(path + ": " + o.odometry_topic);
  BagVisitor visitor;
  visitor.odometry = [&](const std::string&, double t, const BagOdometry& m) {
    track.add(t, planarPose(m.pose));
  };
  visitor.transform = [&](const std::string&, double t, const BagTransform& m) {
    if (m.parent == o.odom_frame && m.child == o.base_frame) track.add(t, planarPose(m.pose));
  };
  bag.read({o.odometry_topic}, visitor);
  if (track.empty()) {
    throw BagError(path + ": " + o.odometry_topic + " has no " + o.odom_frame + " -> " +
                   o.base_frame + " pose");
  }
  return track;
}

std::vector<StampedInfo> readCameraInfos(const BagReader& bag, const std::string& path,
                                         const std::string& topic) {
  std::vector<StampedInfo> infos;
  BagVisitor visitor;
  visitor.camera_info = [&](const std::string&, double t, const BagCameraInfo& m) {
    if (!infos.empty() && t < infos.back().t) {
      throw BagError(path + ": " + topic + ": stamps go back (" + std::to_string(t) + " s)");
    }
    nav::CameraIntrinsics k{m.width, m.height, m.fx_px, m.fy_px, m.cx_px, m.cy_px};
    try {
      k.validate();
    } catch (const std::invalid_argument& e) {
      throw BagError(path + ": " + topic + ": " + e.what());
    }
    infos.push_back({t, k});
  };
  bag.read({topic}, visitor);
  return infos;
}

// The frame's depth in metres from a 16UC1 or 32FC1 image of the intrinsics' size.
void fillDepth(const BagDepthImage& image, const std::string& where, nav::DepthFrame& frame) {
  if (image.width != frame.intrinsics.width || image.height != frame.intrinsics.height) {
    throw BagError(where + ": a " + std::to_string(image.width) + "x" +
                   std::to_string(image.height) + " image, but its camera info says " +
                   std::to_string(frame.intrinsics.width) + "x" +
                   std::to_string(frame.intrinsics.height));
  }
  if (!image.millimetres.empty()) {
    for (std::size_t i = 0; i < image.millimetres.size(); ++i) {
      frame.depth_m[i] =
          io::depthFromSample16(image.millimetres[i], io::DepthPngScale::kMillimetre);
    }
  } else {
    std::copy(image.metres.begin(), image.metres.end(), frame.depth_m.begin());
  }
}

}  // namespace

BagNavigationCounts navigateBag(const std::string& path, const BagNavigationOptions& options,
                                const std::function<void(const BagNavigationStep&)>& on_frame) {
  const BagReader bag(path);
  const std::vector<BagTopic> topics = bag.topics();
  requireTopic(topics, path, options.depth_topic, {"sensor_msgs/Image"});
  requireTopic(topics, path, options.camera_info_topic, {"sensor_msgs/CameraInfo"});
  requireTopic(topics, path, options.odometry_topic, {"nav_msgs/Odometry", "tf2_msgs/TFMessage"});
  const OdometryTrack odometry = readOdometry(bag, path, options);
  const std::vector<StampedInfo> infos = readCameraInfos(bag, path, options.camera_info_topic);
  nav::Navigator navigator(options.navigation);
  nav::DepthFrame frame;
  BagNavigationCounts counts;
  double previous_t = -std::numeric_limits<double>::infinity();
  BagVisitor visitor;
  visitor.depth_image = [&](const std::string& topic, double t, const BagDepthImage& image) {
    const std::string where = path + ": " + topic;
    if (!(t > previous_t)) {
      throw BagError(where + ": stamps do not increase (" + std::to_string(t) + " s after " +
                     std::to_string(previous_t) + " s)");
    }
    previous_t = t;
    const auto info =
        std::upper_bound(infos.begin(), infos.end(), t,
                         [](double time, const StampedInfo& i) { return time < i.t; });
    if (info == infos.begin()) {
      throw BagError(where + ": a frame at " + std::to_string(t) + " s before any camera info on " +
                     options.camera_info_topic);
    }
    frame.reset((info - 1)->intrinsics, t);
    fillDepth(image, where, frame);
    const std::optional<nav::Pose2> pose = odometry.at(t);
    if (!pose) {
      ++counts.without_odometry;
      return;
    }
    navigator.step(frame, options.mount, *pose);
    ++counts.frames;
    on_frame({frame, *pose, navigator});
  };
  bag.read({options.depth_topic}, visitor);
  return counts;
}

}  // namespace corridor::sim::rosbag
