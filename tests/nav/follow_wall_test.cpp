#include "nav/follow_wall.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace corridor::nav {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTol = 1e-9;

// A skirting line as perception reports it: the wall y = wall_y_world (a line along world x) seen
// from a robot at world (0, robot_y) heading yaw.
SkirtingLine wallLine(double wall_y_world, double robot_y, double yaw) {
  SkirtingLine line;
  line.found = true;
  double direction = -yaw;
  // A line's direction is defined modulo pi; perception reports it within (-pi/2, pi/2].
  while (direction > std::numbers::pi / 2) direction -= std::numbers::pi;
  while (direction <= -std::numbers::pi / 2) direction += std::numbers::pi;
  line.direction_rad = direction;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const Eigen::Vector2d on_line_base(s * (wall_y_world - robot_y), c * (wall_y_world - robot_y));
  const Eigen::Vector2d left_normal(-std::sin(direction), std::cos(direction));
  line.offset_m = left_normal.dot(on_line_base);
  line.foot_m = line.offset_m * left_normal;
  line.inliers = 100;
  line.confidence = 1.0;
  return line;
}

// The corridor of the paper, 2.5 m wide; the robot at the world origin, the right wall 0.8 m away.
constexpr double kRightWallY = -0.8;
constexpr double kLeftWallY = 1.7;
// td_eff = td + half width = 0.3 + 0.2525: the centre line's distance from the followed wall.
constexpr double kTdEff = 0.5525;

TEST(FollowWallTest, ParallelCaseGoalIsTdFromTheRightWallAtTheLookAhead) {
  FollowWall wall;
  const FollowWallResult& r =
      wall.update(wallLine(kLeftWallY, 0.0, 0.0), wallLine(kRightWallY, 0.0, 0.0), {}, 0.0);
  EXPECT_EQ(r.status, FollowWallStatus::kOk);
  EXPECT_EQ(r.which, FollowWallCase::kParallel);
  EXPECT_EQ(name(r.which), "parallel");
  // x_goal = x_r - td in the paper's frame: base y = -0.8 + 0.5525 = -0.2475, 1.6 m ahead.
  EXPECT_NEAR(r.goal_base.x(), 1.6, kTol);
  EXPECT_NEAR(r.goal_base.y(), -0.2475, kTol);
  ASSERT_TRUE(r.width_estimate_valid);
  EXPECT_NEAR(r.width_estimate_m, 2.5, kTol);
}

TEST(FollowWallTest, GeneralCaseGoalLiesOnTheReferenceLineOfEq8) {
  // The robot is yawed 10 deg to the left of the corridor axis. The reference line is the world
  // line y = -0.8 + 0.5525 = -0.2475; at 1.6 m ahead in the base frame its lateral position is
  // -tan(10)(1.6 + 0.2475 sin 10) - 0.2475 cos 10 = -0.17633 * 1.64298 - 0.24374 = -0.53345.
  FollowWall wall;
  const double yaw = 10.0 * kDeg;
  const FollowWallResult& r =
      wall.update(wallLine(kLeftWallY, 0.0, yaw), wallLine(kRightWallY, 0.0, yaw), {0, 0, yaw}, 0);
  EXPECT_EQ(r.which, FollowWallCase::kGeneral);
  EXPECT_NEAR(r.goal_base.x(), 1.6, kTol);
  EXPECT_NEAR(r.goal_base.y(), -0.53345, 1e-5);
  EXPECT_TRUE(r.reference_valid);
  EXPECT_NEAR(r.reference_slope, -std::tan(yaw), 1e-9);
  // Both lines are 2.5 m apart: the estimate is the true width.
  EXPECT_NEAR(r.width_estimate_m, 2.5, 1e-9);
}

TEST(FollowWallTest, Eq5UsesTheTdoParameterAndReportsTheMeasuredWidth) {
  // Lines 2.0 m apart while TD_o says 2.5 m: Eq. 5 puts the reference at td / TD_o = 0.221 of the
  // way across, 0.442 m from the right wall (world y = -0.358). At 1.6 m ahead with 10 deg yaw:
  // -tan(10)(1.6 + 0.358 sin 10) - 0.358 cos 10 = -0.17633 * 1.66217 - 0.35256 = -0.64565.
  FollowWall wall;
  const double yaw = 10.0 * kDeg;
  const FollowWallResult& r =
      wall.update(wallLine(1.2, 0.0, yaw), wallLine(kRightWallY, 0.0, yaw), {0, 0, yaw}, 0);
  EXPECT_EQ(r.which, FollowWallCase::kGeneral);
  EXPECT_NEAR(r.goal_base.y(), -0.64565, 1e-4);
  ASSERT_TRUE(r.width_estimate_valid);
  EXPECT_NEAR(r.width_estimate_m, 2.0, 1e-9);
}

