#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

#include "sim/io/atomic_file.h"
#include "sim/io/depth_export.h"
#include "sim/io/png_encoding.h"

namespace corridor::sim::io {

namespace {

double unitsPerMetre(DepthPngScale scale) {
  return scale == DepthPngScale::kMillimetre ? 1000.0 : 5000.0;
}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) std::fclose(f);
  }
};

}  // namespace

namespace {

void requireConsistent(const nav::DepthFrame& frame, const std::string& path) {
  if (frame.depth_m.size() !=
      static_cast<std::size_t>(frame.intrinsics.width) * frame.intrinsics.height) {
    throw std::runtime_error(path + ": the frame's size does not match its intrinsics");
  }
}

}  // namespace

std::uint16_t depthSample16(float z_m, DepthPngScale scale) {
  const double value =
      std::isfinite(z_m) && z_m > 0.0f ? std::round(z_m * unitsPerMetre(scale)) : 0.0;
  return static_cast<std::uint16_t>(value > 65535.0 ? 0.0 : value);
}

float depthFromSample16(std::uint16_t sample, DepthPngScale scale) {
  return sample == 0 ? std::numeric_limits<float>::quiet_NaN()
                     : static_cast<float>(sample / unitsPerMetre(scale));
}

void writeDepthPng(const nav::DepthFrame& frame, const std::string& path, DepthPngScale scale) {
  requireConsistent(frame, path);
  std::vector<std::uint8_t> samples(frame.depth_m.size() * 2);
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
    const std::uint16_t sample = depthSample16(frame.depth_m[i], scale);
    samples[2 * i] = static_cast<std::uint8_t>(sample >> 8);
    samples[2 * i + 1] = static_cast<std::uint8_t>(sample & 0xFF);
  }
  writeFileAtomically(path, encodePng(samples, frame.intrinsics.width, frame.intrinsics.height,
                                      PngPixels::kGray16));
}

void writeDepthPreviewPng(const nav::DepthFrame& frame, const std::string& path, double near_m,
                          double far_m) {
  requireConsistent(frame, path);
  std::vector<std::uint8_t> rgb(frame.depth_m.size() * 3, 0);
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
    const float z = frame.depth_m[i];
    if (!std::isfinite(z)) continue;  // no depth: black
    // Near is warm (yellow-red), far is cool (blue): a simple three-segment ramp.
    const double t = std::clamp((z - near_m) / (far_m - near_m), 0.0, 1.0);
    const double r = t < 0.5 ? 1.0 : 2.0 * (1.0 - t);
    const double g = t < 0.5 ? 1.0 - 0.6 * t : 0.7 * (1.0 - t) + 0.2;
    const double b = t < 0.5 ? 0.2 + 1.2 * t : 0.8 + 0.2 * t;
    rgb[3 * i] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(r, 0.0, 1.0)));
    rgb[3 * i + 1] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(g, 0.0, 1.0)));
    rgb[3 * i + 2] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(b, 0.0, 1.0)));
  }
  writeFileAtomically(
      path, encodePng(rgb, frame.intrinsics.width, frame.intrinsics.height, PngPixels::kRgb8));
}

nav::DepthFrame readDepthPng(const std::string& path, const nav::CameraIntrinsics& intrinsics,
                             DepthPngScale scale) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error(path + ": cannot read");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": libpng could not start");
  }
  nav::DepthFrame frame;
  std::vector<png_byte> rows;
  std::vector<png_bytep> row_pointers;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": not a readable PNG");
  }
  png_init_io(png, file.get());
  png_read_info(png, info);
  const auto w = static_cast<int>(png_get_image_width(png, info));
  const auto h = static_cast<int>(png_get_image_height(png, info));
  if (png_get_bit_depth(png, info) != 16 || png_get_color_type(png, info) != PNG_COLOR_TYPE_GRAY ||
      w != intrinsics.width || h != intrinsics.height) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": not a 16-bit grey depth image of the expected size");
  }
  rows.resize(static_cast<std::size_t>(w) * h * 2);
  row_pointers.resize(static_cast<std::size_t>(h));
  for (int v = 0; v < h; ++v)
    row_pointers[static_cast<std::size_t>(v)] = rows.data() + static_cast<std::size_t>(v) * w * 2;
  png_read_image(png, row_pointers.data());
  png_destroy_read_struct(&png, &info, nullptr);
  frame.reset(intrinsics, 0.0);
  for (std::size_t i = 0; i < frame.depth_m.size(); ++i) {
    const auto sample = static_cast<std::uint16_t>((rows[2 * i] << 8) | rows[2 * i + 1]);
    frame.depth_m[i] = depthFromSample16(sample, scale);
  }
  return frame;
}

}  // namespace corridor::sim::io
