#pragma once

#include <cstddef>
#include <vector>

namespace corridor::sensors {

/// Unit ray directions of an image or a strip of its rows, as three arrays (one entry per pixel,
/// row-major): the layout ray packets and vectorised loops read without shuffling.
struct RayDirections {
  std::vector<float> x;
  std::vector<float> y;
  std::vector<float> z;

  /// Gives every array `pixels` entries.
  void resize(std::size_t pixels) {
    x.resize(pixels);
    y.resize(pixels);
    z.resize(pixels);
  }
  /// The number of pixels.
  [[nodiscard]] std::size_t size() const { return x.size(); }
};

}  // namespace corridor::sensors