TEST(FollowWallTest, PerpendicularToTheLeftWallTurnsRightDownTheCorridor) {
  FollowWall wall;
  // First frame along the corridor: it fixes the corridor direction (world +x).
  wall.update(wallLine(kLeftWallY, 0.0, 0.0), wallLine(kRightWallY, 0.0, 0.0), {}, 0.0);
  // Turned to face the left wall 1.7 m ahead; perception labels a wall ahead by its offset sign.
  const double yaw = 90.0 * kDeg;
  const SkirtingLine ahead = wallLine(kLeftWallY, 0.0, yaw);
  SkirtingLine none;
  const SkirtingLine& as_left = ahead.offset_m > 0 ? ahead : none;
  const SkirtingLine& as_right = ahead.offset_m > 0 ? none : ahead;
  const FollowWallResult& r = wall.update(as_left, as_right, {0, 0, yaw}, 0.1);
  EXPECT_EQ(r.which, FollowWallCase::kPerpendicular);
  // Down the corridor is to the robot's right: y_goal = -1.6. The reference line lies
  // TD_o - td = 2.5 - 0.5525 = 1.9475 before the wall ahead: x_goal = 1.7 - 1.9475 = -0.2475.
  EXPECT_NEAR(r.goal_base.y(), -1.6, kTol);
  EXPECT_NEAR(r.goal_base.x(), -0.2475, 1e-9);
  EXPECT_FALSE(r.width_estimate_valid);
}

TEST(FollowWallTest, PerpendicularToTheRightWallTurnsLeftDownTheCorridor) {
  FollowWall wall;
  wall.update(wallLine(kLeftWallY, 0.0, 0.0), wallLine(kRightWallY, 0.0, 0.0), {}, 0.0);
  const double yaw = -90.0 * kDeg;
  const SkirtingLine ahead = wallLine(kRightWallY, 0.0, yaw);
  SkirtingLine none;
  const FollowWallResult& r = ahead.offset_m > 0 ? wall.update(ahead, none, {0, 0, yaw}, 0.1)
                                                 : wall.update(none, ahead, {0, 0, yaw}, 0.1);
  EXPECT_EQ(r.which, FollowWallCase::kPerpendicular);
  // y_goal = +1.6 (down the corridor, to the left), x_goal = y_r - td = 0.8 - 0.5525 = 0.2475.
  EXPECT_NEAR(r.goal_base.y(), 1.6, kTol);
  EXPECT_NEAR(r.goal_base.x(), 0.2475, 1e-9);
}

TEST(FollowWallTest, OneWallOffsetsTdFromTheFollowedWallOrTdoMinusTdFromTheOther) {
  SkirtingLine none;
  {
    FollowWall wall;
    const FollowWallResult& r = wall.update(none, wallLine(kRightWallY, 0.0, 0.0), {}, 0.0);
    EXPECT_EQ(r.status, FollowWallStatus::kOneWall);
    EXPECT_EQ(name(r.status), "one_wall");
    EXPECT_NEAR(r.goal_base.y(), -0.2475, kTol);
    EXPECT_FALSE(r.width_estimate_valid);
  }
  {
    // Only the left wall: the reference is TD_o - td = 1.9475 from it, the same line.
    FollowWall wall;
    const FollowWallResult& r = wall.update(wallLine(kLeftWallY, 0.0, 0.0), none, {}, 0.0);
    EXPECT_NEAR(r.goal_base.y(), 1.7 - 1.9475, kTol);
  }
  {
    // TD_o is the parameter: a 3 m corridor setting puts the goal 2.4475 from the left wall.
    FollowWallParams params;
    params.corridor_width_m = 3.0;
    FollowWall wall(params);
    const FollowWallResult& r = wall.update(wallLine(kLeftWallY, 0.0, 0.0), none, {}, 0.0);
    EXPECT_NEAR(r.goal_base.y(), 1.7 - 2.4475, kTol);
  }
  {
    // A yawed single wall: the reference is the line moved perpendicularly by td, so the goal
    // agrees with the two-wall general case.
    FollowWall wall;
    const double yaw = 10.0 * kDeg;
    const FollowWallResult& r = wall.update(none, wallLine(kRightWallY, 0.0, yaw), {0, 0, yaw}, 0);
    EXPECT_EQ(r.which, FollowWallCase::kGeneral);
    EXPECT_NEAR(r.goal_base.y(), -0.53345, 1e-5);
  }
}

