#include "sim/render/rgb_image.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "sim/io/atomic_file.h"
#include "sim/io/png_encoding.h"

namespace corridor::sim::render {

namespace {

constexpr long long kMaxPixels = 1LL << 28;

// [lo, hi] ∩ {x : a*x + b in [min_v, max_v]}; an empty result has lo > hi.
void clipLinear(double a, double b, double min_v, double max_v, double& lo, double& hi) {
  if (a == 0.0) {
    if (b < min_v || b > max_v) hi = lo - 1.0;
    return;
  }
  double x_a = (min_v - b) / a;
  double x_b = (max_v - b) / a;
  if (x_a > x_b) std::swap(x_a, x_b);
  lo = std::max(lo, x_a);
  hi = std::min(hi, x_b);
}

// The first pixel index at or after `lo` and the last at or before `hi` within [0, size), clamped
// before converting, so that shapes far off the picture clip instead of overflowing an int.
int firstIndex(double lo) { return static_cast<int>(std::ceil(std::clamp(lo, 0.0, 1e9))); }
int lastIndex(double hi, int size) {
  return static_cast<int>(std::floor(std::clamp(hi, -1.0, static_cast<double>(size - 1))));
}

// Grows [lo, hi] to include the chord of the circle (c, r) on the row y, if any.
void addCircleChord(double cx, double cy, double r, double y, double& lo, double& hi) {
  const double dy = y - cy;
  const double h2 = r * r - dy * dy;
  if (h2 < 0.0) return;
  const double h = std::sqrt(h2);
  lo = std::min(lo, cx - h);
  hi = std::max(hi, cx + h);
}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f != nullptr) std::fclose(f);
  }
};

}  // namespace

RgbImage::RgbImage(int width, int height, Rgb fill) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || static_cast<long long>(width) * height > kMaxPixels) {
    throw std::invalid_argument("RgbImage: size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is not positive or is too large");
  }
  data_.resize(static_cast<std::size_t>(width) * height * 3);
  this->fill(fill);
}

Rgb RgbImage::pixel(int x, int y) const {
  if (!contains(x, y)) {
    throw std::out_of_range("RgbImage::pixel(" + std::to_string(x) + ", " + std::to_string(y) +
                            ") outside " + std::to_string(width_) + "x" + std::to_string(height_));
  }
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  return {data_[i], data_[i + 1], data_[i + 2]};
}

void RgbImage::setPixel(int x, int y, Rgb colour) {
  if (!contains(x, y)) return;
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  data_[i] = colour.r;
  data_[i + 1] = colour.g;
  data_[i + 2] = colour.b;
}

void RgbImage::blendPixel(int x, int y, Rgb colour, double alpha) {
  if (!contains(x, y)) return;
  const double a = std::clamp(alpha, 0.0, 1.0);
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  const auto mix = [a](std::uint8_t under, std::uint8_t over) {
    return static_cast<std::uint8_t>(std::lround(under + a * (over - under)));
  };
  data_[i] = mix(data_[i], colour.r);
  data_[i + 1] = mix(data_[i + 1], colour.g);
  data_[i + 2] = mix(data_[i + 2], colour.b);
}

void RgbImage::fill(Rgb colour) { fillRect(0, 0, width_, height_, colour); }

void RgbImage::fillRect(int x, int y, int w, int h, Rgb colour) {
  // 64-bit ends so that huge rectangles clip instead of overflowing.
  const long long x0 = std::max<long long>(x, 0);
  const long long y0 = std::max<long long>(y, 0);
  const long long x1 = std::min<long long>(static_cast<long long>(x) + w, width_);
  const long long y1 = std::min<long long>(static_cast<long long>(y) + h, height_);
  for (long long v = y0; v < y1; ++v) {
    for (long long u = x0; u < x1; ++u) {
      setPixel(static_cast<int>(u), static_cast<int>(v), colour);
    }
  }
}

