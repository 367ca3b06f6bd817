#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>

namespace corridor::sim::geometry {

/// A box of the world as the casters' exact tests see it, in double precision.
struct ExactBox {
  /// The box's axes as columns, in the world frame.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  /// The centre, in the world frame.
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /// Half the box's size along each of its axes.
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();
  /// The world's body id of the solid the box belongs to.
  int body_id = -1;
  /// True when `axes` is exactly the identity: the tests then skip the rotation (same bits).
  bool axis_aligned = false;
};

/// A box from its pose, half extents and body id, with `axis_aligned` worked out.
ExactBox makeExactBox(const Eigen::Matrix3d& axes, const Eigen::Vector3d& center,
                      const Eigen::Vector3d& half_extents, int body_id);

/// Where a ray first meets a box's surface.
struct ExactBoxHit {
  /// Distance along the ray's direction (in units of its length).
  double distance = 0.0;
  /// The unit normal of the face met, facing back along the ray.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

/// The first point at a positive distance where the ray from `origin` along `direction` meets
/// the box's surface (the exit face when the origin lies inside). Plain scalar IEEE arithmetic
/// in a fixed order (this file builds without FMA contraction), so that every x86-64 CPU gives
/// the same bits: the casters decide every pixel with it. A ray through an edge takes the face of
/// the lowest axis.
bool rayMeetsBox(const ExactBox& box, const Eigen::Vector3d& origin,
                 const Eigen::Vector3d& direction, ExactBoxHit& hit);

/// The ray origin `origin` relative to the box's centre, along each of the box's axes, as
/// rayMeetsBox works it out: a caster that meets many rays from one origin computes it once.
Eigen::Vector3d originInBox(const ExactBox& box, const Eigen::Vector3d& origin);

/// The hit rayMeetsBox reports for a ray that enters the box through the face of `axis` facing
/// it (the ray from the origin whose originInBox is `origin_in_box`, along `direction`), with the
/// same bits and one division instead of three slabs. Only meaningful when that face is where the
/// ray enters: a rasteriser that knows the face uses it.
ExactBoxHit entryThroughFace(const ExactBox& box, const Eigen::Vector3d& origin_in_box,
                             const Eigen::Vector3d& direction, int axis);

/// One face of a box prepared for entryThroughFaces: what the entry through it needs from the
/// box and the rays' common origin.
struct BoxFaceEntry {
  /// The box's axis the face lies across, its column of axes and its half extent along it.
  Eigen::Vector3d axis_direction = Eigen::Vector3d::UnitX();
  double half_extent = 0.0;
  /// originInBox(...)[axis]: the origin's coordinate along that axis.
  double origin_along_axis = 0.0;
  int axis = 0;
  bool axis_aligned = false;
  /// The normals rayMeetsBox reports for a ray running down and up the axis, as floats.
  float normal_running_down[3] = {0.0f, 0.0f, 0.0f};
  float normal_running_up[3] = {0.0f, 0.0f, 0.0f};
};

/// The face of `axis` of the box, for rays from the origin whose originInBox is `origin_in_box`.
BoxFaceEntry boxFaceEntry(const ExactBox& box, const Eigen::Vector3d& origin_in_box, int axis);

/// For each ray k of `count` (unit directions as float arrays) that enters its box through the
/// face faces[face_of_ray[k]]: the distance and normal rayMeetsBox reports, as floats, with the
/// same bits (entryThroughFace for many rays at once). A ray whose face index is negative is
/// skipped.
void entriesThroughFaces(const BoxFaceEntry* faces, const std::int32_t* face_of_ray,
                         const float* direction_x, const float* direction_y,
                         const float* direction_z, std::size_t count, float* distance,
                         float* normal_x, float* normal_y, float* normal_z);

/// True when the segment from `from` to `from + end_fraction * direction` crosses the box's
/// surface (a segment wholly inside the box crosses none, as with a mesh of its faces).
bool segmentCrossesBox(const ExactBox& box, const Eigen::Vector3d& from,
                       const Eigen::Vector3d& direction, double end_fraction);

}  // namespace corridor::sim::geometry