TEST(FollowWallTest, TdIsRespected) {
  FollowWallParams params;
  params.target_distance_m = 0.5;
  FollowWall wall(params);
  const FollowWallResult& r =
      wall.update(wallLine(kLeftWallY, 0.0, 0.0), wallLine(kRightWallY, 0.0, 0.0), {}, 0.0);
  EXPECT_NEAR(r.goal_base.y(), -0.8 + 0.5 + 0.2525, kTol);
  // Measured to the robot centre instead of its side.
  params.robot_half_width_m = 0.0;
  FollowWall centre(params);
  EXPECT_NEAR(centre.update(wallLine(kLeftWallY, 0.0, 0.0), wallLine(kRightWallY, 0.0, 0.0), {}, 0)
                  .goal_base.y(),
              -0.3, kTol);
}

TEST(FollowWallTest, NoWallsHoldsTheLastGoalMovedByOdometryThenReportsLostWalls) {
  FollowWall wall;
  wall.update(wallLine(kLeftWallY, 0.0, 0.0), wallLine(kRightWallY, 0.0, 0.0), {}, 0.0);
  SkirtingLine none;
  // Moved 0.5 m forward and turned 90 deg left: the goal (1.6, -0.2475) is now at
  // (x, y) = (-0.2475, -(1.6 - 0.5)) in the base frame.
  const Pose2 moved{0.5, 0.0, 90.0 * kDeg};
  const FollowWallResult& held = wall.update(none, none, moved, 1.0);
  EXPECT_EQ(held.status, FollowWallStatus::kNoWallsHolding);
  EXPECT_EQ(held.which, FollowWallCase::kHeld);
  EXPECT_NEAR(held.goal_base.x(), -0.2475, 1e-9);
  EXPECT_NEAR(held.goal_base.y(), -1.1, 1e-9);
  EXPECT_NEAR(held.seconds_without_walls, 1.0, kTol);
  const FollowWallResult& lost = wall.update(none, none, moved, 2.5);
  EXPECT_EQ(lost.status, FollowWallStatus::kLostWalls);
  EXPECT_EQ(name(lost.status), "lost_walls");
  EXPECT_NEAR(lost.goal_base.y(), -1.1, 1e-9);
  // A wall seen again recovers.
  EXPECT_EQ(wall.update(none, wallLine(kRightWallY, 0.0, 0.0), {}, 3.0).status,
            FollowWallStatus::kOneWall);
}

TEST(FollowWallTest, WithoutTheHoldAFrameWithNoLineLosesTheWallsAtOnce) {
  FollowWallParams params;
  params.hold_goal_without_walls = false;
  FollowWall wall(params);
  wall.update(wallLine(kLeftWallY, 0.0, 0.0), wallLine(kRightWallY, 0.0, 0.0), {}, 0.0);
  SkirtingLine none;
  // 0.1 s without a line, far inside the 2 s the hold would allow.
  EXPECT_EQ(wall.update(none, none, {}, 0.1).status, FollowWallStatus::kLostWalls);
  EXPECT_EQ(wall.update(none, wallLine(kRightWallY, 0.0, 0.0), {}, 0.2).status,
            FollowWallStatus::kOneWall);
}

TEST(FollowWallTest, NothingEverSeenHeadsStraightAhead) {
  FollowWall wall;
  SkirtingLine none;
  const FollowWallResult& r = wall.update(none, none, {}, 5.0);
  EXPECT_EQ(r.status, FollowWallStatus::kNoWallsHolding);
  EXPECT_NEAR(r.goal_base.x(), 1.6, kTol);
  EXPECT_NEAR(r.goal_base.y(), 0.0, kTol);
}

