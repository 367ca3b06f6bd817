// The words on the pictures, set in DejaVu Sans by Cairo: metrics, anti-aliased ink where the
// glyphs are and nowhere else, UTF-8 and its refusals.
#include "sim/render/text.h"

#include <gtest/gtest.h>

#include <set>

namespace corridor::sim::render {
namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};

// The bounding box of the pixels that are not `paper`, and the red levels they hold.
struct Ink {
  int left = 1 << 20, top = 1 << 20, right = -1, bottom = -1;
  std::set<int> levels;
};

Ink inkOf(const RgbImage& image, Rgb paper) {
  Ink ink;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const Rgb p = image.pixel(x, y);
      if (p == paper) continue;
      ink.left = std::min(ink.left, x);
      ink.right = std::max(ink.right, x);
      ink.top = std::min(ink.top, y);
      ink.bottom = std::max(ink.bottom, y);
      ink.levels.insert(p.r);
    }
  }
  return ink;
}

TEST(Text, MeasuresTextInPixels) {
  EXPECT_EQ(textWidth(""), 0);
  EXPECT_GT(textWidth("AB"), textWidth("A"));
  EXPECT_EQ(textWidth("AB\nC"), textWidth("AB"));  // the widest line
  EXPECT_NEAR(textWidth("success rate", 3), 3 * textWidth("success rate"), 3);
  EXPECT_EQ(textHeight(""), 0);
  EXPECT_EQ(textHeight("A"), kGlyphHeight);
  EXPECT_EQ(textHeight("A\nB", 3), (kLineAdvance + kGlyphHeight) * 3);
}

TEST(Text, CapitalsStandOnTheBaselineWithinTheirMeasuredBox) {
  for (const int scale : {1, 2, 3}) {
    RgbImage image(200, 60, kWhite);
    drawText(image, 20, 10, "HEIGHT", kBlack, scale);
    const Ink ink = inkOf(image, kWhite);
    EXPECT_NEAR(ink.top, 10, 1) << scale;                     // the capitals' tops at y
    EXPECT_NEAR(ink.bottom, 10 + 7 * scale - 1, 1) << scale;  // their feet on the baseline
    EXPECT_GE(ink.left, 20) << scale;
    EXPECT_LE(ink.right, 20 + textWidth("HEIGHT", scale)) << scale;
  }
}

TEST(Text, GlyphsAreAntiAliasedInGreyLevels) {
  RgbImage image(300, 40, kWhite);
  drawText(image, 4, 10, "0.25 W/m2: 10/10", kBlack, 2);
  const Ink ink = inkOf(image, kWhite);
  ASSERT_FALSE(ink.levels.empty());
  EXPECT_LT(*ink.levels.begin(), 40);  // dark cores
  int greys = 0;
  for (const int level : ink.levels) greys += level > 40 && level < 215;
  EXPECT_GE(greys, 20);  // and the soft edges of a rasterised outline, not a bitmap's two levels
}

TEST(Text, SpacesDrawNothingAndNewLinesStartUnderTheFirst) {
  RgbImage blank(40, 20, kWhite);
  drawText(blank, 0, 0, "   ", kBlack);
  EXPECT_EQ(inkOf(blank, kWhite).right, -1);
  RgbImage two(60, 40, kWhite);
  drawText(two, 5, 5, "I\nI", kBlack);
  EXPECT_NEAR(inkOf(two, kWhite).bottom, 5 + kLineAdvance + 6, 1);
}

TEST(Text, UnicodeDrawsAndBrokenUtf8DrawsAsQuestionMarks) {
  RgbImage squared(30, 20, kWhite);
  drawText(squared, 2, 2, "\xc2\xb2", kBlack);  // U+00B2, as in W/m²
  EXPECT_GE(inkOf(squared, kWhite).right, 0);
  RgbImage broken(30, 20, kWhite);
  RgbImage question(30, 20, kWhite);
  drawText(broken, 2, 2, "\xff", kBlack);
  drawText(question, 2, 2, "?", kBlack);
  EXPECT_EQ(broken.data(), question.data());
}

TEST(Text, LabelFillsItsBackground) {
  RgbImage image(40, 24, kBlack);
  const Rgb grey{128, 128, 128};
  drawLabel(image, 5, 5, "Hi", kWhite, grey, 1, 2);
  EXPECT_EQ(image.pixel(3, 3), grey);
  EXPECT_EQ(image.pixel(5 + textWidth("Hi") + 1, 5 + kGlyphHeight + 1), grey);
  EXPECT_EQ(image.pixel(2, 2), kBlack);
}

}  // namespace
}  // namespace corridor::sim::render
