#pragma once

#include <Eigen/Core>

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

/// True when the segment from `from` to `from + end_fraction * direction` crosses the box's
/// surface (a segment wholly inside the box crosses none, as with a mesh of its faces).
bool segmentCrossesBox(const ExactBox& box, const Eigen::Vector3d& from,
                       const Eigen::Vector3d& direction, double end_fraction);

}  // namespace corridor::sim::geometry
