#pragma once

#include "nav/param_fields.h"
#include "nav/pose2.h"

namespace corridor::nav {

/// Geometry that turns wheel rotation into robot motion. For a skid-steer base the track is the
/// calibrated effective track (larger than the geometric one because the wheels slide sideways
/// while turning), as in the Pioneer firmware's conversion factors.
struct WheelOdometryParams {
  double wheel_radius_m = 0.0975;
  double track_m = 0.33;

  /// Throws std::invalid_argument naming the field, its rule and the bad value.
  void validate() const;
  /// The field list (see nav/param_fields.h). Scenarios take both from the robot file.
  template <class Self, class V>
  requires FieldsOf<Self, WheelOdometryParams>
  static void fields(Self& self, V& v) {
    v.number("wheel_radius_m", self.wheel_radius_m, Unit::kMetres, Bounds::above(0.0));
    v.number("track_m", self.track_m, Unit::kMetres, Bounds::above(0.0));
  }
};

/// Dead reckoning from the accumulated angles of the left and right wheels, as a real Pioneer
/// reports them from its encoders. Integrates each increment along an arc (exact for a constant
/// turn rate between readings).
class WheelOdometry {
 public:
  /// Starts at `start` with both wheel angles taken as the zero reference at the first update.
  explicit WheelOdometry(const WheelOdometryParams& params, const Pose2& start = {});

  /// Feeds the current absolute wheel angles (radians, unwrapped, forward positive).
  void update(double left_wheel_angle_rad, double right_wheel_angle_rad);

  /// The dead-reckoned pose in the frame the odometry started in.
  [[nodiscard]] const Pose2& pose() const { return pose_; }

  /// Distance travelled by the axle centre, summed over increments (always non-negative).
  [[nodiscard]] double pathLength() const { return path_length_m_; }

 private:
  WheelOdometryParams params_;
  Pose2 pose_;
  double path_length_m_ = 0.0;
  bool have_reference_ = false;
  double last_left_rad_ = 0.0;
  double last_right_rad_ = 0.0;
};

}  // namespace corridor::nav
