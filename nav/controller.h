#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

#include "nav/camera_mount.h"
#include "nav/depth_frame.h"
#include "nav/pose2.h"
#include "nav/skirting_line.h"
#include "nav/velocity_command.h"

namespace corridor::nav {

/// What a controller is told once, at the start of a trial: the sensor it gets and the task, as
/// the paper's robot is told them (it is given the corridor's width, TD_o, and the wall to follow).
/// No ground truth: nothing here says where the robot or the obstacles are.
struct ControllerInfo {
  CameraIntrinsics intrinsics;    ///< of every depth frame of the trial
  CameraMount nominal_mount;      ///< where the Kinect is meant to sit (not where the trial put it)
  double frame_rate_hz = 30.0;    ///< how often command() is called
  double corridor_width_m = 2.0;  ///< the corridor's width (the paper's TD_o)
  WallSide follow_side = WallSide::kRight;  ///< the wall the task says to follow
  double max_linear_mps = 0.5;              ///< the drive's limits: faster commands are clipped
  double max_angular_radps = 1.0;           ///< (see max_linear_mps)
  std::uint64_t seed = 0;  ///< the trial's seed, for a controller that draws numbers
};

/// One control cycle's input: what a robot's software has when the Kinect's frame slot comes.
struct ControllerFrame {
  /// The frame as the Kinect delivered it (NaN where it gave no depth); null in a slot in which
  /// the depth stream delivered nothing (a Kinect restarting its projector).
  const DepthFrame* depth = nullptr;
  Pose2 odometry;       ///< the wheel-odometry pose (drifts; not the true pose)
  double time_s = 0.0;  ///< the cycle's time
};

/// A controller that cannot go on (its own error, a model that failed to load): the trial ends
/// with outcome controller_error and this message. Any std::exception does the same; this one
/// says the controller meant it.
class ControllerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Not a controller's failure but a request to stop everything, raised through a controller
/// (Ctrl-C while Python runs one): it ends the trial, and the study, instead of being recorded.
class ControllerAbort : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The seam between the simulated robot and its navigation: each frame slot the controller gets
/// what the robot's software would have and returns the (v, w) to send, or nothing to send none
/// (the drive keeps its last command until the robot's watchdog halts it). The paper's stack is
/// one implementation (PaperController); a Python class and a user's C++ class are others.
class Controller {
 public:
  virtual ~Controller() = default;
  /// Starts a trial: forget everything from any earlier one. May throw: the trial then ends as
  /// controller_error at its first frame slot.
  virtual void reset(const ControllerInfo& info) = 0;
  /// The command for this cycle, or std::nullopt to send none. May throw (see ControllerError).
  virtual std::optional<VelocityCommand> command(const ControllerFrame& frame) = 0;
};

}  // namespace corridor::nav
