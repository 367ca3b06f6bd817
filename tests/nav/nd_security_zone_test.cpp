#include "nav/nd_security_zone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace corridor::nav {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

NdParams playerDefaults() {
  NdParams p;  // the Pioneer 2-AT's 626 x 505 mm outline, avoid_dist 0.5 m
  p.usePlayerChoices();
  return p;
}

TEST(NdSecurityZoneTest, OursIsUniform) {
  const NdParams ours;
  for (const double a : {0.0, 0.7, kPi / 2, 2.5, kPi, -1.0}) {
    EXPECT_EQ(securityDistance(ours, a), 0.25) << a;
  }
}

// Worked out from the zone's geometry: avoid_dist d = 0.5 m ahead of the front arc and d/4 =
// 0.125 m behind the rear, joined along each side by the line tangent to the circle of 0.125 m
// about the rear corner (-0.313, 0.2525) and the circle of 0.5 m about the front corner
// (0.313, 0.2525).
TEST(NdSecurityZoneTest, PlayersZoneAheadBesideAndBehind) {
  const NdParams p = playerDefaults();
  // Ahead: the zone's arc is the outline's front arc widened by d.
  EXPECT_NEAR(securityDistance(p, 0.0), 0.5, 1e-12);
  // Behind: the line 0.125 m behind the rear.
  EXPECT_NEAR(securityDistance(p, kPi), 0.125, 1e-12);
  EXPECT_NEAR(securityDistance(p, -kPi), 0.125, 1e-12);
  // Beside (90 deg): the tangent's normal leans back by asin((0.5 - 0.125) / 0.626), so where
  // it crosses the y axis it lies (0.125 + 0.5) / 2 / cos(lean) above the corners' line, whose
  // height is the outline's 0.2525 there: d_s = 0.3125 / sqrt(1 - (0.375 / 0.626)^2).
  const double lean_sin = 0.375 / 0.626;
  const double beside = 0.3125 / std::sqrt(1.0 - lean_sin * lean_sin);
  EXPECT_NEAR(beside, 0.390275, 1e-6);
  EXPECT_NEAR(securityDistance(p, kPi / 2), beside, 1e-12);
  EXPECT_NEAR(securityDistance(p, -kPi / 2), beside, 1e-12);
  // Symmetric about the heading, between the rear's and (beside the front corners, where the
  // corner's circle stands out of the outline's flat side) a little more than the front's.
  for (double a = 2 * kDeg; a <= kPi; a += 2 * kDeg) {
    const double here = securityDistance(p, a);
    EXPECT_NEAR(securityDistance(p, -a), here, 1e-12) << a / kDeg;
    EXPECT_GE(here, 0.125 - 1e-12) << a / kDeg;
    EXPECT_LE(here, 0.6) << a / kDeg;
  }
}

TEST(NdSecurityZoneTest, TheDiagramCarriesTheZoneAtEachSectorsBisector) {
  const NearnessDiagram nd(playerDefaults());
  const NdResult& r = nd.result();
  // Sector 90 is centred 1 deg left of the heading, inside the front arc; sector 0 at -179 deg.
  EXPECT_NEAR(r.security_m[90], 0.5, 1e-12);
  EXPECT_NEAR(r.security_m[0], 0.125 / std::cos(1 * kDeg), 1e-12);
  // The outline ahead is the arc through the front corners.
  EXPECT_NEAR(r.boundary_m[90], std::hypot(0.313, 0.2525), 1e-12);
}

}  // namespace
}  // namespace corridor::nav
