// The sweep plot: which conditions become points, where they land, and what is drawn there.
#include "sim/render/sweep_plot.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/experiment/proportion_statistics.h"

namespace corridor::sim::render {
namespace {

constexpr Rgb kRate{205, 75, 25};
constexpr Rgb kInterval{40, 110, 180};
constexpr Rgb kWhite{255, 255, 255};

SweepPoint point(double x, int successes, int trials) {
  const experiment::ConfidenceInterval ci = experiment::wilsonInterval(successes, trials);
  return {x, static_cast<double>(successes) / trials, ci.low, ci.high, successes, trials};
}

TEST(SweepPlot, PointsAreTheSweptConditionsWithTrialsInSweepOrder) {
  std::vector<experiment::ConditionSummary> s(4);
  s[0].name = "high";
  s[0].sweep_value = 40.0;
  s[0].trials = 10;
  s[0].successes = 2;
  s[0].rate = 0.2;
  s[1].name = "none_run";  // a shard owning none of this condition's trials
  s[1].sweep_value = 10.0;
  s[2].name = "low";
  s[2].sweep_value = 0.0;
  s[2].trials = 10;
  s[2].successes = 9;
  s[2].rate = 0.9;
  s[3].name = "unswept";
  s[3].trials = 5;
  const auto points = sweepPoints(s);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_DOUBLE_EQ(points[0].x, 0.0);
  EXPECT_EQ(points[0].successes, 9);
  EXPECT_DOUBLE_EQ(points[1].x, 40.0);
  EXPECT_DOUBLE_EQ(points[1].rate, 0.2);
}

TEST(SweepPlot, FrameSpansEveryPointWithAMarginOnNiceTicks) {
  const std::vector<SweepPoint> points = {point(0.0, 9, 10), point(25.0, 3, 10),
                                          point(40.0, 0, 10)};
  const SweepPlotFrame f = sweepPlotFrame(points, 960, 600);
  EXPECT_LT(f.x_min, 0.0);
  EXPECT_GT(f.x_max, 40.0);
  EXPECT_DOUBLE_EQ(f.x_tick, 5.0);  // 44.8 / 6 = 7.5, rounded to a 1-2-5 step
  EXPECT_DOUBLE_EQ(f.px(f.x_min), f.left);
  EXPECT_DOUBLE_EQ(f.px(f.x_max), f.right);
  EXPECT_DOUBLE_EQ(f.py(0.0), f.bottom);
  EXPECT_DOUBLE_EQ(f.py(1.0), f.top);
  // A single point still gets an axis around it.
  const SweepPlotFrame one = sweepPlotFrame({point(0.75, 5, 10)}, 960, 600);
  EXPECT_LT(one.x_min, 0.75);
  EXPECT_GT(one.x_max, 0.75);
}

TEST(SweepPlot, DrawsEachRateAsADotAndItsWilsonIntervalAsABar) {
  const std::vector<SweepPoint> points = {point(0.0, 10, 10), point(20.0, 5, 10),
                                          point(40.0, 1, 10)};
  const RgbImage image = drawSweepPlot(points, "title", "x axis", 960, 600);
  const SweepPlotFrame f = sweepPlotFrame(points, 960, 600);
  ASSERT_EQ(image.width(), 960);
  ASSERT_EQ(image.height(), 600);
  for (const auto& p : points) {
    const int x = static_cast<int>(std::lround(f.px(p.x)));
    EXPECT_EQ(image.pixel(x, static_cast<int>(std::lround(f.py(p.rate)))), kRate) << p.x;
    // Inside the interval, away from the dot: the bar. Well beyond its ends: no bar.
    const double mid_low = 0.5 * (f.py(p.low) + f.py(p.rate));
    if (f.py(p.low) - f.py(p.rate) > 20.0) {
      EXPECT_EQ(image.pixel(x, static_cast<int>(std::lround(mid_low))), kInterval) << p.x;
    }
    const int above = static_cast<int>(std::lround(f.py(p.high))) - 8;
    if (above > f.top + 2) {
      EXPECT_NE(image.pixel(x, above), kInterval) << p.x;
    }
    const int below = static_cast<int>(std::lround(f.py(p.low))) + 8;
    if (below < f.bottom - 2) {
      EXPECT_NE(image.pixel(x, below), kInterval) << p.x;
    }
  }
  // The 5/10 point's interval is about [0.24, 0.76]: bar at 0.3 and 0.7, none at 0.1 or 0.9.
  const int x20 = static_cast<int>(std::lround(f.px(20.0)));
  EXPECT_EQ(image.pixel(x20, static_cast<int>(std::lround(f.py(0.3)))), kInterval);
  EXPECT_EQ(image.pixel(x20, static_cast<int>(std::lround(f.py(0.7)))), kInterval);
  EXPECT_NE(image.pixel(x20, static_cast<int>(std::lround(f.py(0.1)))), kInterval);
  EXPECT_NE(image.pixel(x20, static_cast<int>(std::lround(f.py(0.9)))), kInterval);
  // Axes: the frame's bottom edge is ink; outside the frame the background stays white.
  EXPECT_NE(image.pixel((f.left + f.right) / 2, f.bottom), kWhite);
  EXPECT_EQ(image.pixel(image.width() - 5, image.height() / 2), kWhite);
  // Title ink somewhere in the top rows.
  bool title_ink = false;
  for (int y = 0; y < 40 && !title_ink; ++y) {
    for (int x = 0; x < image.width() && !title_ink; ++x) title_ink = image.pixel(x, y) != kWhite;
  }
  EXPECT_TRUE(title_ink);
}

// Eleven points one unit apart with rates that crowd their labels together (the sun sweep's
// 10/10 at 0 and 2.5 W/m^2 once drew over each other).
std::vector<SweepPoint> crowdedPoints() {
  std::vector<SweepPoint> points;
  const int successes[] = {10, 10, 9, 10, 8, 9, 3, 2, 3, 1, 0};
  for (int k = 0; k <= 10; ++k) points.push_back(point(k, successes[k], 10));
  return points;
}

// The sun sweep's own crowd: four points within a few pixels of each other (0, 0.001, 0.003 and
// 0.01 on an axis to 0.8), so that their labels compete for the same places.
std::vector<SweepPoint> clusteredPoints() {
  std::vector<SweepPoint> points;
  for (const double x : {0.0, 0.001, 0.003, 0.01}) points.push_back(point(x, 10, 10));
  points.push_back(point(0.03, 9, 10));
  points.push_back(point(0.1, 9, 10));
  points.push_back(point(0.8, 10, 10));
  return points;
}

class SweepLabels : public ::testing::TestWithParam<std::vector<SweepPoint> (*)()> {};

TEST_P(SweepLabels, NoTwoCountLabelsShareAPixel) {
  const std::vector<SweepPoint> points = GetParam()();
  const SweepPlotFrame f = sweepPlotFrame(points, 960, 600);
  const std::vector<LabelBox> labels = sweepLabelBoxes(points, f);
  ASSERT_EQ(labels.size(), points.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    EXPECT_GE(labels[i].left, f.left) << i;
    EXPECT_LE(labels[i].right, f.right) << i;
    EXPECT_GE(labels[i].top, f.top) << i;
    EXPECT_LE(labels[i].bottom, f.bottom) << i;
    for (std::size_t j = i + 1; j < labels.size(); ++j) {
      EXPECT_FALSE(labels[i].intersects(labels[j])) << i << " and " << j;
    }
    // Beside its own dot: within a few label heights of it.
    const double dot_y = f.py(points[i].rate);
    EXPECT_LT(std::min(std::abs(labels[i].top - dot_y), std::abs(labels[i].bottom - dot_y)), 120.0);
  }
}

INSTANTIATE_TEST_SUITE_P(OneUnitApartAndClustered, SweepLabels,
                         ::testing::Values(&crowdedPoints, &clusteredPoints));

TEST(SweepPlot, LabelBoxesKnowWhenTheyMeet) {
  const LabelBox a{0, 0, 10, 10};
  EXPECT_TRUE(a.intersects({5, 5, 15, 15}));
  EXPECT_FALSE(a.intersects({10, 0, 20, 10}));      // touching edges share no area
  EXPECT_TRUE(a.intersects({12, 0, 20, 10}, 3.0));  // but not the margin
  EXPECT_FALSE(a.intersects({0, 11, 10, 20}));
}

TEST(SweepPlot, IsWrittenAsPngSvgAndPdfThatTheirToolsRead) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("corridor_sweep_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string stem = (dir / "sweep").string();
  const PlotFiles files =
      writeSweepPlot(crowdedPoints(), "sun sweep: success rate", "sun irradiance, W/m\u00b2", stem);
  EXPECT_EQ(files.written, (std::vector<std::string>{stem + ".png", stem + ".svg", stem + ".pdf"}));
  EXPECT_TRUE(files.failures.empty());
  // Equal plots are equal bytes: the PDF's creation date is fixed. (An SVG names its group after
  // Cairo's count of surfaces in the process, equal for equal runs but not within one.)
  const PlotFiles again = writeSweepPlot(crowdedPoints(), "sun sweep: success rate",
                                         "sun irradiance, W/m\u00b2", stem + "_again");
  for (const char* extension : {".png", ".pdf"}) {
    std::ifstream first(stem + extension, std::ios::binary),
        second(stem + "_again" + extension, std::ios::binary);
    const std::string a((std::istreambuf_iterator<char>(first)), std::istreambuf_iterator<char>());
    const std::string b((std::istreambuf_iterator<char>(second)), std::istreambuf_iterator<char>());
    EXPECT_EQ(a, b) << extension;
  }
  const std::string quiet = " > /dev/null 2>&1";
  EXPECT_EQ(std::system(("xmllint --noout " + stem + ".svg" + quiet).c_str()), 0);
  EXPECT_EQ(std::system(("pdfinfo " + stem + ".pdf" + quiet).c_str()), 0);
  // The PDF embeds its font and is one page of 960 x 600 pt.
  EXPECT_EQ(std::system(("pdffonts " + stem + ".pdf | grep -q DejaVuSans").c_str()), 0);
  EXPECT_EQ(std::system(("pdfinfo " + stem + ".pdf | grep -q '960 x 600 pts'").c_str()), 0);
  // The PNG's words are anti-aliased: many grey levels, not a bitmap font's two.
  const RgbImage png = readRgbPng(stem + ".png");
  std::set<int> greys;
  for (int y = 0; y < 60; ++y) {  // the title and the legend
    for (int x = 0; x < png.width(); ++x) {
      const Rgb p = png.pixel(x, y);
      if (p.r == p.g && p.g == p.b && p.r > 40 && p.r < 215) greys.insert(p.r);
    }
  }
  EXPECT_GE(greys.size(), 20u);
  for (const char* extension : {".png", ".svg", ".pdf"}) {
    EXPECT_FALSE(std::filesystem::exists(stem + extension + ".partial")) << extension;
  }
  std::filesystem::remove_all(dir);
}

TEST(SweepPlot, RefusesNoPointsNonFiniteValuesAndTinyImages) {
  EXPECT_THROW((void)drawSweepPlot({}, "t", "x"), std::invalid_argument);
  SweepPoint bad = point(1.0, 1, 2);
  bad.x = std::nan("");
  EXPECT_THROW((void)drawSweepPlot({bad}, "t", "x"), std::invalid_argument);
  EXPECT_THROW((void)drawSweepPlot({point(1.0, 1, 2)}, "t", "x", 100, 100), std::invalid_argument);
}

}  // namespace
}  // namespace corridor::sim::render
