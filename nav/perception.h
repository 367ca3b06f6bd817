#pragma once

#include <memory>

#include "nav/camera_mount.h"
#include "nav/depth_frame.h"
#include "nav/perception_params.h"
#include "nav/perception_result.h"
#include "nav/pose2.h"

namespace corridor::nav {

/// The perception of Section III, one depth frame at a time: organised sub-sampling and a voxel
/// grid; RANSAC floor plane constrained near the nominal mount's floor normal, which yields the
/// camera's actual height and pitch; Eq. 2 to the ground (base) frame and floor removal; Hough
/// skirting lines on the lower-half points with least-squares refinement; the obstacle and
/// skirting occupancy grids moved by wheel odometry. Buffers are reused across frames; the same
/// frames give bit-identical results. Instances share no state and may run in parallel threads
/// (one instance is not itself thread-safe).
class Perception {
 public:
  /// Throws std::invalid_argument when `params` is invalid.
  explicit Perception(const PerceptionParams& params = {});
  /// Frees the buffers.
  ~Perception();
  /// Moves the state (maps included); the moved-from instance may only be destroyed.
  Perception(Perception&&) noexcept;
  /// See the move constructor.
  Perception& operator=(Perception&&) noexcept;
  /// Not copyable: the state holds large buffers and PCL objects.
  Perception(const Perception&) = delete;
  /// Not copyable.
  Perception& operator=(const Perception&) = delete;

  /// Processes one frame seen from `nominal` (validated; throws std::invalid_argument when
  /// bad, or when the depth buffer does not match the intrinsics) at the robot's wheel-odometry
  /// pose. Expected failures (no depth, no floor, no walls) are reported in the status. The
  /// reference stays valid until the next call.
  const PerceptionResult& process(const DepthFrame& frame, const CameraMount& nominal,
                                  const Pose2& pose_odom_base);

  /// Forgets the maps; the next frame starts them afresh at its pose.
  void reset();

  /// The result of the last process().
  [[nodiscard]] const PerceptionResult& result() const;
  /// The parameters.
  [[nodiscard]] const PerceptionParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Keeps PCL's console quiet for the rest of the process. PCL 1.13 reports RANSAC's routine
/// rejection of a collinear sample at error level (sac_model_plane.hpp), from every worker
/// thread and through a study's progress line; a frame without a floor is already in the
/// navigator's own records. A program calls it once, before its first frame.
void silencePclConsole();

}  // namespace corridor::nav
