#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace corridor::sim::io {

/// The pixel layouts the program writes as PNG.
enum class PngPixels {
  kGray16,  ///< one 16-bit sample a pixel, big-endian (depth images)
  kRgb8,    ///< three 8-bit samples a pixel (pictures)
};

/// How hard libpng compresses: its defaults, or the fast settings that suit flat-coloured
/// pictures (zlib level 3 with the Sub and Up filters).
enum class PngCompression { kDefault, kFast };

/// The PNG file of `width` x `height` pixels laid out row by row as `layout`, as bytes to write
/// in one go (io::writeFileAtomically). Throws std::runtime_error when libpng fails.
[[nodiscard]] std::string encodePng(const std::vector<std::uint8_t>& pixels, int width, int height,
                                    PngPixels layout,
                                    PngCompression compression = PngCompression::kDefault);

}  // namespace corridor::sim::io
