#include "sim/render/top_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/render/palette.h"
#include "sim/spec/world_spec.h"

namespace corridor::sim::render {
namespace {

// A 10 m x 2 m corridor (the walls run 4.5 m past the exit line), one window on the left wall,
// one box right of the centre line.
const char* const kWorld = R"(name: small
corridor: {length_m: 10.0, width_m: 2.0, wall_height_m: 2.5, wall_thickness_m: 0.12}
skirting: {height_m: 0.1, thickness_m: 0.015}
entrance_x_m: 0.5
exit_x_m: 5.5
windows:
  - {name: w, wall: left, center_x_m: 2.0, width_m: 1.0, sill_height_m: 0.9, height_m: 1.2}
boxes:
  - {name: box, size_m: [0.6, 0.6, 0.5], position_m: [4.0, -0.4]}
)";

constexpr int kWidth = 360;
constexpr int kHeight = 140;

class TopViewTest : public ::testing::Test {
 protected:
  TopViewTest() : world_(spec::parseWorldSpec(kWorld, "small.yaml")) {}

  [[nodiscard]] Rgb at(const RgbImage& image, double x_m, double y_m) const {
    const TopViewFraming f = TopViewFraming::fit(world_, image.width(), image.height());
    const Eigen::Vector2d p = f.toPixel(x_m, y_m);
    return image.pixel(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
  }

  [[nodiscard]] TopViewOptions plain() const {
    TopViewOptions o;
    o.width_px = kWidth;
    o.height_px = kHeight;
    return o;
  }

  GlCanvas canvas_;
  spec::WorldSpec world_;
};

TEST_F(TopViewTest, DrawsTheWorldInItsColoursAtTheAskedSize) {
  const RgbImage image = renderTopView(canvas_, sceneOfWorld(world_, {}), {}, plain());
  ASSERT_EQ(image.width(), kWidth);
  ASSERT_EQ(image.height(), kHeight);
  EXPECT_EQ(at(image, 4.0, -0.4), palette::kBox);    // the box's centre
  EXPECT_EQ(at(image, 4.2, -0.2), palette::kBox);    // inside its footprint
  EXPECT_EQ(at(image, 3.0, -0.4), palette::kFloor);  // beside it
  EXPECT_EQ(at(image, 1.5, 0.3), palette::kFloor);
  EXPECT_EQ(at(image, 4.0, -1.06), palette::kWall);      // the right wall's middle
  EXPECT_EQ(at(image, 2.0, 1.06), palette::kWindow);     // the window, marked on the left wall
  EXPECT_EQ(at(image, 4.0, 1.06), palette::kWall);       // the same wall away from it
  EXPECT_EQ(at(image, 3.0, 1.5), palette::kBackground);  // outside the building
  EXPECT_EQ(at(image, 0.5, 0.0), palette::kEntrance);
  EXPECT_EQ(at(image, 5.5, 0.0), palette::kExit);
}

TEST_F(TopViewTest, SkirtingShowsAlongTheWallFace) {
  const RgbImage image = renderTopView(canvas_, sceneOfWorld(world_, {}), {}, plain());
  // The board is 15 mm thick, under a pixel here: it is outlined at least 2 px wide.
  const TopViewFraming f = TopViewFraming::fit(world_, kWidth, kHeight);
  const Eigen::Vector2d p = f.toPixel(4.0, -1.0 + 0.0075);
  int found = 0;
  for (int dv = -1; dv <= 1; ++dv) {
    found +=
        image.pixel(static_cast<int>(p.x()), static_cast<int>(p.y()) + dv) == palette::kSkirting
            ? 1
            : 0;
  }
  EXPECT_GE(found, 1);
}

TEST_F(TopViewTest, TrajectoryIsDrawnInItsColourAlongItsPath) {
  TrajectoryOverlay path;
  path.colour = {10, 200, 250};
  for (int i = 0; i <= 30; ++i) path.samples.push_back({0.1 * i, 1.0 + 0.1 * i, 0.5, 0.0});
  TopViewOptions options = plain();
  options.footprint_period_s = 0.0;
  const RgbImage image = renderTopView(canvas_, sceneOfWorld(world_, {}), {path}, options);
  for (const double x : {1.2, 2.0, 2.5, 3.3, 3.9}) {
    EXPECT_EQ(at(image, x, 0.5), path.colour) << x;
  }
  EXPECT_EQ(at(image, 2.0, 0.0), palette::kFloor);  // away from it
  EXPECT_EQ(at(image, 4.6, 0.5), palette::kFloor);  // past its end
}

TEST_F(TopViewTest, FailedTrialEndsInACross) {
  TrajectoryOverlay path;
  path.colour = palette::kCollision;
  path.mark_end = true;
  path.samples = {{0.0, 1.0, 0.0, 0.0}, {1.0, 2.5, 0.0, 0.0}};
  const RgbImage image = renderTopView(canvas_, sceneOfWorld(world_, {}), {path}, plain());
  EXPECT_EQ(at(image, 2.5, 0.0), palette::kFailureMark);
}

TEST_F(TopViewTest, AFailuresCaptionIsWrittenBesideItsCross) {
  TrajectoryOverlay path;
  path.colour = palette::kCollision;
  path.mark_end = true;
  path.samples = {{0.0, 1.0, 0.0, 0.0}, {1.0, 2.5, 0.0, 0.0}};
  TopViewOptions options = plain();
  options.footprint_period_s = 0.0;
  const RgbImage bare = renderTopView(canvas_, sceneOfWorld(world_, {}), {path}, options);
  path.caption = "obstacle_unseen";
  const RgbImage captioned = renderTopView(canvas_, sceneOfWorld(world_, {}), {path}, options);
  // Text pixels up and to the right of the cross, in a label box; none elsewhere changed.
  const TopViewFraming f = TopViewFraming::fit(world_, kWidth, kHeight);
  const Eigen::Vector2d cross = f.toPixel(2.5, 0.0);
  int text = 0;
  int elsewhere = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (captioned.pixel(x, y) == bare.pixel(x, y)) continue;
      if (x <= cross.x() || y >= cross.y()) ++elsewhere;
      // Glyph pixels, anti-aliased: neither the picture nor the label's background.
      if (captioned.pixel(x, y) != palette::kTextBackground) ++text;
    }
  }
  EXPECT_GT(text, 20);
  EXPECT_EQ(elsewhere, 0);
  // overlayOf captions a failed record with its cause, a success with nothing.
  experiment::TrialRecord r;
  r.outcome = experiment::TrialOutcome::kCollision;
  r.cause = experiment::FailureCause::kObstacleUnseen;
  EXPECT_EQ(overlayOf(r).caption, "obstacle_unseen");
  r.outcome = experiment::TrialOutcome::kSuccess;
  r.cause = experiment::FailureCause::kNone;
  EXPECT_EQ(overlayOf(r).caption, "");
}