TEST(FollowWallTest, LeftAndRightAreMirrorImages) {
  for (const double yaw_deg : {0.0, 10.0, -7.0}) {
    const double yaw = yaw_deg * kDeg;
    FollowWall right_follower;
    FollowWallParams params;
    params.side = WallSide::kLeft;
    FollowWall left_follower(params);
    const FollowWallResult r = right_follower.update(
        wallLine(kLeftWallY, 0.0, yaw), wallLine(kRightWallY, 0.0, yaw), {0, 0, yaw}, 0);
    // The mirror world: y -> -y, yaw -> -yaw; left and right swap.
    const FollowWallResult l = left_follower.update(
        wallLine(-kRightWallY, 0.0, -yaw), wallLine(-kLeftWallY, 0.0, -yaw), {0, 0, -yaw}, 0);
    EXPECT_EQ(r.which, l.which) << yaw_deg;
    EXPECT_NEAR(r.goal_base.x(), l.goal_base.x(), 1e-9) << yaw_deg;
    EXPECT_NEAR(r.goal_base.y(), -l.goal_base.y(), 1e-9) << yaw_deg;
  }
}

TEST(FollowWallTest, ParamsValidateNamesFieldAndValue) {
  FollowWallParams params;
  params.look_ahead_m = -1.0;
  try {
    params.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("FollowWallParams.look_ahead_m"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos);
  }
  params = {};
  params.target_distance_m = 2.4;
  EXPECT_THROW(FollowWall{params}, std::invalid_argument);
}

TEST(FollowWallTest, TurnedBackUpTheCorridorTheGoalStaysDownItOnTheFollowedSide) {
  // Round an obstacle the robot may turn past 90 degrees. The walls then appear swapped (the
  // followed right wall on its left) and the goal must still lie down the corridor, td from the
  // right wall: behind the robot, not ahead of it.
  FollowWall wall;
  wall.update(wallLine(kLeftWallY, 0.0, 0.0), wallLine(kRightWallY, 0.0, 0.0), {}, 0.0);
  for (const double yaw_deg : {150.0, 180.0, -160.0}) {
    const double yaw = yaw_deg * kDeg;
    // Seen from the turned robot, the world's right wall is on its left.
    const FollowWallResult& r = wall.update(wallLine(kRightWallY, 0.0, yaw),
                                            wallLine(kLeftWallY, 0.0, yaw), {0, 0, yaw}, 0.1);
    ASSERT_TRUE(r.reference_valid) << yaw_deg;
    const Pose2 goal = Pose2{0, 0, yaw}.compose({r.goal_base.x(), r.goal_base.y(), 0.0});
    EXPECT_GT(goal.x_m, 1.0) << yaw_deg << ": down the corridor, as at the start";
    EXPECT_NEAR(goal.y_m, kRightWallY + kTdEff, 0.15) << yaw_deg;
  }
}

TEST(FollowWallTest, WithoutTurnBackEqs4To8LeadTheTurnedRobotBackUpTheCorridor) {
  // turn_back off: the turned robot takes the wall on its right (the world's left wall) as the
  // followed one and puts the goal 1.6 m ahead of itself, up the corridor. At 180 deg the
  // world's left wall (y 1.7) is on its right: the goal is td_eff from it, 1.6 m behind the
  // start in world x.
  FollowWallParams params;
  params.turn_back = false;
  FollowWall wall(params);
  wall.update(wallLine(kLeftWallY, 0.0, 0.0), wallLine(kRightWallY, 0.0, 0.0), {}, 0.0);
  const double yaw = 180.0 * kDeg;
  const FollowWallResult& r = wall.update(wallLine(kRightWallY, 0.0, yaw),
                                          wallLine(kLeftWallY, 0.0, yaw), {0, 0, yaw}, 0.1);
  ASSERT_TRUE(r.reference_valid);
  const Pose2 goal = Pose2{0, 0, yaw}.compose({r.goal_base.x(), r.goal_base.y(), 0.0});
  EXPECT_NEAR(goal.x_m, -1.6, 1e-9);
  EXPECT_NEAR(goal.y_m, kLeftWallY - kTdEff, 1e-9);
}

}  // namespace
}  // namespace corridor::nav
