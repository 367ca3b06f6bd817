#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sensors/hit_image.h"
#include "sensors/ray_directions.h"

namespace corridor::sensors {

/// A straight segment for visibility queries, in world coordinates.
struct Segment {
  Eigen::Vector3f from;
  Eigen::Vector3f to;
};

/// Casts rays into a static-plus-boxes scene. Implementations live in sim/ (they know the world);
/// the Kinect model uses only this interface. Whole images and batches go through one virtual call
/// each, so no per-ray dispatch sits on the hot path. A caster may decide a ray that grazes a
/// surface differently beside the other rays of its call (Embree traces rays in packets), so a
/// caller that wants reproducible answers groups rays into calls the same way every time.
class RayCaster {
 public:
  virtual ~RayCaster() = default;

  /// Brings moving geometry (pushed boxes) up to date with the physics; call once per frame.
  virtual void sync() = 0;

  /// Casts one ray per pixel of an image `width` pixels wide (a whole image, or a strip of one's
  /// rows), from `origin` along the unit world-frame `directions`, writing each pixel's first hit
  /// into `hits` (as large as `directions`, already sized). Safe to call concurrently with
  /// distinct outputs once sync() has returned.
  virtual void castRows(const Eigen::Vector3f& origin, const RayDirections& directions, int width,
                        HitImage& hits) = 0;

  /// For each segment, writes 1 when any surface lies strictly between its ends, else 0
  /// (`blocked` is resized). Safe to call concurrently once sync() has returned.
  virtual void occluded(const std::vector<Segment>& segments,
                        std::vector<std::uint8_t>& blocked) = 0;
};

}  // namespace corridor::sensors
