#pragma once

#include <cstdint>
#include <string>

#include "nav/depth_frame.h"

namespace corridor::sim::io {

/// Units of a 16-bit depth PNG: millimetres (OpenNI, ROS 16UC1) or 1/5000 m (TUM RGB-D).
enum class DepthPngScale { kMillimetre, kTum5000 };

/// A depth's 16-bit sample in `scale`'s units, rounded; 0 for no depth (NaN, not positive) and
/// for depths beyond 16 bits. The PNGs and the ROS bags' 16UC1 images both hold these.
[[nodiscard]] std::uint16_t depthSample16(float z_m, DepthPngScale scale);

/// A 16-bit sample back in metres: NaN for 0.
[[nodiscard]] float depthFromSample16(std::uint16_t sample, DepthPngScale scale);

/// Writes the frame as a 16-bit grey PNG, 0 where invalid; depths beyond 16 bits are written as 0.
/// The file appears whole or not at all (written beside, then renamed). Throws IoError when it
/// cannot be written.
void writeDepthPng(const nav::DepthFrame& frame, const std::string& path,
                   DepthPngScale scale = DepthPngScale::kMillimetre);

/// Writes a false-colour 8-bit RGB picture of the frame for people to look at: warm near, cool
/// far between near_m and far_m, black where there is no depth.
void writeDepthPreviewPng(const nav::DepthFrame& frame, const std::string& path,
                          double near_m = 0.5, double far_m = 4.0);

/// Reads a 16-bit depth PNG back into metres (NaN for 0) with the given intrinsics.
nav::DepthFrame readDepthPng(const std::string& path, const nav::CameraIntrinsics& intrinsics,
                             DepthPngScale scale = DepthPngScale::kMillimetre);

/// Writes the valid pixels as a point cloud in the camera optical frame, binary PCD (PCL's header
/// and layout), whole or not at all. Throws IoError when it cannot be written.
void writeCloudPcd(const nav::DepthFrame& frame, const std::string& path);

}  // namespace corridor::sim::io
