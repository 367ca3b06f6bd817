#include "sim/physics/drive_limiter.h"

#include <algorithm>
#include <cmath>

namespace corridor::sim::physics {

namespace {

// Moves `current` towards `target` by at most rise*dt when speeding up and fall*dt when slowing
// down; a reversal first slows to zero at the falling rate.
double approach(double current, double target, double rise, double fall, double dt) {
  if (current == target) return current;
  const bool slowing = current != 0.0 && (target - current) * current < 0.0;
  if (slowing) {
    const double step = fall * dt;
    const double toward_zero =
        std::abs(current) <= step ? 0.0 : current - std::copysign(step, current);
    // Stop at the target when it lies between the current value and zero.
    if ((current > 0.0 && target >= toward_zero) || (current < 0.0 && target <= toward_zero)) {
      return target;
    }
    return toward_zero;
  }
  const double step = rise * dt;
  return std::abs(target - current) <= step ? target
                                            : current + std::copysign(step, target - current);
}

}  // namespace

DriveLimiter::DriveLimiter(const spec::DriveLimits& limits) : limits_(limits) {}

void DriveLimiter::setTarget(const nav::VelocityCommand& target) {
  // Non-finite commands stop the robot rather than poison the physics.
  const double v = std::isfinite(target.linear_mps) ? target.linear_mps : 0.0;
  const double w = std::isfinite(target.angular_radps) ? target.angular_radps : 0.0;
  target_.linear_mps = std::clamp(v, -limits_.max_speed_mps, limits_.max_speed_mps);
  target_.angular_radps = std::clamp(w, -limits_.max_turn_rate_radps, limits_.max_turn_rate_radps);
}

const nav::VelocityCommand& DriveLimiter::advance(double dt_s) {
  setpoint_.linear_mps = approach(setpoint_.linear_mps, target_.linear_mps, limits_.accel_mps2,
                                  limits_.decel_mps2, dt_s);
  setpoint_.angular_radps = approach(setpoint_.angular_radps, target_.angular_radps,
                                     limits_.turn_accel_radps2, limits_.turn_accel_radps2, dt_s);
  return setpoint_;
}

}  // namespace corridor::sim::physics
