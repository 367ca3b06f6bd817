#include "sim/io/depth_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace corridor::sim {
namespace {

nav::DepthFrame sampleFrame() {
  nav::CameraIntrinsics k;
  k.width = 32;
  k.height = 24;
  k.fx_px = k.fy_px = 28.563;
  k.cx_px = 15.5;
  k.cy_px = 11.5;
  nav::DepthFrame frame;
  frame.reset(k, 0.0);
  for (int v = 0; v < k.height; ++v) {
    for (int u = 0; u < k.width; ++u) {
      if ((u + v) % 7 == 0) continue;  // leave some invalid
      frame.depth_m[static_cast<std::size_t>(v) * k.width + u] =
          0.5f + 0.0123f * static_cast<float>(u + 3 * v);
    }
  }
  return frame;
}

class DepthExportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("corridor_export_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(DepthExportTest, SixteenBitPngReadsBackInMillimetres) {
  const nav::DepthFrame frame = sampleFrame();
  const std::string path = (dir_ / "depth.png").string();
  io::writeDepthPng(frame, path);
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  const nav::DepthFrame back = io::readDepthPng(path, frame.intrinsics);
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
    if (std::isnan(frame.depth_m[i])) {
      EXPECT_TRUE(std::isnan(back.depth_m[i])) << i;
    } else {
      // The nearest millimetre of the stored float value.
      EXPECT_NEAR(back.depth_m[i],
                  std::round(static_cast<double>(frame.depth_m[i]) * 1000.0) / 1000.0, 1e-6)
          << i;
    }
  }
}

TEST_F(DepthExportTest, TumScaleIsOneFiveThousandthOfAMetre) {
  const nav::DepthFrame frame = sampleFrame();
  const std::string path = (dir_ / "depth_tum.png").string();
  io::writeDepthPng(frame, path, io::DepthPngScale::kTum5000);
  const nav::DepthFrame back =
      io::readDepthPng(path, frame.intrinsics, io::DepthPngScale::kTum5000);
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
    if (!std::isnan(frame.depth_m[i])) {
      EXPECT_NEAR(back.depth_m[i], frame.depth_m[i], 0.5 / 5000.0 + 1e-6) << i;  // half a unit
    }
  }
  EXPECT_THROW((void)io::readDepthPng(path, nav::CameraIntrinsics{}, io::DepthPngScale::kTum5000),
               std::runtime_error);
}

TEST_F(DepthExportTest, PcdHoldsOnePointPerValidPixel) {
  const nav::DepthFrame frame = sampleFrame();
  const std::string path = (dir_ / "cloud.pcd").string();
  io::writeCloudPcd(frame, path);
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::int64_t points = -1;
  while (std::getline(in, line)) {
    if (line.rfind("POINTS ", 0) == 0) points = std::stoll(line.substr(7));
    if (line.rfind("DATA", 0) == 0) break;
  }
  EXPECT_EQ(points, frame.validCount());
}

}  // namespace
}  // namespace corridor::sim
