#include "nav/wheel_odometry.h"

#include <cmath>

namespace corridor::nav {

void WheelOdometryParams::validate() const { checkFields(*this, "WheelOdometryParams"); }

WheelOdometry::WheelOdometry(const WheelOdometryParams& params, const Pose2& start)
    : params_(params), pose_(start) {
  params_.validate();
}

void WheelOdometry::update(double left_wheel_angle_rad, double right_wheel_angle_rad) {
  if (!have_reference_) {
    have_reference_ = true;
    last_left_rad_ = left_wheel_angle_rad;
    last_right_rad_ = right_wheel_angle_rad;
    return;
  }
  const double left_m = (left_wheel_angle_rad - last_left_rad_) * params_.wheel_radius_m;
  const double right_m = (right_wheel_angle_rad - last_right_rad_) * params_.wheel_radius_m;
  last_left_rad_ = left_wheel_angle_rad;
  last_right_rad_ = right_wheel_angle_rad;

  const double distance_m = 0.5 * (left_m + right_m);
  const double turn_rad = (right_m - left_m) / params_.track_m;
  // Along an arc the chord points at half the turn; its length shrinks by sinc(turn / 2).
  const double half_turn = 0.5 * turn_rad;
  const double chord_scale = std::abs(half_turn) < 1e-9 ? 1.0 : std::sin(half_turn) / half_turn;
  const double heading = pose_.yaw_rad + half_turn;
  pose_.x_m += distance_m * chord_scale * std::cos(heading);
  pose_.y_m += distance_m * chord_scale * std::sin(heading);
  pose_.yaw_rad = wrapAngle(pose_.yaw_rad + turn_rad);
  path_length_m_ += std::abs(distance_m);
}

}  // namespace corridor::nav
