#include "nav/nearness_diagram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "nav/occupancy_grid.h"

namespace corridor::nav {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// An axis-aligned box in the base frame (x forward, y left).
struct Rect {
  double x0, x1, y0, y1;
};

// A grid whose occupied cells are exactly the cells of the given boxes (one committed frame).
OccupancyGrid gridWith(const std::vector<Rect>& boxes) {
  OccupancyGrid grid;
  const double step = grid.params().cell_m;
  for (const Rect& b : boxes) {
    for (double x = b.x0 + step / 2; x < b.x1; x += step) {
      for (double y = b.y0 + step / 2; y < b.y1; y += step) grid.addObstacle({x, y});
    }
  }
  grid.commitFrame();
  return grid;
}

TEST(RobotFootprintTest, BoundaryDistanceIsThePioneerRectangle) {
  const RobotFootprint f;
  EXPECT_NEAR(f.boundaryDistance(0.0), 0.313, 1e-12);
  EXPECT_NEAR(f.boundaryDistance(kPi), 0.313, 1e-12);
  EXPECT_NEAR(f.boundaryDistance(kPi / 2), 0.2525, 1e-12);
  EXPECT_NEAR(f.boundaryDistance(-kPi / 2), 0.2525, 1e-12);
  // The corner direction reaches the corner.
  const double corner = std::atan2(0.2525, 0.313);
  EXPECT_NEAR(f.boundaryDistance(corner), std::hypot(0.313, 0.2525), 1e-9);
  EXPECT_NEAR(f.boundaryDistance(30 * kDeg), 0.313 / std::cos(30 * kDeg), 1e-12);
}

TEST(NearnessDiagramTest, SectorsCoverTheCircle) {
  NearnessDiagram nd;
  EXPECT_EQ(nd.sectorOf(-kPi + 1e-9), 0);
  EXPECT_EQ(nd.sectorOf(kPi), 179);  // wraps to (-pi, pi]: pi is the last sector
  EXPECT_EQ(nd.sectorOf(0.001), 90);
  EXPECT_EQ(nd.sectorOf(-0.001), 89);
  EXPECT_NEAR(nd.sectorAngle(90), 1.0 * kDeg, 1e-12);
}

TEST(NearnessDiagramTest, FreeSpaceIsHsgrStraightToTheGoal) {
  NearnessDiagram nd;
  const NdResult& r = nd.evaluate(gridWith({}), {2.0, 0.5});
  EXPECT_EQ(name(r.situation), "HSGR");
  EXPECT_EQ(r.target, NdTarget::kGoal);
  EXPECT_NEAR(r.theta_v_rad, std::atan2(0.5, 2.0), 1e-12);
  EXPECT_FALSE(r.low_safety);
  EXPECT_DOUBLE_EQ(r.nearest_boundary_m, 3.0);
  ASSERT_EQ(r.regions.size(), 1u);
  EXPECT_EQ(r.regions[0].width, 180);
}

TEST(NearnessDiagramTest, GoalBehindABoxIsHswrPassingTheNearEdgeAtTheSecurityDistance) {
  // A box ahead hides the goal; its left edge (16.7 deg) is nearer the goal sector than its right
  // edge (-31 deg), and the free space beyond it is a wide valley.
  NearnessDiagram nd;
  const NdResult& r = nd.evaluate(gridWith({{1.0, 1.4, -0.6, 0.3}}), {2.5, 0.0});
  EXPECT_EQ(name(r.situation), "HSWR");
  EXPECT_EQ(r.target, NdTarget::kFirstDiscontinuity);
  EXPECT_FALSE(r.low_safety);
  ASSERT_GE(r.chosen_region, 0);
  EXPECT_GT(r.regions[static_cast<std::size_t>(r.chosen_region)].width, 45);
  // theta = edge bearing + atan2(W/2 + d_s, edge distance): the robot's side passes the edge at
  // d_s. The edge cell centre is (1.025, 0.275): 15.0 deg + atan2(0.5025, 1.061) = 40.3 deg.
  const double edge = std::atan2(0.275, 1.025);
  const double expected = edge + std::atan2(0.2525 + 0.25, std::hypot(1.025, 0.275));
  EXPECT_NEAR(r.theta_v_rad, expected, 2.5 * kDeg);
  EXPECT_GT(r.theta_v_rad, std::atan2(0.3, 1.0));
}

TEST(NearnessDiagramTest, BoxBesideTheStraightPathLeadsAroundItEarlyNotStraightAtTheGoal) {
  // The goal sector is free, but a box 1.2 m ahead reaches to 0.2 m right of the robot's centre
  // line: driving straight at the goal would pass it inside d_s. ND must steer round it now, in
  // high safety, rather than wait for low safety beside it.
  NearnessDiagram nd;
  const NdResult& r = nd.evaluate(gridWith({{1.2, 1.6, -0.6, -0.2}}), {1.6, 0.0});
  EXPECT_NE(name(r.situation), "HSGR");
  EXPECT_FALSE(r.low_safety);
  EXPECT_GT(r.theta_v_rad, 10.0 * kDeg);  // to the left, away from the box
  // Moved 0.4 m further right, the box leaves the robot's path and its margin: straight on.
  const NdResult& clear = nd.evaluate(gridWith({{1.2, 1.6, -1.0, -0.6}}), {1.6, 0.0});
  EXPECT_EQ(name(clear.situation), "HSGR");
  EXPECT_NEAR(clear.theta_v_rad, 0.0, 1e-12);
}

TEST(NearnessDiagramTest, WithoutGoalSideClearanceTheBoxBesideThePathIsHsgrStraightOn) {
  // goal_side_clearance off: Player's test alone. The box of the test above leaves the goal
  // clear (1.6 m ahead, the box 0.4 m from it at the nearest) and no left obstacle narrows the
  // way, so the goal is HSGR and the robot heads straight at it.
  NdParams params;
  params.goal_side_clearance = false;
  NearnessDiagram nd(params);
  const NdResult& r = nd.evaluate(gridWith({{1.2, 1.6, -0.6, -0.2}}), {1.6, 0.0});
  EXPECT_EQ(name(r.situation), "HSGR");
  EXPECT_NEAR(r.theta_v_rad, 0.0, 1e-12);
}

TEST(NearnessDiagramTest, NarrowGapBetweenTwoBoxesIsHsnrAlongItsBisector) {
  // Gap from y = -0.3 to 0.5 at x = 1.2 (0.8 m, wider than the robot); the goal hides behind the
  // left box, whose inner edge is the nearest discontinuity.
  NearnessDiagram nd;
  const NdResult& r =
      nd.evaluate(gridWith({{1.2, 1.6, -1.5, -0.3}, {1.2, 1.6, 0.5, 1.5}}), {2.5, 1.0});
  EXPECT_EQ(name(r.situation), "HSNR");
  ASSERT_GE(r.chosen_region, 0);
  const NdRegion& region = r.regions[static_cast<std::size_t>(r.chosen_region)];
  EXPECT_LE(region.width, 45);
  EXPECT_TRUE(region.first_rising);
  EXPECT_TRUE(region.last_rising);
  // The bisector of the gap's edges, -14.0 and 22.6 deg: 4.3 deg, to half a 2-degree sector (a
  // bisector one sector off fails).
  const double expected = 0.5 * (std::atan2(-0.3, 1.2) + std::atan2(0.5, 1.2));
  EXPECT_NEAR(r.theta_v_rad, expected, 1.0 * kDeg);
  EXPECT_GT(r.theta_v_rad, 0.0);
}

TEST(NearnessDiagramTest, ObstacleOnOneSideInsideSecurityDistanceIsLs1TurningAway) {
  // A wall 0.12 m from the robot's right side, the goal straight ahead.
  NearnessDiagram nd;
  const NdResult& r = nd.evaluate(gridWith({{-0.5, 0.5, -0.4, -0.35}}), {2.0, 0.0});
  EXPECT_EQ(name(r.situation), "LS1");
  EXPECT_TRUE(r.low_safety);
  EXPECT_EQ(r.closest_left_sector, -1);
  ASSERT_GE(r.closest_right_sector, 0);
  // Nearest cell centres (+-0.025, -0.375): clearance along their bearing 0.1225 / sin(86.2 deg)
  // = 0.1228, c = 0.49; theta = (1 - c) * (away direction, 86.2 or 93.8 deg) = 0.77-0.83 rad,
  // to the left.
  EXPECT_NEAR(r.nearest_boundary_m, 0.1225 / std::sin(std::atan2(0.375, 0.025)), 1e-6);
  EXPECT_GT(r.theta_v_rad, 0.3);
  EXPECT_NEAR(r.theta_v_rad, (1.0 - r.nearest_boundary_m / 0.25) * (kPi / 2), 0.05);
  // Mirrored, it turns right by about the same amount (the tie between the two nearest cells is
  // broken by sector order, so not exactly).
  NearnessDiagram mirrored;
  const NdResult& m = mirrored.evaluate(gridWith({{-0.5, 0.5, 0.35, 0.4}}), {2.0, 0.0});
  EXPECT_EQ(name(m.situation), "LS1");
  EXPECT_NEAR(m.theta_v_rad, -r.theta_v_rad, 0.08);
  EXPECT_LT(m.theta_v_rad, -0.3);
}

TEST(NearnessDiagramTest, ObstaclesOnBothSidesInsideSecurityDistanceIsLs2Centring) {
  // Walls (cell centres at y = -0.425 and 0.475) 0.1725 m and 0.2225 m from the robot's sides:
  // it steers left, towards the middle.
  NearnessDiagram nd;
  const NdResult& r =
      nd.evaluate(gridWith({{-0.6, 1.0, -0.45, -0.40}, {-0.6, 1.0, 0.45, 0.5}}), {2.0, 0.0});
  EXPECT_EQ(name(r.situation), "LS2");
  ASSERT_GE(r.closest_left_sector, 0);
  ASSERT_GE(r.closest_right_sector, 0);
  const double cl = (0.475 - 0.2525) / 0.25;
  const double cr = (0.425 - 0.2525) / 0.25;
  EXPECT_GT(r.theta_v_rad, 0.0);
  EXPECT_NEAR(r.theta_v_rad, (cl - cr) / (cl + cr) * (kPi / 2), 0.02);
  // Centred between symmetric walls it goes straight.
  NearnessDiagram centred;
  const NdResult& c =
      centred.evaluate(gridWith({{-0.6, 1.0, -0.45, -0.40}, {-0.6, 1.0, 0.40, 0.45}}), {2.0, 0.0});
  EXPECT_EQ(name(c.situation), "LS2");
  EXPECT_NEAR(c.theta_v_rad, 0.0, 1e-9);
}

TEST(NearnessDiagramTest, EnclosedRobotReportsNoValley) {
  std::vector<Eigen::Vector2d> ring;
  for (int i = 0; i < 720; ++i) {
    const double a = i * kPi / 360;
    ring.emplace_back(0.8 * std::cos(a), 0.8 * std::sin(a));
  }
  NearnessDiagram nd;
  const NdResult& r = nd.evaluatePoints(ring, {2.0, -0.5});
  EXPECT_EQ(r.situation, NdSituation::kNoValley);
  EXPECT_EQ(name(r.situation), "no_valley");
  EXPECT_EQ(r.chosen_region, -1);
  EXPECT_LT(r.theta_v_rad, 0.0);  // towards the goal side
}

TEST(NearnessDiagramTest, Ls1BlendPastMinusPiStaysARightTurn) {
  // Player's LS clamp of -(pi + 0.01) became +pi - 0.01 after normalisation, a left turn. Here the
  // goal is at -80 deg and one obstacle 0.03 m from the front-right corner region (-18 deg), left
  // of the goal direction: turning away from it goes clockwise past -pi.
  const double bearing = -18.0 * kDeg;
  const double range = RobotFootprint{}.boundaryDistance(bearing) + 0.03;
  NearnessDiagram nd;
  const NdResult& r = nd.evaluatePoints({{range * std::cos(bearing), range * std::sin(bearing)}},
                                        {2.0 * std::cos(-80 * kDeg), 2.0 * std::sin(-80 * kDeg)});
  EXPECT_EQ(name(r.situation), "LS1");
  EXPECT_GE(r.closest_left_sector, 0);
  EXPECT_LT(r.theta_unclipped_rad, -kPi);
  EXPECT_DOUBLE_EQ(r.theta_v_rad, -kPi / 2);
}

TEST(NearnessDiagramTest, ChoiceTestsTheNavigabilityValueNotAnAddress) {
  // Player's nd passed &flag (always true) to pick which discontinuity to test. Here a wall
  // closes the near (left) edge of the box against the side: that way is not navigable, so the
  // far (right) edge must be taken.
  NearnessDiagram nd;
  const NdResult& r =
      nd.evaluate(gridWith({{1.0, 1.4, -0.6, 0.3}, {1.0, 1.4, 0.55, 1.5}}), {2.5, 0.0});
  ASSERT_NE(r.situation, NdSituation::kNoValley);
  EXPECT_LT(r.theta_v_rad, 0.0);
}

TEST(NearnessDiagramTest, EvaluationDoesNotGrowMemory) {
  NearnessDiagram nd;
  const OccupancyGrid grid = gridWith({{1.2, 1.6, -1.5, -0.3}, {1.2, 1.6, 0.5, 1.5}});
  nd.evaluate(grid, {2.5, 1.0});
  const std::size_t capacity = nd.result().regions.capacity();
  const double* data = nd.result().distance_m.data();
  for (int i = 0; i < 10; ++i) nd.evaluate(grid, {2.5, -1.0 + 0.2 * i});
  EXPECT_EQ(nd.result().regions.capacity(), capacity);
  EXPECT_EQ(nd.result().distance_m.data(), data);
}

TEST(NearnessDiagramTest, ParamsValidateNamesFieldAndValue) {
  NdParams params;
  params.sectors = 7;
  try {
    params.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("NdParams.sectors"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("7"), std::string::npos);
  }
  params = {};
  params.footprint.half_width_m = 0.0;
  EXPECT_THROW(NearnessDiagram{params}, std::invalid_argument);
}

}  // namespace
}  // namespace corridor::nav