TEST_F(TopViewTest, SunlitPatchLiesWhereTheRaysThroughTheWindowMeetTheFloor) {
  sensors::Lighting sun;
  sun.sun = true;
  sun.sun_azimuth_rad = std::numbers::pi / 2.0;  // straight across, towards the window side
  sun.sun_elevation_rad = std::numbers::pi / 4.0;
  // At 45 deg the opening (z 0.9..2.1 on the outer face, y = 1.12) lands at y = 1.12 - z:
  // from 0.22 down to -0.98, within the window's x range 1.5..2.5.
  const auto patches = sunlitFloorPatches(world_, sun);
  ASSERT_EQ(patches.size(), 1u);
  const RgbImage image = renderTopView(canvas_, sceneOfWorld(world_, sun), {}, plain());
  EXPECT_EQ(at(image, 2.0, -0.4), palette::kSunlit);
  EXPECT_EQ(at(image, 1.6, 0.1), palette::kSunlit);
  EXPECT_EQ(at(image, 2.0, 0.5), palette::kFloor);   // nearer the wall than the patch
  EXPECT_EQ(at(image, 3.0, -0.4), palette::kFloor);  // beside the window
  // A sun on the other side shines on no window.
  sun.sun_azimuth_rad = -std::numbers::pi / 2.0;
  EXPECT_TRUE(sunlitFloorPatches(world_, sun).empty());
}

TEST_F(TopViewTest, RejectsBadOptions) {
  TopViewOptions options = plain();
  options.width_px = 4;
  EXPECT_THROW((void)renderTopView(canvas_, sceneOfWorld(world_, {}), {}, options),
               std::invalid_argument);
  options = plain();
  options.footprint_period_s = -1.0;
  EXPECT_THROW(options.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace corridor::sim::render
