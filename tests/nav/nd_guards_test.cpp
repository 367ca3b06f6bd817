#include "nav/nd_guards.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Core>

namespace corridor::nav {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

NdParams playerDefaults() {
  NdParams p;  // the Pioneer 2-AT: front and rear 0.313 m, half width 0.2525 m
  p.usePlayerChoices();
  p.goal_side_clearance = false;  // Player's own navigability test
  return p;
}

// The guards' verdict on a command for the obstacle points, the goal 2 m ahead.
VelocityCommand guarded(const std::vector<Eigen::Vector2d>& points, VelocityCommand command) {
  const NdParams params = playerDefaults();
  NearnessDiagram nd(params);
  const NdResult& r = nd.evaluatePoints(points, {2.0, 0.0});
  return applyRectangleGuards(params, r, command);
}

// A point just outside the front arc (radius hypot(0.313, 0.2525) = 0.4022 m) on the right, 38
// deg off the heading (the corners are at 38.9 deg): within Player's guard margin, avoid_dist /
// 20 = 0.025 m. Two such points, left and right, stand 0.5075 m apart: the robot's 0.505 m fits
// between them, so the goal ahead stays the target.
TEST(NdGuardsTest, FrontContactStopsForwardMotionAndKeepsTheTurn) {
  const double r = std::hypot(0.313, 0.2525) + 0.01;
  const Eigen::Vector2d right_front(r * std::cos(-38 * kDeg), r * std::sin(-38 * kDeg));
  const VelocityCommand out = guarded({right_front}, {0.5, 0.3});
  EXPECT_EQ(out.linear_mps, 0.0);
  EXPECT_EQ(out.angular_radps, 0.3);
  // One on each side: turning would sweep a corner into one of them; forward motion stays.
  const Eigen::Vector2d left_front(right_front.x(), -right_front.y());
  const VelocityCommand both = guarded({right_front, left_front}, {0.5, 0.3});
  EXPECT_EQ(both.linear_mps, 0.5);
  EXPECT_EQ(both.angular_radps, 0.0);
  // Silent 1 m away.
  const VelocityCommand far = guarded({right_front.normalized()}, {0.5, 0.3});
  EXPECT_EQ(far.linear_mps, 0.5);
  EXPECT_EQ(far.angular_radps, 0.3);
}

// A point beside the rear-left corner, 5 mm outside the left side (7 mm from the outline along
// its bearing, within half the guard margin, 0.0125 m): a right turn swings the rear into it, a
// left turn away from it.
TEST(NdGuardsTest, RearSwingBlocksTheTurnTowardTheObstacleOnly) {
  const Eigen::Vector2d rear_left(-0.25, 0.2575);
  const VelocityCommand right_turn = guarded({rear_left}, {0.4, -0.6});
  EXPECT_EQ(right_turn.angular_radps, 0.0);
  EXPECT_EQ(right_turn.linear_mps, 0.4);
  const VelocityCommand left_turn = guarded({rear_left}, {0.4, 0.6});
  EXPECT_EQ(left_turn.angular_radps, 0.6);
  // The mirror image on the right blocks the left turn.
  const Eigen::Vector2d rear_right(-0.25, -0.2575);
  EXPECT_EQ(guarded({rear_right}, {0.4, 0.6}).angular_radps, 0.0);
  EXPECT_EQ(guarded({rear_right}, {0.4, -0.6}).angular_radps, -0.6);
  // Silent 1 m away.
  EXPECT_EQ(guarded({{-0.25, 1.2525}}, {0.4, -0.6}).angular_radps, -0.6);
}

TEST(NdGuardsTest, OffByDefault) {
  const NdParams ours;
  NearnessDiagram nd(ours);
  const NdResult& r = nd.evaluatePoints({{-0.25, 0.2575}, {0.4, -0.2}}, {2.0, 0.0});
  const VelocityCommand out = applyRectangleGuards(ours, r, {0.5, -0.3});
  EXPECT_EQ(out.linear_mps, 0.5);
  EXPECT_EQ(out.angular_radps, -0.3);
}

TEST(NdGuardsTest, EmergencyStopForAnObstacleInsideTheFrontArc) {
  NearnessDiagram player(playerDefaults());
  // 0.38 m ahead, 20 deg right: outside the rectangle's front (0.313 m) but inside the arc.
  const Eigen::Vector2d inside(0.38 * std::cos(-20 * kDeg), 0.38 * std::sin(-20 * kDeg));
  EXPECT_EQ(player.evaluatePoints({inside}, {2.0, 0.0}).situation, NdSituation::kEmergencyStop);
  EXPECT_EQ(name(NdSituation::kEmergencyStop), "emergency_stop");
  EXPECT_NE(player.evaluatePoints({1.5 * inside}, {2.0, 0.0}).situation,
            NdSituation::kEmergencyStop);
  NearnessDiagram ours;
  EXPECT_NE(ours.evaluatePoints({inside}, {2.0, 0.0}).situation, NdSituation::kEmergencyStop);
}

}  // namespace
}  // namespace corridor::nav
