#pragma once

#include <memory>
#include <string>

#include "sim/render/rgb_image.h"

namespace corridor::sim::video {

/// An MP4 being encoded with FFmpeg's libraries: H.264 (libx264) where the build has the encoder,
/// else MPEG-4 Part 2, 4:2:0, one key frame a second, on one thread (so that equal frames give
/// equal files). The file is written beside `path` and renamed on finish(), so that a video
/// appears whole or not at all; an unfinished encoder removes its partial file.
class VideoEncoder {
 public:
  /// Throws std::invalid_argument for an odd or non-positive size or a rate outside [1, 120],
  /// io::IoError naming the file and the reason when it cannot be created.
  VideoEncoder(const std::string& path, int width, int height, int fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Appends one frame, shown for 1 / fps s. Throws std::invalid_argument for a frame of another
  /// size, std::runtime_error when encoding fails, io::IoError when writing fails.
  void addFrame(const render::RgbImage& frame);
  /// Flushes the encoder, writes the index and moves the file into place. Throws
  /// std::runtime_error when encoding fails, io::IoError when writing fails.
  void finish();

  /// The encoder's name: "libx264" or "mpeg4".
  [[nodiscard]] std::string codecName() const;
  /// Frames added so far.
  [[nodiscard]] int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace corridor::sim::video
