#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace corridor::sim::geometry {

/// A footprint on the floor: a convex quadrilateral, corners in order (world x, y).
using Polygon = std::array<Eigen::Vector2d, 4>;

/// The rectangle of half extents (half_x, half_y) centred at `center`, turned by `yaw`.
[[nodiscard]] Polygon rectangle(const Eigen::Vector2d& center, double yaw, double half_x,
                                double half_y);

/// Distance between two convex quadrilaterals (separating-axis test, then edge distances);
/// 0 when they touch or overlap.
[[nodiscard]] double polygonDistance(const Polygon& a, const Polygon& b);

/// Whether a convex polygon (any number of corners, in order) and a convex quadrilateral touch or
/// overlap (separating-axis test). A polygon of fewer than three corners overlaps nothing.
[[nodiscard]] bool convexOverlap(const std::vector<Eigen::Vector2d>& a, const Polygon& b);

}  // namespace corridor::sim::geometry
