#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "nav/depth_frame.h"
#include "sensors/hit_image.h"
#include "sensors/ray_directions.h"

namespace corridor::sensors {

/// A straight segment for visibility queries, in world coordinates.
struct Segment {
  Eigen::Vector3f from;
  Eigen::Vector3f to;
};

/// A pinhole camera's view: the rays of pixel (u, v) are world_from_camera * unit(ray_x[u],
/// ray_y[v], 1) from `origin`, made in float exactly as the world rays handed with it. A caster
/// that knows the camera may draw the scene into it instead of tracing each ray.
struct PinholeCamera {
  /// The optical centre, in the world frame.
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  /// The optical frame's axes (x right, y down, z forward) in the world frame.
  Eigen::Matrix3f world_from_camera = Eigen::Matrix3f::Identity();
  /// Per column: the unnormalised ray's x, (u - cx) / fx; `intrinsics.width` entries.
  const float* ray_x = nullptr;
  /// Per row: the unnormalised ray's y, (v - cy) / fy; `intrinsics.height` entries.
  const float* ray_y = nullptr;
  /// The intrinsics the rays were made from (pixel centres at integer u and v).
  nav::CameraIntrinsics intrinsics;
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

  /// Tells the caster the camera whose rows castCameraRows will cast until the next call; call
  /// once per frame, after sync() and before any castCameraRows. The default keeps nothing.
  virtual void prepareCamera(const PinholeCamera& camera) { (void)camera; }

  /// Casts rows [row_begin, row_end) of the prepared `camera`, whose unit world rays are
  /// `world_rays` (row-major, the rows' pixels only), into `hits` (already sized), each pixel's
  /// first hit as castRows defines it. The default calls castRows; a caster that draws the camera
  /// instead may be exact where its castRows is not. Safe to call concurrently with distinct
  /// outputs once prepareCamera has returned.
  virtual void castCameraRows(const PinholeCamera& camera, int row_begin, int row_end,
                              const RayDirections& world_rays, HitImage& hits) {
    (void)row_begin;
    (void)row_end;
    castRows(camera.origin, world_rays, camera.intrinsics.width, hits);
  }

  /// For each segment, writes 1 when any surface lies strictly between its ends, else 0
  /// (`blocked` is resized). Safe to call concurrently once sync() has returned.
  virtual void occluded(const std::vector<Segment>& segments,
                        std::vector<std::uint8_t>& blocked) = 0;
};

}  // namespace corridor::sensors
