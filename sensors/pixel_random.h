#pragma once

#include <cstdint>

#include "sensors/seed_mixing.h"

namespace corridor::sensors {

/// Counter-based randomness: every random number is a pure function of (stream key, frame,
/// pixel), so a frame is bit-identical however its rows are split over threads.
class PixelRandom {
 public:
  /// `stream_key` comes from the trial seed and the sensor's name.
  explicit PixelRandom(std::uint64_t stream_key) : key_(stream_key) {}

  /// The key of one frame's numbers: the frame's sub-stream of the sensor's stream.
  [[nodiscard]] std::uint64_t frameKey(std::uint64_t frame) const {
    return subStreamKey(key_, frame);
  }

  /// 64 random bits for one pixel of the frame whose key is `frame_key`: the frame's stream read
  /// at the pixel's index.
  [[nodiscard]] static std::uint64_t bits(std::uint64_t frame_key, std::uint64_t pixel) {
    return streamBits(frame_key, pixel);
  }

  /// Quantiles of the standard normal at (k + 0.5) / 4096: a 16 KB table that stays in the L1
  /// cache (the 65536-entry table it replaces missed it on most draws). Its samples are truncated
  /// at 3.7 sigma, which takes 0.2 % off the standard deviation.
  static constexpr int kGaussianLevels = 4096;
  /// The table of kGaussianLevels quantiles, built when the library loads.
  static const float* gaussianQuantiles();
  /// The table index of a normal sample drawn from the low 16 of `bits` (their top 12).
  static std::uint32_t gaussianIndex(std::uint64_t bits) {
    return (static_cast<std::uint32_t>(bits) & 0xFFFFu) >> 4;
  }
  /// A standard normal sample from 16 random bits.
  static float gaussian(std::uint16_t bits16) { return gaussianQuantiles()[gaussianIndex(bits16)]; }
  /// A uniform sample in [0, 1) from 16 random bits.
  static float uniform(std::uint16_t bits16) {
    return (static_cast<float>(bits16) + 0.5f) / 65536.0f;
  }

 private:
  std::uint64_t key_;
};

/// Nearest integer, halves away from zero, without a libm call (floor is one on baseline x86-64).
inline int roundToInt(float x) { return static_cast<int>(x + (x >= 0.0f ? 0.5f : -0.5f)); }

}  // namespace corridor::sensors
