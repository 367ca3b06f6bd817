#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "sim/physics/corridor_solids.h"

namespace corridor::sim::physics {

/// The pose of a solid as built (before any physics moved it).
Eigen::Isometry3d solidPose(const Solid& solid);

/// Appends a box's 8 corners (transformed by `pose`) and its 12 triangles, wound so that their
/// normals point out of the box. Triangle t of the box belongs to face t / 2.
void appendBoxMesh(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half_extents,
                   std::vector<Eigen::Vector3f>& vertices,
                   std::vector<std::array<std::uint32_t, 3>>& triangles);

/// Triangles per box mesh.
inline constexpr int kBoxTriangles = 12;

}  // namespace corridor::sim::physics
