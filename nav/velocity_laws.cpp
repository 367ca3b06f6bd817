#include "nav/velocity_laws.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace corridor::nav {

void VelocityParams::validate() const { checkFields(*this, "VelocityParams"); }

VelocityCommand velocityLaw(const VelocityParams& params, double theta_v_rad, bool low_safety,
                            double safety_ratio) {
  constexpr double kHalfPi = std::numbers::pi / 2;
  const double theta =
      std::isfinite(theta_v_rad) ? std::clamp(theta_v_rad, -kHalfPi, kHalfPi) : 0.0;
  // Eq. 9's d_b/d_s, capped at 1 so that low safety never drives faster than high safety; 1 in
  // high safety, 0 when not finite.
  double ratio = 1.0;
  if (low_safety) ratio = std::isfinite(safety_ratio) ? std::clamp(safety_ratio, 0.0, 1.0) : 0.0;
  if (params.nd_motion_generator) {
    const double c = std::max(0.2, ratio);
    return {params.max_linear_mps * c * std::cos(theta),
            params.max_angular_radps * c * std::sin(theta)};
  }
  // The paper prints Abs(1 - 2 theta/pi), which drives faster when turning right than left and
  // reaches 2 v_max at theta = -pi/2; the symmetric 1 - 2|theta|/pi is what ND implementations
  // use and what the paper's decision tree implies. Printed, it is capped at the v_max the paper
  // calls the maximum.
  const double heading_factor = params.symmetric_velocity
                                    ? 1.0 - std::abs(theta) / kHalfPi
                                    : std::min(1.0, std::abs(1.0 - theta / kHalfPi));
  return {params.max_linear_mps * heading_factor * ratio,
          params.max_angular_radps * theta / kHalfPi};
}

}  // namespace corridor::nav
