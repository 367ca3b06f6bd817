#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace corridor::sensors {

/// What each pixel's ray met first, over an image or a strip of its rows, as arrays (one entry per
/// pixel, row-major): the layout a ray packet is read out into and the pixel passes vectorise over.
struct HitImage {
  /// Distance along the unit direction; infinity for a miss.
  std::vector<float> distance_m;
  /// Unit surface normal facing back along the ray; zero for a miss.
  std::vector<float> normal_x;
  std::vector<float> normal_y;
  std::vector<float> normal_z;
  /// The surface's id (a body id of the world); -1 for a miss.
  std::vector<std::int32_t> surface_id;

  /// Gives every array `pixels` entries.
  void resize(std::size_t pixels) {
    distance_m.resize(pixels);
    normal_x.resize(pixels);
    normal_y.resize(pixels);
    normal_z.resize(pixels);
    surface_id.resize(pixels);
  }
  /// The number of pixels.
  [[nodiscard]] std::size_t size() const { return distance_m.size(); }
  /// True when pixel i's ray met something.
  [[nodiscard]] bool hit(std::size_t i) const { return surface_id[i] >= 0; }
  /// Records a miss at pixel i.
  void setMiss(std::size_t i) { setHit(i, kMissDistance, 0.0f, 0.0f, 0.0f, -1); }
  /// Records at pixel i a hit at `distance` on surface `id` with unit normal (nx, ny, nz).
  void setHit(std::size_t i, float distance, float nx, float ny, float nz, std::int32_t id) {
    distance_m[i] = distance;
    normal_x[i] = nx;
    normal_y[i] = ny;
    normal_z[i] = nz;
    surface_id[i] = id;
  }

  /// The distance recorded for a miss.
  static constexpr float kMissDistance = std::numeric_limits<float>::infinity();
};

}  // namespace corridor::sensors
