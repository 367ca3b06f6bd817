#pragma once

#include "nav/param_fields.h"
#include "nav/velocity_command.h"

namespace corridor::nav {

/// Parameters of the velocity laws, Eqs. 9-10.
struct VelocityParams {
  double max_linear_mps = 0.75;    ///< v_max: the paper's traversing speed
  double max_angular_radps = 1.0;  ///< w_max
  /// d_s of Eq. 9's low-safety law (the Navigator sets it to the ND's security distance).
  double security_distance_m = 0.25;
  /// NavigationAdditions' symmetric_velocity (set by the Navigator).
  bool symmetric_velocity = true;

  /// Throws std::invalid_argument naming the field, its rule and the bad value.
  void validate() const;
  /// The field list (see nav/param_fields.h): keys as a scenario's `velocity` mapping.
  template <class Self, class V>
  requires FieldsOf<Self, VelocityParams>
  static void fields(Self& self, V& v) {
    v.number("max_linear_mps", self.max_linear_mps, Unit::kMetresPerSecond, Bounds::above(0.0));
    v.number("max_angular_deg_s", self.max_angular_radps, Unit::kRadiansPerSecond,
             Bounds::above(0.0));
    v.number("security_distance_m", self.security_distance_m, Unit::kMetres, Bounds::above(0.0),
             Access::kCodeOnly);  // the ND's d_s
    v.flag("symmetric_velocity", self.symmetric_velocity, Access::kCodeOnly);
  }
};

/// Eqs. 9-10: the command for a direction theta_v in [-pi/2, pi/2] (clipped if outside).
/// High safety: v = v_max h; low safety: v = v_max min(1, d_b/d_s) h; both: w = 2 w_max
/// theta_v / pi. The heading factor h is 1 - 2|theta_v|/pi (symmetric_velocity), else the
/// printed Abs(1 - 2 theta_v/pi) capped at 1.
[[nodiscard]] VelocityCommand velocityLaw(const VelocityParams& params, double theta_v_rad,
                                          bool low_safety, double nearest_boundary_m);

}  // namespace corridor::nav
