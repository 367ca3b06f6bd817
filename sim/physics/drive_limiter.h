#pragma once

#include "nav/velocity_command.h"
#include "sim/spec/robot_spec.h"

namespace corridor::sim::physics {

/// The Pioneer firmware's velocity profile: clamps a commanded (v, w) to the speed limits and
/// moves the set-point towards it no faster than the acceleration limits allow (decelerating at
/// decel_mps2, which the Pioneer allows to be higher than accel_mps2).
class DriveLimiter {
 public:
  /// Starts at rest.
  explicit DriveLimiter(const spec::DriveLimits& limits);

  /// Sets the command to approach from now on.
  void setTarget(const nav::VelocityCommand& target);
  /// Advances the set-point by dt seconds and returns it.
  const nav::VelocityCommand& advance(double dt_s);

  [[nodiscard]] const nav::VelocityCommand& target() const { return target_; }
  [[nodiscard]] const nav::VelocityCommand& setpoint() const { return setpoint_; }

 private:
  spec::DriveLimits limits_;
  nav::VelocityCommand target_;
  nav::VelocityCommand setpoint_;
};

}  // namespace corridor::sim::physics
