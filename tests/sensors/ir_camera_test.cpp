// The IR camera's counts, noise and tables, against values worked out here by hand from the
// published figures (not from the code's own arithmetic).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sensors/indirect_light.h"
#include "sensors/ir_camera.h"

namespace corridor::sensors {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(IrCamera, ProjectorIrradianceIsSixtyMilliwattsOverTheDepthField) {
  const IrCamera camera{KinectParams{}};
  // 0.060 W over (2 tan 29.25 deg) x (2 tan 22.8 deg) = 1.12005 m x 0.84072 m at 1 m.
  EXPECT_NEAR(camera.projectorIrradianceAt1m(), 0.060 / (1.12005 * 0.84072), 1e-6);
  EXPECT_NEAR(camera.countsPerIrradiance(), 590.0 / 0.0637176, 0.5);
}

TEST(IrCamera, DotCountsAreLandausFormula) {
  const IrCamera camera{KinectParams{}};
  // I_u 5.90e8 cos / r^2 with r in mm: 5.90e8 / 2000^2 = 147.5 at 2 m.
  EXPECT_NEAR(camera.dotCounts(1.0, 1.0, 2.0), 147.5, 1e-9);
  EXPECT_NEAR(camera.dotCounts(0.8, std::cos(60.0 * kDeg), 3.0), 0.8 * 5.90e8 * 0.5 / 9.0e6, 1e-9);
}

TEST(IrCamera, SunThroughClearGlassIsTwoOrdersAboveThePattern) {
  // Gupta, Yin & Nayar: sunlight is often 1e2-1e5 times the projected light. ASTM G173's
  // 0.916 W m^-2 nm^-1 over a 10 nm filter, through 0.8 glass: 7.33 W/m^2 against 0.0637.
  const IrCamera camera{KinectParams{}};
  const double ratio = camera.inBand(0.916 * 0.8) / camera.projectorIrradianceAt1m();
  EXPECT_NEAR(ratio, 7.328 / 0.063698, 0.1);
  EXPECT_GT(ratio, 1e2);
  EXPECT_LT(ratio, 1e5);
}

TEST(IrCamera, GammaCdfHasItsClosedFormsAtWholeShapes) {
  EXPECT_NEAR(regularizedGammaP(1.0, 0.7), 1.0 - std::exp(-0.7), 1e-12);
  EXPECT_NEAR(regularizedGammaP(2.0, 3.0), 1.0 - std::exp(-3.0) * 4.0, 1e-12);
  EXPECT_NEAR(regularizedGammaP(3.0, 30.0), 1.0, 1e-10);
  EXPECT_EQ(regularizedGammaP(4.54, 0.0), 0.0);
}

TEST(IrCamera, ADotThatFillsTheRangeSaturatesAndAFaintOneIsLostInTheNoise) {
  const IrCamera camera{KinectParams{}};
  // Landau's mean Gamma factor is 4.54 * 0.196 = 0.89. A dot of 2000 counts stays below full
  // scale only for G < 0.51: P(4.54, 0.51 / 0.196) = 0.180 of the dots, far below the 2/3 a
  // window needs.
  EXPECT_NEAR(camera.verdict(2000.0, 0.0).unsaturated_dots, 0.180, 0.002);
  EXPECT_LT(camera.verdict(2000.0, 0.0).keep(), 1e-9);
  // A 100-count dot: 81 dots of mean 89 against sigma ~10.6 is far above Rose's 5.
  EXPECT_GT(camera.verdict(100.0, 0.0).keep(), 0.999);
  // SNR = sqrt(81) * 0.89 * I / 10.4 = 5 at I = 6.49 counts: half the windows found.
  EXPECT_NEAR(camera.verdict(6.49, 0.0).detect, 0.5, 0.03);
  EXPECT_LT(camera.verdict(3.0, 0.0).keep(), 0.01);
}

TEST(IrCamera, ABackgroundNearFullScaleSaturatesAPatternThatWouldShowAtNight) {
  const IrCamera camera{KinectParams{}};
  EXPECT_GT(camera.verdict(300.0, 0.0).keep(), 0.99);
  EXPECT_LT(camera.verdict(300.0, 900.0).keep(), 0.01);
}

TEST(IrCamera, ClippedDotsOnADarkBackgroundStillShowThePatternToTheFirmware) {
  const IrCamera camera{KinectParams{}};
  // 2000-count dots saturate the depth, yet clipped at full scale they stand far out of a dark
  // background: the firmware still sees its pattern.
  EXPECT_LT(camera.verdict(2000.0, 0.0).keep(), 1e-9);
  EXPECT_GT(camera.verdict(2000.0, 0.0).pattern_detect, 0.999);
  // Under a background at full scale nothing is left between the dots and the light.
  EXPECT_LT(camera.verdict(300.0, 1023.0).pattern_detect, 0.01);
  // A faint dot in the dark is lost to noise for the depth and the firmware alike.
  EXPECT_NEAR(camera.verdict(3.0, 0.0).pattern_detect, camera.verdict(3.0, 0.0).detect, 1e-12);
}

// Lambert's form factor from a point at height c above a corner of an a x b rectangle parallel to
// the receiver (Howell's catalogue, configuration A-3, derived independently of the code).
double cornerFormFactor(double a, double b, double c) {
  const double x = a / c, y = b / c;
  return (x / std::sqrt(1.0 + x * x) * std::atan(y / std::sqrt(1.0 + x * x)) +
          y / std::sqrt(1.0 + y * y) * std::atan(x / std::sqrt(1.0 + y * y))) /
         (2.0 * std::numbers::pi);
}

TEST(IndirectLight, IrradianceVectorGivesLambertsFormFactor) {
  LambertianPatch floor;
  floor.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  floor.reflectance = 0.5;
  floor.cos_sun = 0.8;
  // A receiver facing down 0.7 m above the patch's corner.
  const Eigen::Vector3d vector = patchIrradianceVector({floor}, {0, 0, 0.7});
  const double expected = 0.5 * 0.8 * cornerFormFactor(2.0, 1.0, 0.7);
  EXPECT_NEAR(Eigen::Vector3d(0, 0, -1).dot(vector), expected, 1e-9);
  // Above the centre: four corner rectangles of 1 x 0.5.
  const Eigen::Vector3d centre = patchIrradianceVector({floor}, {1, 0.5, 0.7});
  EXPECT_NEAR(-centre.z(), 0.4 * 4.0 * cornerFormFactor(1.0, 0.5, 0.7), 1e-9);
  // Below the floor it gives nothing.
  EXPECT_EQ(patchIrradianceVector({floor}, {1, 0.5, -0.3}).norm(), 0.0);
}

}  // namespace
}  // namespace corridor::sensors
