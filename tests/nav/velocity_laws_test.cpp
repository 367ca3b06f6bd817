#include "nav/velocity_laws.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace corridor::nav {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(VelocityLawsTest, HighSafetyEq9And10) {
  const VelocityParams p;  // v_max 0.75 m/s, w_max 1 rad/s
  struct Case {
    double theta, v, w;
  };
  for (const Case c : {Case{0.0, 0.75, 0.0}, Case{kPi / 4, 0.375, 0.5}, Case{-kPi / 4, 0.375, -0.5},
                       Case{kPi / 2, 0.0, 1.0}, Case{-kPi / 2, 0.0, -1.0}}) {
    const VelocityCommand cmd = velocityLaw(p, c.theta, false, 10.0);
    EXPECT_NEAR(cmd.linear_mps, c.v, 1e-12) << c.theta;
    EXPECT_NEAR(cmd.angular_radps, c.w, 1e-12) << c.theta;
  }
}

TEST(VelocityLawsTest, LowSafetyScalesByDbOverDs) {
  const VelocityParams p;
  struct Case {
    double theta, v, w;
  };
  // d_b / d_s = 0.4 (0.1 m of 0.25 m): v scaled by 0.4; w unchanged.
  for (const Case c : {Case{0.0, 0.3, 0.0}, Case{kPi / 4, 0.15, 0.5}, Case{-kPi / 4, 0.15, -0.5},
                       Case{kPi / 2, 0.0, 1.0}, Case{-kPi / 2, 0.0, -1.0}}) {
    const VelocityCommand cmd = velocityLaw(p, c.theta, true, 0.4);
    EXPECT_NEAR(cmd.linear_mps, c.v, 1e-12) << c.theta;
    EXPECT_NEAR(cmd.angular_radps, c.w, 1e-12) << c.theta;
  }
  // Touching: no forward speed. Never faster than high safety.
  EXPECT_EQ(velocityLaw(p, 0.0, true, 0.0).linear_mps, 0.0);
  EXPECT_NEAR(velocityLaw(p, 0.0, true, 4.0).linear_mps, 0.75, 1e-12);
}

TEST(VelocityLawsTest, SymmetricInThetaAndClipped) {
  const VelocityParams p;
  for (const double t : {0.1, 0.7, 1.3}) {
    EXPECT_DOUBLE_EQ(velocityLaw(p, t, false, 1).linear_mps,
                     velocityLaw(p, -t, false, 1).linear_mps);
  }
  EXPECT_EQ(velocityLaw(p, 3.0, false, 1).linear_mps, 0.0);
  EXPECT_NEAR(velocityLaw(p, 3.0, false, 1).angular_radps, 1.0, 1e-12);
}

TEST(VelocityLawsTest, AsPrintedEq9DrivesFasterTurningRightCappedAtVmax) {
  // symmetric_velocity off: v = v_max Abs(1 - 2 theta/pi), capped at v_max. At theta = pi/4 the
  // factor is 1/2 (0.375 m/s); at -pi/4 it is 3/2, capped: 0.75 m/s; at -pi/2 it is 2, capped.
  // The symmetric law gives 0.375 m/s for both signs.
  VelocityParams p;
  p.symmetric_velocity = false;
  EXPECT_NEAR(velocityLaw(p, kPi / 4, false, 1).linear_mps, 0.375, 1e-12);
  EXPECT_NEAR(velocityLaw(p, -kPi / 4, false, 1).linear_mps, 0.75, 1e-12);
  EXPECT_NEAR(velocityLaw(p, -kPi / 2, false, 1).linear_mps, 0.75, 1e-12);
  EXPECT_NEAR(velocityLaw(p, kPi / 2, false, 1).linear_mps, 0.0, 1e-12);
  // theta = -pi/8: factor 5/4 capped; low safety at d_b = 0.1 m (d_s 0.25) scales it by 0.4.
  EXPECT_NEAR(velocityLaw(p, -kPi / 8, true, 0.4).linear_mps, 0.3, 1e-12);
  // Eq. 10 is the same either way.
  EXPECT_NEAR(velocityLaw(p, -kPi / 4, false, 1).angular_radps, -0.5, 1e-12);
}

TEST(VelocityLawsTest, ParamsValidate) {
  VelocityParams p;
  p.max_linear_mps = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(VelocityLawsTest, PlayersMotionGeneratorSlowsTheTurnWithTheSpeed) {
  VelocityParams p;  // v_max 0.75 m/s, w_max 1 rad/s
  p.nd_motion_generator = true;
  const double theta = 0.3;
  // High safety: c = 1, v = v_max cos(theta), w = w_max sin(theta).
  const VelocityCommand free = velocityLaw(p, theta, false, 0.1);
  EXPECT_NEAR(free.linear_mps, 0.75 * std::cos(theta), 1e-12);
  EXPECT_NEAR(free.angular_radps, std::sin(theta), 1e-12);
  // d_b / d_s = 0.5: both halve.
  const VelocityCommand near = velocityLaw(p, theta, true, 0.5);
  EXPECT_NEAR(near.linear_mps, 0.5 * free.linear_mps, 1e-12);
  EXPECT_NEAR(near.angular_radps, 0.5 * free.angular_radps, 1e-12);
  // Never below a fifth (Player's max(0.2, ...)).
  const VelocityCommand touching = velocityLaw(p, theta, true, 0.0);
  EXPECT_NEAR(touching.linear_mps, 0.2 * free.linear_mps, 1e-12);
  EXPECT_NEAR(touching.angular_radps, 0.2 * free.angular_radps, 1e-12);
}

}  // namespace
}  // namespace corridor::nav
