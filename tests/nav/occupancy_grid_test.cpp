#include "nav/occupancy_grid.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace corridor::nav {
namespace {

// The window indices (ix, iy) of the cells above zero log-odds.
std::vector<std::array<int, 2>> occupiedCells(const OccupancyGrid& grid) {
  std::vector<std::array<int, 2>> cells;
  for (int iy = 0; iy < grid.cellsPerSide(); ++iy) {
    for (int ix = 0; ix < grid.cellsPerSide(); ++ix) {
      if (grid.cellLogOdds(ix, iy) > 0.0f) cells.push_back({ix, iy});
    }
  }
  return cells;
}

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(OccupancyGrid, HasThePapersDefaultWindow) {
  const OccupancyGrid grid;
  EXPECT_EQ(grid.cellsPerSide(), 120);  // 6 m at 5 cm
  EXPECT_EQ(grid.occupiedCount(), 0);
  EXPECT_EQ(grid.logOdds({1.0, 1.0}), 0.0f);
  EXPECT_DOUBLE_EQ(grid.probability({1.0, 1.0}), 0.5);
}

TEST(OccupancyGrid, HitsAndMissesAccumulateOncePerFrameAndClamp) {
  const OccupancyGridParams params;
  OccupancyGrid grid(params);
  // Many points in one cell in one frame count once; an obstacle beats free in the same frame.
  for (int i = 0; i < 10; ++i) grid.addObstacle({1.01, 0.51});
  grid.addFree({1.02, 0.52});
  grid.addFree({-1.01, -0.51});
  grid.commitFrame();
  EXPECT_FLOAT_EQ(grid.logOdds({1.01, 0.51}), params.log_odds_hit);
  EXPECT_FLOAT_EQ(grid.logOdds({-1.01, -0.51}), params.log_odds_miss);
  EXPECT_TRUE(grid.isOccupied({1.01, 0.51}));
  EXPECT_FALSE(grid.isOccupied({-1.01, -0.51}));
  EXPECT_NEAR(grid.probability({1.01, 0.51}), 1.0 / (1.0 + std::exp(-params.log_odds_hit)), 1e-6);
  for (int frame = 0; frame < 20; ++frame) {
    grid.addObstacle({1.01, 0.51});
    grid.addFree({-1.01, -0.51});
    grid.commitFrame();
  }
  EXPECT_FLOAT_EQ(grid.logOdds({1.01, 0.51}), params.log_odds_max);
  EXPECT_FLOAT_EQ(grid.logOdds({-1.01, -0.51}), params.log_odds_min);
  // Outside the window: ignored, reads as unknown.
  grid.addObstacle({3.5, 0.0});
  grid.commitFrame();
  EXPECT_EQ(grid.logOdds({3.5, 0.0}), 0.0f);
  EXPECT_EQ(grid.occupiedCount(), 1);
}

TEST(OccupancyGrid, MemoryFollowsTheRobotThroughTranslationAndRotation) {
  OccupancyGrid grid;
  grid.reset({0.3, -0.2, 20.0 * kDeg});
  // An obstacle 1.5 m ahead of the robot.
  grid.addObstacle({1.5, 0.0});
  grid.commitFrame();
  // Drive 1.5 m forward along the heading and turn 90 deg left: the obstacle is now at the
  // robot's position... shifted: 1.5 m straight ahead became 0 ahead, and after the turn it is
  // still at the same odometry point, which the base frame sees at the origin.
  const Pose2 start{0.3, -0.2, 20.0 * kDeg};
  const Pose2 moved = start.compose({1.5, 0.0, 90.0 * kDeg});
  grid.moveTo(moved);
  EXPECT_TRUE(grid.isOccupied({0.0, 0.0}));
  // Back up 1 m (in the new heading): the obstacle is 1 m ahead.
  grid.moveTo(moved.compose({-1.0, 0.0, 0.0}));
  EXPECT_TRUE(grid.isOccupied({1.0, 0.0}));
  EXPECT_FALSE(grid.isOccupied({0.0, 0.0}));
  EXPECT_EQ(grid.occupiedCount(), 1);
}

TEST(OccupancyGrid, CellsThatScrollOutAreForgotten) {
  OccupancyGrid grid;
  grid.addObstacle({-2.5, 0.0});  // 2.5 m behind
  grid.commitFrame();
  EXPECT_TRUE(grid.isOccupied({-2.5, 0.0}));
  grid.moveTo({1.0, 0.0, 0.0});  // now 3.5 m behind: outside the 3 m half-window
  EXPECT_EQ(grid.occupiedCount(), 0);
  grid.moveTo({0.0, 0.0, 0.0});  // back: the memory is gone, not restored
  EXPECT_FALSE(grid.isOccupied({-2.5, 0.0}));
  // A jump further than the window clears everything.
  grid.addObstacle({0.5, 0.5});
  grid.commitFrame();
  grid.moveTo({100.0, 0.0, 0.0});
  EXPECT_EQ(grid.occupiedCount(), 0);
}

TEST(OccupancyGrid, CellCentresAreInTheBaseFrame) {
  OccupancyGrid grid;
  grid.reset({2.0, 1.0, 90.0 * kDeg});
  grid.addObstacle({1.0, 0.0});  // 1 m ahead = odometry (2, 2)
  grid.commitFrame();
  const std::vector<std::array<int, 2>> cells = occupiedCells(grid);
  ASSERT_EQ(cells.size(), 1u);
  const Eigen::Vector2d c = grid.cellCentreBase(cells[0][0], cells[0][1]);
  EXPECT_NEAR(c.x(), 1.0, 0.05);
  EXPECT_NEAR(c.y(), 0.0, 0.05);
}

TEST(OccupancyGrid, NearestPointOfACellFacesTheRobot) {
  // Cells are 5 cm squares on the odometry frame's 5 cm lattice. The robot at (0.01, 0.02),
  // turned 90 deg left; the cell [1.00, 1.05] x [0.00, 0.05] spans the robot's y, so its point
  // nearest the robot is (1.00, 0.02) on its near edge: 0.99 m to the robot's right.
  OccupancyGrid grid;
  grid.reset({0.01, 0.02, std::numbers::pi / 2});
  grid.addObstacle({0.01, -1.01});  // odometry (1.02, 0.03) in the base frame
  grid.commitFrame();
  const std::vector<std::array<int, 2>> cells = occupiedCells(grid);
  ASSERT_EQ(cells.size(), 1u);
  const Eigen::Vector2d near = grid.cellNearestPointBase(cells[0][0], cells[0][1]);
  EXPECT_NEAR(near.x(), 0.0, 1e-12);
  EXPECT_NEAR(near.y(), -0.99, 1e-12);
  const Eigen::Vector2d centre = grid.cellCentreBase(cells[0][0], cells[0][1]);
  EXPECT_NEAR(centre.x(), 0.005, 1e-12);
  EXPECT_NEAR(centre.y(), -1.015, 1e-12);
}

TEST(OccupancyGrid, ValidateNamesTheField) {
  OccupancyGridParams p;
  p.log_odds_miss = 0.5f;
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("log_odds_miss"), std::string::npos) << e.what();
  }
  p = OccupancyGridParams{};
  p.size_m = 0.01;
  EXPECT_THROW(OccupancyGrid{p}, std::invalid_argument);
}

}  // namespace
}  // namespace corridor::nav
