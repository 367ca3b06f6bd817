#pragma once

#include "nav/param_fields.h"
#include "nav/velocity_command.h"

namespace corridor::nav {

/// Parameters of the velocity laws, Eqs. 9-10.
struct VelocityParams {
  double max_linear_mps = 0.75;    ///< v_max: the paper's traversing speed
  double max_angular_radps = 1.0;  ///< w_max
  /// NavigationAdditions' symmetric_velocity (set by the Navigator).
  bool symmetric_velocity = true;
  /// Player's non-holonomic motion generator (`GenerarMovimientoFicticio`, nd.cc) instead of
  /// Eqs. 9-10: v = v_max c cos(theta_v), w = w_max c sin(theta_v), c = max(0.2, d_b/d_s), so
  /// near an obstacle the turn slows with the speed. The paper prints Eqs. 9-10: off.
  bool nd_motion_generator = false;

  /// Throws std::invalid_argument naming the field, its rule and the bad value.
  void validate() const;
  /// The field list (see nav/param_fields.h): keys as a scenario's `velocity` mapping.
  template <class Self, class V>
  requires FieldsOf<Self, VelocityParams>
  static void fields(Self& self, V& v) {
    v.number("max_linear_mps", self.max_linear_mps, Unit::kMetresPerSecond, Bounds::above(0.0));
    v.number("max_angular_deg_s", self.max_angular_radps, Unit::kRadiansPerSecond,
             Bounds::above(0.0));
    v.flag("symmetric_velocity", self.symmetric_velocity, Access::kCodeOnly);
    v.flag("nd_motion_generator", self.nd_motion_generator);
  }
};

/// Eqs. 9-10: the command for a direction theta_v in [-pi/2, pi/2] (clipped if outside).
/// High safety: v = v_max h; low safety: v = v_max min(1, d_b/d_s) h; both: w = 2 w_max
/// theta_v / pi. The heading factor h is 1 - 2|theta_v|/pi (symmetric_velocity), else the
/// printed Abs(1 - 2 theta_v/pi) capped at 1. `safety_ratio` is d_b/d_s (NdResult's). With
/// nd_motion_generator, Player's law instead (see VelocityParams).
[[nodiscard]] VelocityCommand velocityLaw(const VelocityParams& params, double theta_v_rad,
                                          bool low_safety, double safety_ratio);

}  // namespace corridor::nav
