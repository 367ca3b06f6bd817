#include "sim/render/bitmap_font.h"

#include <gtest/gtest.h>

namespace corridor::sim::render {
namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};

int countColour(const RgbImage& image, Rgb colour) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) n += image.pixel(x, y) == colour ? 1 : 0;
  }
  return n;
}

TEST(BitmapFont, MeasuresTextInPixels) {
  EXPECT_EQ(textWidth(""), 0);
  EXPECT_EQ(textWidth("A"), kGlyphWidth);
  EXPECT_EQ(textWidth("AB"), 2 * kGlyphAdvance - 1);
  EXPECT_EQ(textWidth("AB\nC", 2), (2 * kGlyphAdvance - 1) * 2);
  EXPECT_EQ(textHeight("A"), kGlyphHeight);
  EXPECT_EQ(textHeight("A\nB", 3), (kLineAdvance + kGlyphHeight) * 3);
}

TEST(BitmapFont, DrawsTheLetterLShape) {
  RgbImage image(8, 10);
  drawText(image, 1, 1, "L", kWhite);
  // 'L' is the left column and the bottom row of the 5x7 cell.
  for (int row = 0; row < 7; ++row) EXPECT_EQ(image.pixel(1, 1 + row), kWhite) << row;
  for (int col = 0; col < 5; ++col) EXPECT_EQ(image.pixel(1 + col, 7), kWhite) << col;
  EXPECT_EQ(image.pixel(3, 3), kBlack);
  EXPECT_EQ(countColour(image, kWhite), 7 + 4);
}

TEST(BitmapFont, ScaleMakesBlocksAndSpaceDrawsNothing) {
  RgbImage small(20, 20);
  RgbImage big(40, 40);
  drawText(small, 0, 0, "7", kWhite, 1);
  drawText(big, 0, 0, "7", kWhite, 3);
  EXPECT_EQ(countColour(big, kWhite), 9 * countColour(small, kWhite));
  RgbImage blank(20, 20);
  drawText(blank, 0, 0, "   ", kWhite);
  EXPECT_EQ(countColour(blank, kWhite), 0);
}

TEST(BitmapFont, EveryPrintableCharacterButSpaceHasInk) {
  for (char c = '!'; c <= '~'; ++c) {
    RgbImage image(6, 8);
    drawText(image, 0, 0, std::string(1, c), kWhite);
    EXPECT_GT(countColour(image, kWhite), 0) << c;
  }
}

TEST(BitmapFont, UnknownCharactersDrawAsQuestionMarks) {
  RgbImage unknown(6, 8);
  RgbImage question(6, 8);
  drawText(unknown, 0, 0, "\x7f", kWhite);
  drawText(question, 0, 0, "?", kWhite);
  EXPECT_EQ(unknown.data(), question.data());
}

TEST(BitmapFont, LabelFillsItsBackground) {
  RgbImage image(30, 20);
  const Rgb grey{128, 128, 128};
  drawLabel(image, 5, 5, "Hi", kWhite, grey, 1, 2);
  EXPECT_EQ(image.pixel(3, 3), grey);
  EXPECT_EQ(image.pixel(5 + textWidth("Hi") + 1, 5 + kGlyphHeight + 1), grey);
  EXPECT_EQ(image.pixel(2, 2), kBlack);
  EXPECT_GT(countColour(image, kWhite), 0);
}

}  // namespace
}  // namespace corridor::sim::render
