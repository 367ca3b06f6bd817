// Projector shadows along image rows: both codes mark what the definition marks, byte for byte.
#include "sensors/projector_shadows.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace corridor::sensors {
namespace {

constexpr float kFb = 571.26f * 0.075f;

// The definition, pixel by pixel: sweeping away from the projector, a point is in shadow when a
// point already passed has a projector column beyond its own by more than the tolerance.
std::vector<std::uint8_t> bruteForce(const std::vector<float>& z, int width, int rows,
                                     bool projector_right) {
  std::vector<std::uint8_t> shadowed(z.size(), 0);
  for (int r = 0; r < rows; ++r) {
    for (int u = 0; u < width; ++u) {
      const float c = static_cast<float>(u) - kFb / z[r * width + u];
      for (int k = 0; k < width; ++k) {
        const bool passed = projector_right ? k > u : k < u;
        if (!passed) continue;
        const float other = static_cast<float>(k) - kFb / z[r * width + k];
        if (projector_right ? c > other + 1e-3f : c < other - 1e-3f) shadowed[r * width + u] = 1;
      }
    }
  }
  return shadowed;
}

// Rows of a wall behind boxes: runs of far and near depth, some pixels without a point, and
// steps that leave a projector column within a hair of the tolerance.
std::vector<float> depthRows(int width, int rows, std::mt19937& random) {
  std::uniform_real_distribution<float> far(2.5f, 4.0f), near(0.6f, 1.5f), unit(0.0f, 1.0f);
  std::vector<float> z(static_cast<std::size_t>(width) * rows);
  for (int r = 0; r < rows; ++r) {
    float depth = far(random);
    for (int u = 0; u < width; ++u) {
      const float roll = unit(random);
      if (roll < 0.08f)
        depth = near(random);
      else if (roll < 0.16f)
        depth = far(random);
      else if (roll < 0.2f)
        depth *= 1.0f + 1e-4f;  // a gentle slope
      const bool missing = unit(random) < 0.05f;
      z[static_cast<std::size_t>(r) * width + u] =
          missing ? std::numeric_limits<float>::quiet_NaN() : depth;
    }
  }
  return z;
}

TEST(ProjectorShadows, BothCodesMarkWhatTheDefinitionMarks) {
  std::mt19937 random(11);
  // Widths with and without whole 8-pixel blocks, rows with and without whole groups of eight.
  for (const int width : {64, 40, 37}) {
    for (const int rows : {8, 16, 13, 3}) {
      for (const bool projector_right : {true, false}) {
        SCOPED_TRACE(::testing::Message()
                     << width << " x " << rows << " right " << projector_right);
        const std::vector<float> z = depthRows(width, rows, random);
        const std::vector<std::uint8_t> expected = bruteForce(z, width, rows, projector_right);
        std::vector<float> column;
        std::vector<std::uint8_t> best(z.size(), 7), baseline(z.size(), 7);
        markProjectorShadowRows(z.data(), width, rows, kFb, projector_right, column, best.data());
        markProjectorShadowRows(z.data(), width, rows, kFb, projector_right, column,
                                baseline.data(), ShadowCode::kBaseline);
        EXPECT_EQ(expected, best);
        EXPECT_EQ(expected, baseline);
        int marked = 0;
        for (const std::uint8_t s : expected) marked += s;
        EXPECT_GT(marked, 0);
      }
    }
  }
}

TEST(ProjectorShadows, FullRowsOfAFrameMatchTheBaseline) {
  // VGA rows: the vector code's whole width, both projector sides.
  std::mt19937 random(12);
  constexpr int kWidth = 640, kRows = 24;
  for (const bool projector_right : {true, false}) {
    const std::vector<float> z = depthRows(kWidth, kRows, random);
    std::vector<float> column;
    std::vector<std::uint8_t> best(z.size(), 7), baseline(z.size(), 7);
    markProjectorShadowRows(z.data(), kWidth, kRows, kFb, projector_right, column, best.data());
    markProjectorShadowRows(z.data(), kWidth, kRows, kFb, projector_right, column, baseline.data(),
                            ShadowCode::kBaseline);
    EXPECT_EQ(baseline, best);
  }
}

}  // namespace
}  // namespace corridor::sensors
