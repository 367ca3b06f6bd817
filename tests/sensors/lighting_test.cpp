// Window crossings towards the sun: the prefiltered and batched searches give crossing()'s
// answers exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "sensors/lighting.h"

namespace corridor::sensors {
namespace {

// Four windows on the left wall (y = 1.37) and one on the right, as the worlds' windows are.
std::vector<WindowOpening> corridorWindows() {
  std::vector<WindowOpening> windows;
  for (const double x : {2.5, 5.5, 8.5, 11.5}) {
    windows.push_back({{x - 0.8, 1.37, 0.9}, {1.6, 0.0, 0.0}, {0.0, 0.0, 1.4}, {0.0, 1.0, 0.0}});
  }
  windows.push_back({{6.0, -1.37, 0.9}, {1.6, 0.0, 0.0}, {0.0, 0.0, 1.4}, {0.0, -1.0, 0.0}});
  // A second pane outside the first window, larger than it: rays through both must get the
  // first window's crossing, the first in order.
  windows.push_back({{1.0, 1.6, 0.5}, {3.0, 0.0, 0.0}, {0.0, 0.0, 2.5}, {0.0, 1.0, 0.0}});
  // A skylight at an angle to every axis: no term of its dot products is zero, so that a sum
  // taken in another order than crossing()'s shows in the last bits.
  windows.push_back({{12.3, 1.1, 1.5}, {1.2, -0.9, 0.0}, {0.432, 0.576, -0.96}, {0.48, 0.64, 0.6}});
  return windows;
}

// The first window, in order, whose crossing() takes the point: what both searches must answer.
bool bruteForce(const std::vector<WindowOpening>& windows, const Eigen::Vector3d& point,
                const Eigen::Vector3d& direction, Eigen::Vector3d& at) {
  for (const WindowOpening& w : windows) {
    if (w.crossing(point, direction, at)) return true;
  }
  return false;
}

TEST(WindowsTowards, BatchAndSinglePointSearchesGiveCrossingsAnswers) {
  const auto windows = corridorWindows();
  Lighting sun;
  sun.sun = true;
  sun.sun_azimuth_rad = 110.0 * std::numbers::pi / 180.0;
  sun.sun_elevation_rad = 45.0 * std::numbers::pi / 180.0;
  const Eigen::Vector3d direction = sun.sunDirection();
  const WindowsTowards towards(windows, direction);
  // Floor and wall points of a corridor in pixel-like order (neighbours close together), and
  // points whose ray passes within a hair of a window's edge, where the prefilter's margin acts.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> along(0.0, 15.0), across(-1.25, 1.25), up(0.0, 2.7);
  std::vector<Eigen::Vector3d> points;
  for (int run = 0; run < 400; ++run) {
    Eigen::Vector3d p(along(random), across(random), run % 3 == 0 ? up(random) : 0.0);
    for (int k = 0; k < 50; ++k) {
      points.push_back(p);
      p.x() += 0.01;
    }
  }
  for (const WindowOpening& w : windows) {
    for (const double a : {0.0, 1.0}) {
      for (const double nudge : {-1e-12, 0.0, 1e-12}) {
        const Eigen::Vector3d on_edge = w.corner + (a + nudge) * w.edge_a + 0.5 * w.edge_b;
        points.push_back(on_edge - 2.0 * direction / direction.dot(w.outward));
      }
    }
  }
  // Every third point is not asked about (NaN): it must come out uncrossed whatever its ray does.
  const std::size_t n = points.size();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> x(n), y(n), z(n);
  auto asked = [](std::size_t i) { return i % 3 != 1; };
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = asked(i) ? points[i].x() : kNaN;
    y[i] = asked(i) ? points[i].y() : kNaN;
    z[i] = asked(i) ? points[i].z() : kNaN;
  }
  std::vector<std::uint8_t> crossed(n, 7);
  std::vector<double> at_x(n), at_y(n), at_z(n);
  towards.firstCrossings({n, x.data(), y.data(), z.data()},
                         {crossed.data(), at_x.data(), at_y.data(), at_z.data()});
  int crossing_points = 0, not_asked_crossing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    SCOPED_TRACE(i);
    Eigen::Vector3d expected_at, single_at;
    const bool expected = bruteForce(windows, points[i], direction, expected_at);
    const bool single = towards.firstCrossing(points[i], single_at);
    ASSERT_EQ(expected, single);
    if (!asked(i)) {
      ASSERT_EQ(crossed[i], 0);
      not_asked_crossing += expected;
      continue;
    }
    ASSERT_EQ(expected, crossed[i] != 0);
    if (!expected) continue;
    ++crossing_points;
    EXPECT_EQ(expected_at, single_at);
    // Bit for bit, not merely close.
    EXPECT_EQ(expected_at, Eigen::Vector3d(at_x[i], at_y[i], at_z[i]));
  }
  // Enough of both answers for the comparison to mean something.
  EXPECT_GT(crossing_points, 1000);
  EXPECT_LT(crossing_points, static_cast<int>(n) - 1000);
  EXPECT_GT(not_asked_crossing, 100);
}

TEST(WindowsTowards, NoWindowFacesASunAlongTheCorridor) {
  const auto windows = corridorWindows();
  const WindowsTowards towards(windows, Eigen::Vector3d(1.0, 0.0, 0.0));  // along the corridor
  const std::vector<double> x(10, 3.0), y(10, 0.0), z(10, 0.0);
  std::vector<std::uint8_t> crossed(10, 1);
  std::vector<double> at(10);
  towards.firstCrossings({10, x.data(), y.data(), z.data()},
                         {crossed.data(), at.data(), at.data(), at.data()});
  EXPECT_EQ(std::vector<std::uint8_t>(10, 0), crossed);
  towards.firstCrossings({}, {});  // no points: nothing is read or written
}

}  // namespace
}  // namespace corridor::sensors
