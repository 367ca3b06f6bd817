#pragma once

#include <vector>

#include "sensors/ray_caster.h"
#include "sim/geometry/exact_box.h"

namespace corridor::sim::casting {

/// A ray (X, Y, 1) of the optical frame closer than this to the plane through the camera and a
/// face's edge (as the edge function of the edge's unit plane normal) is in the edge's band: the
/// z-buffer does not trust the face there. The rays and faces the z-buffer compares are float
/// copies of the exact tests' (vertices in double, turned by the float rotation the rays were made
/// with, edge functions in float): they differ by less than 1e-6, so the band leaves a margin of
/// 20.
inline constexpr float kEdgeBand = 2e-5f;

/// A face's 1/z at a pixel is trusted to within this fraction of the sum of its plane
/// coefficients' magnitudes (which bounds every term of p X + q Y + s): float rounding and the
/// rays' difference above come to less than 2e-6 of it.
inline constexpr double kDepthBandFraction = 1e-5;

/// One front face of a box, set up for one camera: what the z-buffer evaluates per pixel.
struct RasterFace {
  /// Edge planes through the camera, unit normals facing the face's inside: a X + b Y + c for
  /// the ray (X, Y, 1) is the sine of its angle to the plane (times |(X, Y, 1)|).
  float a[4], b[4], c[4];
  /// 1/z of the face's plane along the ray (X, Y, 1): p X + q Y + s.
  float p, q, s;
  /// How far a pixel's 1/z may be from the exact face's (kDepthBandFraction of |p| + |q| + |s|;
  /// infinite for a face seen nearly edge-on, which the z-buffer never trusts).
  float depth_band;
  /// The pixels that may see the face: a conservative box of columns and rows (inclusive).
  int col_first, col_last, row_first, row_last;
  /// Index of the box in the casters' order, and the axis of the box the face is across.
  int box;
  int axis;
};

/// The box faces `camera` may see: the front faces (the camera outside their plane) whose
/// conservative pixel box meets the image. Bounds come from the face clipped at 1 mm in front of
/// the camera; a caster treats a camera within kNearestTrustedSurfaceM of any box separately.
/// They replace the contents of `faces`, whose storage is reused from frame to frame.
void cameraFaces(const std::vector<geometry::ExactBox>& boxes, const sensors::PinholeCamera& camera,
                 std::vector<RasterFace>& faces);

/// A camera closer than this to a box is not rasterised (the faces' pixel bounds clip at 1 mm).
inline constexpr double kNearestTrustedSurfaceM = 2e-3;

/// The distance from `point` to the box (0 inside it).
double distanceToBox(const geometry::ExactBox& box, const Eigen::Vector3d& point);

}  // namespace corridor::sim::casting
