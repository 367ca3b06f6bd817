#include "sim/rosbag/trial_bag.h"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "sim/io/depth_export.h"
#include "sim/io/io_error.h"
#include "sim/rosbag/bag_poses.h"
#include "sim/rosbag/bag_writer.h"
#include "sim/rosbag/navigator_messages.h"

namespace corridor::sim::rosbag {

namespace {

BagDepthImage depthImage(const nav::DepthFrame& frame, bool in_metres) {
  BagDepthImage image;
  image.frame_id = kDepthFrame;
  image.width = frame.intrinsics.width;
  image.height = frame.intrinsics.height;
  if (in_metres) {
    image.metres = frame.depth_m;
    return image;
  }
  image.millimetres.resize(frame.depth_m.size());
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
    image.millimetres[i] = io::depthSample16(frame.depth_m[i], io::DepthPngScale::kMillimetre);
  }
  return image;
}

BagCameraInfo cameraInfo(const nav::CameraIntrinsics& k) {
  return {kDepthFrame, k.width, k.height, k.fx_px, k.fy_px, k.cx_px, k.cy_px};
}

// The organised cloud of the frame in the optical frame: the pixel's ray scaled to its z-depth.
BagCloud cloud(const nav::DepthFrame& frame) {
  const nav::CameraIntrinsics& k = frame.intrinsics;
  BagCloud c{kDepthFrame, k.width, k.height, {}};
  c.xyz.resize(3 * frame.depth_m.size());
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * k.width + u;
      const float z = frame.depth_m[i];
      const bool valid = std::isfinite(z);
      c.xyz[3 * i] = valid ? static_cast<float>((u - k.cx_px) / k.fx_px * z) : kNaN;
      c.xyz[3 * i + 1] = valid ? static_cast<float>((v - k.cy_px) / k.fy_px * z) : kNaN;
      c.xyz[3 * i + 2] = valid ? z : kNaN;
    }
  }
  return c;
}

}  // namespace

struct TrialBagRecorder::Impl {
  BagWriter writer;
  TrialBagOptions options;
  TrialBagTopics topics;
  std::uint64_t frames = 0;
  nav::Pose2 previous_odometry;
  double previous_stamp_s = 0.0;

  Impl(const std::string& path, const TrialBagOptions& o) : writer(path), options(o) {}

  void writeTransforms(const experiment::Trial& trial, double t) {
    const Eigen::Isometry3d odom_base = isometryOf(trial.lastOdometry());
    const Eigen::Isometry3d map_base = trial.robot().baseTransform();
    const Eigen::Isometry3d base_camera = trial.scenario().robot.kinect.T_base_camera();
    writer.writeTransforms(topics.tf, t,
                           {{kMapFrame, kOdomFrame, bagPose(map_base * odom_base.inverse())},
                            {kOdomFrame, kBaseFrame, bagPose(odom_base)},
                            {kBaseFrame, kDepthFrame, bagPose(base_camera)}});
  }

  // The odometry's velocity as a driver reports it: the change of the dead-reckoned pose since
  // the previous frame, in the base frame (0 at the first frame).
  void writeOdometry(const experiment::Trial& trial, double t) {
    const nav::Pose2& pose = trial.lastOdometry();
    BagOdometry odometry{kOdomFrame, kBaseFrame, bagPose(pose), 0.0, 0.0};
    const double dt = t - previous_stamp_s;
    if (frames > 0 && dt > 0.0) {
      const nav::Pose2 step = previous_odometry.inverse().compose(pose);
      odometry.linear_x_m_s = step.x_m / dt;
      odometry.angular_z_rad_s = step.yaw_rad / dt;
    }
    writer.writeOdometry(topics.odometry, t, odometry);
    previous_odometry = pose;
    previous_stamp_s = t;
  }

  // The robot's own topics go on without a frame; the command only if the client sent one.
  void addStalledSlot(const experiment::Trial& trial) {
    const double t = trial.time();
    writeTransforms(trial, t);
    writeOdometry(trial, t);
    writer.writePose(topics.ground_truth, t, kMapFrame, bagPose(trial.robot().baseTransform()));
    writer.writeBool(topics.stalled, t, true);
    const nav::NavigatorOutput& out = trial.navigation();
    if (out.command_sent) {
      writer.writeTwist(topics.navigator.cmd_vel, t, out.command.linear_mps,
                        out.command.angular_radps);
    }
  }
};

namespace {

// Refuses bad options before any file is made.
const TrialBagOptions& checked(const TrialBagOptions& options) {
  if (options.points_every < 0) throw std::invalid_argument("points_every must be at least 0");
  return options;
}

}  // namespace

TrialBagRecorder::TrialBagRecorder(const std::string& path, const TrialBagOptions& options)
    : impl_(std::make_unique<Impl>(path, checked(options))) {}

TrialBagRecorder::~TrialBagRecorder() = default;

void TrialBagRecorder::addFrame(const experiment::Trial& trial) {
  Impl& r = *impl_;
  if (!trial.navigation().frame_delivered) {
    r.addStalledSlot(trial);
    return;
  }
  const nav::DepthFrame& frame = trial.lastFrame();
  const double t = frame.stamp_s;
  r.writeTransforms(trial, t);
  r.writer.writeDepthImage(r.topics.depth_image, t, depthImage(frame, r.options.depth_in_metres));
  r.writer.writeCameraInfo(r.topics.camera_info, t, cameraInfo(frame.intrinsics));
  if (r.options.points_every > 0 && r.frames % r.options.points_every == 0) {
    r.writer.writeCloud(r.topics.points, t, cloud(frame));
  }
  r.writeOdometry(trial, t);
  r.writer.writePose(r.topics.ground_truth, t, kMapFrame, bagPose(trial.robot().baseTransform()));
  // Another controller than the paper's has no perception or ND to publish.
  if (trial.navigator() != nullptr) {
    writeNavigatorMessages(r.writer, r.topics.navigator, t, *trial.navigator());
  }
  ++r.frames;
}

void TrialBagRecorder::finish() { impl_->writer.close(); }

const experiment::TrialRecord& runTrialIntoBag(experiment::Trial& trial, const std::string& path,
                                               const TrialBagOptions& options) {
  TrialBagRecorder recorder(path, options);
  // A bag that cannot be written stops recording, not the trial, whose outcome is still news.
  std::optional<io::IoError> failure;
  trial.setFrameObserver([&recorder, &failure](const experiment::Trial& t) {
    if (failure) return;
    try {
      recorder.addFrame(t);
    } catch (const io::IoError& e) {
      failure = e;
    }
  });
  try {
    trial.run();
  } catch (...) {
    trial.setFrameObserver({});  // the recorder goes with this scope
    throw;
  }
  trial.setFrameObserver({});
  if (!failure) {
    try {
      recorder.finish();
    } catch (const io::IoError& e) {
      failure = e;
    }
  }
  if (failure) throw *failure;
  return trial.record();
}

}  // namespace corridor::sim::rosbag