void RgbImage::drawLine(double x0, double y0, double x1, double y1, Rgb colour, double thickness) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) {
    return;
  }
  const double r = std::max(thickness, 1.0) / 2.0;
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const double length2 = dx * dx + dy * dy;
  const double length = std::sqrt(length2);
  // Row by row: the capsule is convex, so each row meets it in one interval, the union of the
  // chords of its two end discs and of its straight part.
  const int row_first = firstIndex(std::min(y0, y1) - r);
  const int row_last = lastIndex(std::max(y0, y1) + r, height_);
  for (int v = row_first; v <= row_last; ++v) {
    const double y = v;
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    addCircleChord(x0, y0, r, y, lo, hi);
    addCircleChord(x1, y1, r, y, lo, hi);
    if (length > 0.0) {
      double s_lo = -std::numeric_limits<double>::infinity();
      double s_hi = -s_lo;
      // Along-segment parameter in [0, 1] and perpendicular distance in [-r, r], both linear in x.
      clipLinear(dx / length2, ((y - y0) * dy - x0 * dx) / length2, 0.0, 1.0, s_lo, s_hi);
      clipLinear(-dy / length, (x0 * dy + (y - y0) * dx) / length, -r, r, s_lo, s_hi);
      if (s_lo <= s_hi) {
        lo = std::min(lo, s_lo);
        hi = std::max(hi, s_hi);
      }
    }
    if (lo > hi) continue;
    const int u_last = lastIndex(hi, width_);
    for (int u = firstIndex(lo); u <= u_last; ++u) setPixel(u, v, colour);
  }
}

void RgbImage::disc(double cx, double cy, double radius, Rgb colour) {
  if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(radius)) return;
  if (radius < 0.5) {
    setPixel(static_cast<int>(std::lround(cx)), static_cast<int>(std::lround(cy)), colour);
    return;
  }
  const int row_first = firstIndex(cy - radius);
  const int row_last = lastIndex(cy + radius, height_);
  for (int v = row_first; v <= row_last; ++v) {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    addCircleChord(cx, cy, radius, v, lo, hi);
    if (lo > hi) continue;
    const int u_last = lastIndex(hi, width_);
    for (int u = firstIndex(lo); u <= u_last; ++u) setPixel(u, v, colour);
  }
}

void RgbImage::writePng(const std::string& path) const {
  // Snapshots are mostly flat colour: the fast settings compress them nearly as well as the
  // defaults at a fraction of the time.
  io::writeFileAtomically(
      path, io::encodePng(data_, width_, height_, io::PngPixels::kRgb8, io::PngCompression::kFast));
}

RgbImage readRgbPng(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error(path + ": cannot read");
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    throw std::runtime_error(path + ": not a PNG file");
  }
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (png == nullptr || info == nullptr) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": libpng could not start");
  }
  // Declared before setjmp so that a longjmp out of libpng leaves nothing to unwind past it.
  std::vector<png_byte> samples;
  std::vector<png_bytep> rows;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": damaged PNG");
  }
  png_init_io(png, file.get());
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  if (png_get_bit_depth(png, info) != 8 &&
      png_get_color_type(png, info) != PNG_COLOR_TYPE_PALETTE) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": not an 8-bit PNG");
  }
  png_set_palette_to_rgb(png);
  png_set_gray_to_rgb(png);
  png_set_strip_alpha(png);
  png_read_update_info(png, info);
  const int w = static_cast<int>(png_get_image_width(png, info));
  const int h = static_cast<int>(png_get_image_height(png, info));
  if (png_get_rowbytes(png, info) != static_cast<std::size_t>(w) * 3) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error(path + ": unexpected PNG layout");
  }
  samples.resize(static_cast<std::size_t>(w) * h * 3);
  rows.resize(static_cast<std::size_t>(h));
  for (int v = 0; v < h; ++v) {
    rows[static_cast<std::size_t>(v)] = samples.data() + static_cast<std::size_t>(v) * w * 3;
  }
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  RgbImage image(w, h);
  image.data() = std::move(samples);
  return image;
}

}  // namespace corridor::sim::render
