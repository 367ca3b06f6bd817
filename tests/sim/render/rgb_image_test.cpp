#include "sim/render/rgb_image.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace corridor::sim::render {
namespace {

constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kRed{255, 0, 0};
constexpr Rgb kBlue{0, 0, 255};

// Unique per process: other checkouts on the machine may run these tests at the same time.
std::string tempPath(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) /
          ("corridor_rgb_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

TEST(RgbImage, StartsFilledAndRejectsBadSizes) {
  const RgbImage image(4, 3, kBlue);
  EXPECT_EQ(image.width(), 4);
  EXPECT_EQ(image.height(), 3);
  EXPECT_EQ(image.data().size(), 4u * 3u * 3u);
  EXPECT_EQ(image.pixel(3, 2), kBlue);
  EXPECT_THROW((void)image.pixel(4, 0), std::out_of_range);
  EXPECT_THROW(RgbImage(0, 3), std::invalid_argument);
  EXPECT_THROW(RgbImage(3, -1), std::invalid_argument);
}

TEST(RgbImage, FillRectClipsToTheImage) {
  RgbImage image(5, 5);
  image.fillRect(3, -2, 10, 4, kRed);
  EXPECT_EQ(image.pixel(3, 0), kRed);
  EXPECT_EQ(image.pixel(4, 1), kRed);
  EXPECT_EQ(image.pixel(2, 0), kBlack);
  EXPECT_EQ(image.pixel(3, 2), kBlack);
}

TEST(RgbImage, HorizontalLineCoversItsRowOnly) {
  RgbImage image(10, 5);
  image.drawLine(1, 2, 8, 2, kRed);
  for (int x = 1; x <= 8; ++x) EXPECT_EQ(image.pixel(x, 2), kRed) << x;
  EXPECT_EQ(image.pixel(0, 2), kBlack);
  EXPECT_EQ(image.pixel(9, 2), kBlack);
  EXPECT_EQ(image.pixel(4, 1), kBlack);
  EXPECT_EQ(image.pixel(4, 3), kBlack);
}

TEST(RgbImage, SteepAndShallowLinesHaveNoGaps) {
  RgbImage steep(40, 40);
  RgbImage shallow(40, 40);
  steep.drawLine(2, 3, 7, 37, kRed);      // one pixel per row at least
  shallow.drawLine(3, 30, 37, 35, kRed);  // one pixel per column at least
  for (int y = 3; y <= 37; ++y) {
    int hits = 0;
    for (int x = 0; x < 40; ++x) hits += steep.pixel(x, y) == kRed ? 1 : 0;
    EXPECT_GE(hits, 1) << "row " << y;
  }
  for (int x = 3; x <= 37; ++x) {
    int hits = 0;
    for (int y = 0; y < 40; ++y) hits += shallow.pixel(x, y) == kRed ? 1 : 0;
    EXPECT_GE(hits, 1) << "column " << x;
  }
}

TEST(RgbImage, ThickLineIsAsWideAsAsked) {
  RgbImage image(20, 20);
  image.drawLine(2, 10, 17, 10, kRed, 5.0);
  for (int y = 8; y <= 12; ++y) EXPECT_EQ(image.pixel(10, y), kRed) << y;
  EXPECT_EQ(image.pixel(10, 7), kBlack);
  EXPECT_EQ(image.pixel(10, 13), kBlack);
}

TEST(RgbImage, DiscCoversItsRadius) {
  RgbImage image(21, 21);
  image.disc(10, 10, 4.0, kRed);
  EXPECT_EQ(image.pixel(10, 10), kRed);
  EXPECT_EQ(image.pixel(14, 10), kRed);
  EXPECT_EQ(image.pixel(10, 6), kRed);
  EXPECT_EQ(image.pixel(15, 10), kBlack);
  EXPECT_EQ(image.pixel(13, 13), kBlack);  // sqrt(18) > 4
  image.disc(-100, 3, 0.2, kBlue);         // off the image: nothing, no throw
}

TEST(RgbImage, ShapesFarOffThePictureClip) {
  RgbImage image(10, 10);
  image.drawLine(-1e12, 5, 1e12, 5, kRed);
  for (int x = 0; x < 10; ++x) EXPECT_EQ(image.pixel(x, 5), kRed) << x;
  EXPECT_EQ(image.pixel(5, 4), kBlack);
  image.disc(1e15, -1e15, 1e3, kBlue);
  image.drawLine(0, 1e300, 0, -1e300, kBlue, 1e300);  // covers everything
  EXPECT_EQ(image.pixel(9, 9), kBlue);
}

TEST(RgbImage, BlendMixesByAlpha) {
  RgbImage image(1, 1, {0, 100, 200});
  image.blendPixel(0, 0, {200, 100, 0}, 0.5);
  EXPECT_EQ(image.pixel(0, 0), (Rgb{100, 100, 100}));
}

TEST(RgbImage, PngRoundTripsAndLeavesNoPartialFile) {
  RgbImage image(7, 5, {10, 20, 30});
  image.setPixel(6, 4, kRed);
  image.setPixel(0, 0, kBlue);
  const std::string path = tempPath("rgb_roundtrip.png");
  image.writePng(path);
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  const RgbImage back = readRgbPng(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.width(), 7);
  ASSERT_EQ(back.height(), 5);
  EXPECT_EQ(back.data(), image.data());
}

TEST(RgbImage, WritingIntoAMissingFolderThrowsAndNamesTheFile) {
  const RgbImage image(2, 2);
  const std::string path = tempPath("no_such_folder/x.png");
  try {
    image.writePng(path);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.png"), std::string::npos) << e.what();
  }
}

TEST(RgbImage, ReadingANonPngThrows) {
  const std::string path = tempPath("not_a.png");
  std::ofstream(path) << "hello";
  EXPECT_THROW((void)readRgbPng(path), std::runtime_error);
  std::filesystem::remove(path);
  EXPECT_THROW((void)readRgbPng(tempPath("missing.png")), std::runtime_error);
}

}  // namespace
}  // namespace corridor::sim::render
