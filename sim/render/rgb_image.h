#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace corridor::sim::render {

/// One 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0;  ///< red
  std::uint8_t g = 0;  ///< green
  std::uint8_t b = 0;  ///< blue

  /// Colours compare by their three channels.
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// An 8-bit RGB raster, row-major with the top row first (as PNG stores it), pixel (0,0) top-left.
/// Drawing calls clip to the image, so callers can draw shapes that run past its edges.
class RgbImage {
 public:
  /// An image of width x height pixels, all `fill`. Throws std::invalid_argument unless both
  /// sizes are positive and the image has at most 2^28 pixels.
  RgbImage(int width, int height, Rgb fill = {});

  /// Width in pixels.
  [[nodiscard]] int width() const { return width_; }
  /// Height in pixels.
  [[nodiscard]] int height() const { return height_; }
  /// Whether (x, y) is inside the image.
  [[nodiscard]] bool contains(int x, int y) const {
    return x >= 0 && y >= 0 && x < width_ && y < height_;
  }

  /// The colour at (x, y). Throws std::out_of_range outside the image.
  [[nodiscard]] Rgb pixel(int x, int y) const;
  /// Sets (x, y) to `colour`; does nothing outside the image.
  void setPixel(int x, int y, Rgb colour);
  /// Mixes `colour` over (x, y) with opacity alpha in [0, 1] (clamped); does nothing outside.
  void blendPixel(int x, int y, Rgb colour, double alpha);

  /// Fills the whole image with `colour`.
  void fill(Rgb colour);
  /// Fills the w x h rectangle whose top-left pixel is (x, y), clipped to the image.
  void fillRect(int x, int y, int w, int h, Rgb colour);
  /// Draws the segment between the pixel centres (x0, y0) and (x1, y1), `thickness` pixels wide
  /// (at least 1), clipped to the image. Coordinates are in pixels and may be fractional.
  void drawLine(double x0, double y0, double x1, double y1, Rgb colour, double thickness = 1.0);
  /// Fills every pixel whose centre lies within `radius` pixels of (cx, cy); a radius below 0.5
  /// still sets the one pixel under the centre.
  void disc(double cx, double cy, double radius, Rgb colour);

  /// The samples, 3 bytes per pixel, row-major, top row first.
  [[nodiscard]] const std::vector<std::uint8_t>& data() const { return data_; }
  /// Writable samples, for renderers that fill the raster in one pass (e.g. a GL read-back).
  [[nodiscard]] std::vector<std::uint8_t>& data() { return data_; }

  /// Writes the image as an 8-bit RGB PNG. The file appears whole or not at all: it is encoded in
  /// memory, written beside the target and renamed over it. Throws io::IoError naming the file
  /// and the system's reason when it cannot be written.
  void writePng(const std::string& path) const;

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> data_;
};

/// Reads an 8-bit PNG (RGB, RGBA, grey or palette; alpha dropped) into an RgbImage, for tests and
/// tools that check pictures. Throws std::runtime_error naming the file if it is missing or is
/// not such a PNG.
[[nodiscard]] RgbImage readRgbPng(const std::string& path);

}  // namespace corridor::sim::render
