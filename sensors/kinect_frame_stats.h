#pragma once

#include <cstdint>

namespace corridor::sensors {

/// Why pixels of a frame have no depth (a pixel counts once, under its first reason).
struct KinectFrameStats {
  std::int64_t pixels = 0;
  std::int64_t valid = 0;
  std::int64_t no_surface = 0;
  std::int64_t projector_shadow = 0;
  std::int64_t dropped = 0;  ///< grazing, edge, light or sun blinding, drawn together
  std::int64_t out_of_range = 0;
  std::int64_t sunlit = 0;  ///< pixels whose surface point the sun reaches

  /// Fraction of pixels without depth.
  [[nodiscard]] double dropoutFraction() const {
    return pixels == 0 ? 0.0 : 1.0 - static_cast<double>(valid) / static_cast<double>(pixels);
  }

  /// Adds another part of the frame's counts (the rows of another band).
  KinectFrameStats& operator+=(const KinectFrameStats& other) {
    pixels += other.pixels;
    valid += other.valid;
    no_surface += other.no_surface;
    projector_shadow += other.projector_shadow;
    dropped += other.dropped;
    out_of_range += other.out_of_range;
    sunlit += other.sunlit;
    return *this;
  }
};

}  // namespace corridor::sensors
