#pragma once

#include <cstdint>
#include <memory>

#include "sensors/ray_caster.h"
#include "sim/physics/world.h"

namespace corridor::sim::casting {

/// What the rasteriser did over one camera frame (since the last prepareCamera).
struct RasterFrameStats {
  /// Pixels cast.
  std::int64_t pixels = 0;
  /// Of those, the pixels where one other box came within the depth band of the nearest face (two
  /// boxes meeting, or overlapping in one plane): decided by the exact test of the two boxes.
  std::int64_t pair_tests = 0;
  /// And those where more did, or the camera is within 2 mm of a box: decided by the exact test
  /// against every box.
  std::int64_t exact_scans = 0;
};

/// The product's caster: the camera's pixels by a z-buffer, everything else by Embree. The front
/// faces of the world's boxes are drawn into the pinhole camera with FMA-free float arithmetic
/// (edge functions of the rays themselves, 1/z per pixel); the face that wins a pixel gives its
/// exact hit through sim/geometry/exact_box, and a pixel the z-buffer cannot decide for certain is
/// decided by the exact test against the boxes that might be nearest. Every pixel's answer is
/// therefore the nearest exact hit over all boxes (the lower box on a tie), bit for bit, on every
/// CPU: what the Embree caster returns too, except where Embree's triangle test, which is not
/// watertight, misses a box. Segments (sun and shadow rays) and castRows (rays of no camera) go
/// to an Embree caster it owns.
class RasterRayCaster final : public sensors::RayCaster {
 public:
  /// Builds the boxes and the Embree scene from `world`'s solids; the world must outlive the
  /// caster.
  explicit RasterRayCaster(const physics::World& world);
  ~RasterRayCaster() override;
  RasterRayCaster(const RasterRayCaster&) = delete;
  RasterRayCaster& operator=(const RasterRayCaster&) = delete;

  void sync() override;
  void castRows(const Eigen::Vector3f& origin, const sensors::RayDirections& directions, int width,
                sensors::HitImage& hits) override;
  void prepareCamera(const sensors::PinholeCamera& camera) override;
  void castCameraRows(const sensors::PinholeCamera& camera, int row_begin, int row_end,
                      const sensors::RayDirections& world_rays, sensors::HitImage& hits) override;
  void occluded(const std::vector<sensors::Segment>& segments,
                std::vector<std::uint8_t>& blocked) override;

  /// The counts of the frame prepared last, over the rows cast since.
  [[nodiscard]] RasterFrameStats lastFrameStats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace corridor::sim::casting
