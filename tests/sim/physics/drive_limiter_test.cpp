#include "sim/physics/drive_limiter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace corridor::sim {
namespace {

constexpr double kDt = 1.0 / 240.0;

spec::DriveLimits limits() {
  spec::DriveLimits l;
  l.max_speed_mps = 1.0;
  l.max_turn_rate_radps = 2.0;
  l.accel_mps2 = 0.3;
  l.decel_mps2 = 0.6;
  l.turn_accel_radps2 = 1.74;
  return l;
}

TEST(DriveLimiter, StepsNeverExceedTheAccelerationLimits) {
  physics::DriveLimiter limiter(limits());
  const double targets[][2] = {{0.8, 1.5}, {-0.5, -1.0}, {0.2, 0.0}, {1.0, 2.0}, {0.0, 0.0}};
  nav::VelocityCommand previous = limiter.setpoint();
  for (const auto& t : targets) {
    limiter.setTarget({t[0], t[1]});
    for (int i = 0; i < 2000; ++i) {
      const nav::VelocityCommand s = limiter.advance(kDt);
      const double dv = std::abs(s.linear_mps - previous.linear_mps) / kDt;
      const double dw = std::abs(s.angular_radps - previous.angular_radps) / kDt;
      EXPECT_LE(dv, 0.6 + 1e-9);
      EXPECT_LE(dw, 1.74 + 1e-9);
      // Speeding up is held to the (lower) acceleration limit.
      if (std::abs(s.linear_mps) > std::abs(previous.linear_mps) + 1e-12) {
        EXPECT_LE(dv, 0.3 + 1e-9);
      }
      previous = s;
    }
    EXPECT_DOUBLE_EQ(limiter.setpoint().linear_mps, t[0]);
    EXPECT_DOUBLE_EQ(limiter.setpoint().angular_radps, t[1]);
  }
}

TEST(DriveLimiter, RampTakesTheExpectedTime) {
  physics::DriveLimiter limiter(limits());
  limiter.setTarget({0.6, 0.0});
  int steps = 0;
  while (limiter.setpoint().linear_mps < 0.6) {
    limiter.advance(kDt);
    ++steps;
  }
  EXPECT_NEAR(steps, 480, 1);  // 0.6 m/s at 0.3 m/s^2: 2 s (one step of rounding)
  limiter.setTarget({0.0, 0.0});
  steps = 0;
  while (limiter.setpoint().linear_mps > 0.0) {
    limiter.advance(kDt);
    ++steps;
  }
  EXPECT_NEAR(steps, 240, 1);  // decelerating at 0.6 m/s^2: 1 s
}

TEST(DriveLimiter, ClampsToTheSpeedLimitsAndStopsOnNonFiniteCommands) {
  physics::DriveLimiter limiter(limits());
  limiter.setTarget({5.0, -9.0});
  EXPECT_DOUBLE_EQ(limiter.target().linear_mps, 1.0);
  EXPECT_DOUBLE_EQ(limiter.target().angular_radps, -2.0);
  limiter.setTarget(
      {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()});
  EXPECT_DOUBLE_EQ(limiter.target().linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(limiter.target().angular_radps, 0.0);
}

}  // namespace
}  // namespace corridor::sim
