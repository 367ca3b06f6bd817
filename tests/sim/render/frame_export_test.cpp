// The frame panel and the files `corridor-sim frames` writes, from one short real trial.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sim/experiment/trial.h"
#include "sim/io/depth_export.h"
#include "sim/io/navigator_record_json.h"
#include "sim/render/frame_panel.h"
#include "sim/render/trial_views.h"
#include "sim/spec/scenario_spec.h"

namespace corridor::sim::render {
namespace {

const std::string kSource = CORRIDOR_SOURCE_DIR;

class FrameExport : public ::testing::Test {
 protected:
  // One trial for the suite: half a second, about 15 frames, is enough to see both walls.
  static void SetUpTestSuite() {
    spec::ScenarioSpec scenario = spec::loadScenarioSpec(kSource + "/scenarios/paper_trial.yaml");
    trial_ = new experiment::Trial(scenario, scenario.seed);
    trial_->runUntil(0.5);
  }
  static void TearDownTestSuite() {
    delete trial_;
    trial_ = nullptr;
  }
  static experiment::Trial* trial_;
};

experiment::Trial* FrameExport::trial_ = nullptr;

int count(const RgbImage& image, Rgb colour, int u0, int u1) {
  int n = 0;
  for (int v = 0; v < image.height(); ++v) {
    for (int u = u0; u < u1; ++u) n += image.pixel(u, v) == colour ? 1 : 0;
  }
  return n;
}

// Reads a 16-bit grey PNG's raw samples with libpng, independently of sim::readDepthPng.
std::vector<int> readGrey16(const std::string& path, int& width, int& height) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return {};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<int> values;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(file);
    return {};
  }
  png_init_io(png, file);
  png_read_info(png, info);
  width = static_cast<int>(png_get_image_width(png, info));
  height = static_cast<int>(png_get_image_height(png, info));
  if (png_get_bit_depth(png, info) == 16 && png_get_color_type(png, info) == PNG_COLOR_TYPE_GRAY) {
    std::vector<png_byte> row(png_get_rowbytes(png, info));
    for (int v = 0; v < height; ++v) {
      png_read_row(png, row.data(), nullptr);
      for (int u = 0; u < width; ++u) values.push_back(row[2 * u] << 8 | row[2 * u + 1]);
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  return values;
}

TEST_F(FrameExport, PanelHasTheAskedSizeAndShowsTheSkirtingPointsInRed) {
  const nav::PerceptionResult& perception = trial_->navigator()->perception().result();
  ASSERT_TRUE(perception.left.found || perception.right.found)
      << "the scenario's first half second should see a wall";
  GlCanvas canvas;
  FramePanelOptions options;
  options.width_px = 480;
  options.height_px = 220;
  const RgbImage panel = trialFramePanel(canvas, *trial_, options);
  ASSERT_EQ(panel.width(), 480);
  ASSERT_EQ(panel.height(), 220);
  EXPECT_GT(count(panel, kSkirtingPointColour, 0, 240), 20);
}

TEST_F(FrameExport, PanelRejectsAFrameWhoseSizeDoesNotMatch) {
  nav::DepthFrame broken = trial_->lastFrame();
  broken.depth_m.pop_back();
  const nav::Navigator& navigator = *trial_->navigator();
  GlCanvas canvas;
  EXPECT_THROW(
      (void)renderFramePanel(
          canvas,
          {broken, navigator.perception().result(), trial_->navigation(), navigator.params()}, {}),
      std::invalid_argument);
}

TEST_F(FrameExport, DepthPngReadsBackAsTheFramesMillimetres) {
  const nav::DepthFrame& frame = trial_->lastFrame();
  // Unique per process: other checkouts on the machine may run these tests at the same time.
  const std::string path = (std::filesystem::path(::testing::TempDir()) /
                            ("corridor_frame_depth_" + std::to_string(::getpid()) + ".png"))
                               .string();
  io::writeDepthPng(frame, path);
  int width = 0;
  int height = 0;
  const std::vector<int> mm = readGrey16(path, width, height);
  std::filesystem::remove(path);
  ASSERT_EQ(width, frame.intrinsics.width);
  ASSERT_EQ(height, frame.intrinsics.height);
  ASSERT_EQ(mm.size(), frame.depth_m.size());
  int valid = 0;
  for (std::size_t i = 0; i < mm.size(); ++i) {
    const float d = frame.depth_m[i];
    if (std::isfinite(d)) {
      ++valid;
      ASSERT_EQ(mm[i], static_cast<int>(std::lround(d * 1000.0))) << "pixel " << i;
    } else {
      ASSERT_EQ(mm[i], 0) << "pixel " << i;
    }
  }
  EXPECT_GT(valid, static_cast<int>(mm.size() / 2));
}

TEST_F(FrameExport, NavJsonParsesAndMatchesTheNavigatorsRecord) {
  const nav::NavigatorOutput& out = trial_->navigation();
  const nav::PerceptionResult& perception = trial_->navigator()->perception().result();
  const nlohmann::json j = nlohmann::json::parse(io::navigatorRecordJson(out, perception));
  EXPECT_DOUBLE_EQ(j.at("stamp_s").get<double>(), out.stamp_s);
  EXPECT_EQ(j.at("status").get<std::string>(), std::string(nav::name(out.status)));
  EXPECT_EQ(j.at("floor").at("found").get<bool>(), perception.floor.found);
  EXPECT_DOUBLE_EQ(j.at("floor").at("height_m").get<double>(), perception.height_m);
  EXPECT_DOUBLE_EQ(j.at("floor").at("pitch_down_rad").get<double>(), perception.pitch_down_rad);
  for (const auto& [side, line] : {std::pair{"left", &out.left}, std::pair{"right", &out.right}}) {
    const auto& l = j.at("lines").at(side);
    EXPECT_EQ(l.at("found").get<bool>(), line->found) << side;
    EXPECT_DOUBLE_EQ(l.at("offset_m").get<double>(), line->offset_m) << side;
    EXPECT_DOUBLE_EQ(l.at("direction_rad").get<double>(), line->direction_rad) << side;
  }
  const auto& goal = j.at("follow_wall").at("goal_base_m");
  EXPECT_DOUBLE_EQ(goal.at(0).get<double>(), out.follow_wall.goal_base.x());
  EXPECT_DOUBLE_EQ(goal.at(1).get<double>(), out.follow_wall.goal_base.y());
  EXPECT_EQ(j.at("nd").at("situation").get<std::string>(), std::string(out.situationName()));
  EXPECT_DOUBLE_EQ(j.at("nd").at("theta_v_rad").get<double>(), out.nd.theta_v_rad);
  EXPECT_DOUBLE_EQ(j.at("command").at("v_mps").get<double>(), out.command.linear_mps);
  EXPECT_DOUBLE_EQ(j.at("command").at("w_radps").get<double>(), out.command.angular_radps);
  // ND's whole diagram: per-sector distances, the regions with their discontinuities, the choice.
  const auto& nd = j.at("nd");
  const auto& sectors = nd.at("sectors");
  ASSERT_EQ(sectors.at("distance_m").size(), out.nd.distance_m.size());
  for (std::size_t i = 0; i < out.nd.distance_m.size(); ++i) {
    EXPECT_DOUBLE_EQ(sectors.at("distance_m").at(i).get<double>(), out.nd.distance_m[i]) << i;
    EXPECT_DOUBLE_EQ(sectors.at("clearance_m").at(i).get<double>(), out.nd.clearance_m[i]) << i;
  }
  ASSERT_EQ(nd.at("regions").size(), out.nd.regions.size());
  for (std::size_t k = 0; k < out.nd.regions.size(); ++k) {
    const auto& region = nd.at("regions").at(k);
    EXPECT_EQ(region.at("first_sector").get<int>(), out.nd.regions[k].first);
    EXPECT_EQ(region.at("last_sector").get<int>(), out.nd.regions[k].last);
    EXPECT_EQ(region.at("right_discontinuity_rising").get<bool>(), out.nd.regions[k].first_rising);
  }
  EXPECT_EQ(nd.at("chosen_region").get<int>(), out.nd.chosen_region);
  EXPECT_EQ(nd.at("target").get<std::string>(), std::string(nav::name(out.nd.target)));
  EXPECT_EQ(j.at("frame").get<std::string>(), "base");
}

TEST_F(FrameExport, PanelDrawsTheBordersOfNdsRegions) {
  // The trial's frame with ND's regions replaced by one of 20 sectors ahead-left, then by none.
  nav::NavigatorOutput out = trial_->navigation();
  const nav::NavigatorParams& params = trial_->navigator()->params();
  const nav::PerceptionResult& perception = trial_->navigator()->perception().result();
  GlCanvas canvas;
  const auto bordersDrawn = [&](const std::vector<nav::NdRegion>& regions) {
    out.nd.regions = regions;
    out.nd.chosen_region = -1;
    const RgbImage panel = renderFramePanel(canvas, {trial_->lastFrame(), perception, out, params},
                                            FramePanelOptions{});
    return count(panel, kRegionBorderColour, panel.width() / 2, panel.width());
  };
  nav::NdRegion ahead;
  ahead.first = 90;
  ahead.last = 109;
  ahead.width = 20;
  EXPECT_GT(bordersDrawn({ahead}), 50);
  EXPECT_EQ(bordersDrawn({}), 0);
}

TEST(NavigatorRecordJson, WritesNonFiniteNumbersAsStrings) {
  nav::NavigatorOutput out;
  out.command.linear_mps = std::nan("");
  nav::PerceptionResult perception;
  perception.height_m = -INFINITY;
  const nlohmann::json j = nlohmann::json::parse(io::navigatorRecordJson(out, perception));
  EXPECT_EQ(j.at("command").at("v_mps").get<std::string>(), "nan");
  EXPECT_EQ(j.at("floor").at("height_m").get<std::string>(), "-inf");
}

}  // namespace
}  // namespace corridor::sim::render
