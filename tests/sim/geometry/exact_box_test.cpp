// The exact ray-box and segment-box tests every pixel is decided by. Expected distances come from
// the boxes' faces written out by hand, not from the code's slabs.
#include "sim/geometry/exact_box.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace corridor::sim {
namespace {

geometry::ExactBox box(const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                       double yaw_rad = 0.0) {
  geometry::ExactBox b;
  b.axes = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.center = center;
  b.half_extents = half;
  b.body_id = 7;
  return b;
}

const Eigen::Vector3d kOrigin = Eigen::Vector3d::Zero();

TEST(ExactBox, RayMeetsTheNearFaceWithItsNormalFacingBack) {
  // The face nearest the origin is the plane x = 3 - 0.5.
  geometry::ExactBoxHit hit;
  ASSERT_TRUE(
      geometry::rayMeetsBox(box({3, 0, 0}, {0.5, 1, 2}), kOrigin, Eigen::Vector3d::UnitX(), hit));
  EXPECT_EQ(hit.distance, 2.5);
  EXPECT_EQ(hit.normal, Eigen::Vector3d(-1, 0, 0));
  // Along -y towards a box below the origin: its top face y = -4 + 1 faces +y.
  ASSERT_TRUE(
      geometry::rayMeetsBox(box({0, -4, 0}, {0.5, 1, 2}), kOrigin, -Eigen::Vector3d::UnitY(), hit));
  EXPECT_EQ(hit.distance, 3.0);
  EXPECT_EQ(hit.normal, Eigen::Vector3d(0, 1, 0));
}

TEST(ExactBox, AYawedBoxIsMetWhereItsTurnedExtentLies) {
  // Turned a quarter round z, the box's 0.5 half-width lies along world x: the face at x = 2.5.
  const geometry::ExactBox turned = box({3, 0, 0}, {1, 0.5, 2}, std::numbers::pi / 2);
  geometry::ExactBoxHit hit;
  ASSERT_TRUE(geometry::rayMeetsBox(turned, kOrigin, Eigen::Vector3d::UnitX(), hit));
  EXPECT_NEAR(hit.distance, 2.5, 1e-12);
  EXPECT_NEAR(hit.normal.x(), -1.0, 1e-12);
  EXPECT_NEAR(hit.normal.norm(), 1.0, 1e-12);
  // At 45 degrees a ray along x meets the turned square's corner edge at x = 3 - sqrt(2) / 2.
  const geometry::ExactBox diamond = box({3, 0, 0}, {0.5, 0.5, 2}, std::numbers::pi / 4);
  ASSERT_TRUE(geometry::rayMeetsBox(diamond, kOrigin, Eigen::Vector3d::UnitX(), hit));
  EXPECT_NEAR(hit.distance, 3.0 - std::sqrt(0.5), 1e-12);
}

TEST(ExactBox, FromInsideTheExitFaceIsMetFacingBack) {
  geometry::ExactBoxHit hit;
  ASSERT_TRUE(
      geometry::rayMeetsBox(box({0, 0, 0}, {1, 2, 3}), kOrigin, Eigen::Vector3d::UnitY(), hit));
  EXPECT_EQ(hit.distance, 2.0);
  EXPECT_EQ(hit.normal, Eigen::Vector3d(0, -1, 0));
}

TEST(ExactBox, BoxesBehindAndBesideAreMissed) {
  geometry::ExactBoxHit hit;
  EXPECT_FALSE(
      geometry::rayMeetsBox(box({-3, 0, 0}, {1, 1, 1}), kOrigin, Eigen::Vector3d::UnitX(), hit));
  // Parallel to the x faces and outside their slab.
  EXPECT_FALSE(
      geometry::rayMeetsBox(box({3, 1.5, 0}, {1, 1, 1}), kOrigin, Eigen::Vector3d::UnitX(), hit));
  // Diagonal, passing beside the box's corner.
  const Eigen::Vector3d diagonal = Eigen::Vector3d(1, 1.2, 0).normalized();
  EXPECT_FALSE(geometry::rayMeetsBox(box({3, 0, 0}, {1, 1, 1}), kOrigin, diagonal, hit));
}

TEST(ExactBox, ARayThroughAnEdgeTakesTheFaceOfTheLowestAxis) {
  // Along the diagonal of the xy-plane the ray meets the edge x = y = 1 of the box [1, 3]^2 at
  // the same distance on both faces: the x face (axis 0) is taken.
  const Eigen::Vector3d diagonal = Eigen::Vector3d(1, 1, 0).normalized();
  geometry::ExactBoxHit hit;
  ASSERT_TRUE(geometry::rayMeetsBox(box({2, 2, 0}, {1, 1, 1}), kOrigin, diagonal, hit));
  EXPECT_EQ(hit.normal, Eigen::Vector3d(-1, 0, 0));
  EXPECT_NEAR(hit.distance, std::sqrt(2.0), 1e-12);
}

TEST(ExactBox, SegmentsCrossOnlyTheSurfaceBetweenTheirEnds) {
  const geometry::ExactBox b = box({3, 0, 0}, {0.5, 1, 1});
  const Eigen::Vector3d to_x(4, 0, 0);  // the near face, x = 2.5, lies 0.625 of the way along
  EXPECT_TRUE(geometry::segmentCrossesBox(b, kOrigin, to_x, 1.0));
  EXPECT_TRUE(geometry::segmentCrossesBox(b, kOrigin, to_x, 0.625));
  EXPECT_FALSE(geometry::segmentCrossesBox(b, kOrigin, to_x, 0.62));
  // From inside, out through the far face at x = 3.5, and wholly inside (no face crossed).
  EXPECT_TRUE(geometry::segmentCrossesBox(b, {3, 0, 0}, {1, 0, 0}, 1.0));
  EXPECT_FALSE(geometry::segmentCrossesBox(b, {2.8, 0, 0}, {0.4, 0, 0}, 1.0));
  // Going away from the box.
  EXPECT_FALSE(geometry::segmentCrossesBox(b, kOrigin, -to_x, 1.0));
}

}  // namespace
}  // namespace corridor::sim
