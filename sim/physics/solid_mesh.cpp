#include "sim/physics/solid_mesh.h"

namespace corridor::sim::physics {

Eigen::Isometry3d solidPose(const Solid& solid) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = solid.center_m;
  pose.linear() = Eigen::AngleAxisd(solid.yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
  return pose;
}

void appendBoxMesh(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half_extents,
                   std::vector<Eigen::Vector3f>& vertices,
                   std::vector<std::array<std::uint32_t, 3>>& triangles) {
  const auto base = static_cast<std::uint32_t>(vertices.size());
  // Corner k has x, y, z signs from bits 0, 1, 2 of k.
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d local((k & 1 ? 1 : -1) * half_extents.x(),
                                (k & 2 ? 1 : -1) * half_extents.y(),
                                (k & 4 ? 1 : -1) * half_extents.z());
    vertices.push_back((pose * local).cast<float>());
  }
  // Faces -x, +x, -y, +y, -z, +z, each as two counter-clockwise triangles seen from outside.
  static constexpr std::uint32_t kFaces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                                 {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : kFaces) {
    triangles.push_back({base + f[0], base + f[1], base + f[2]});
    triangles.push_back({base + f[0], base + f[2], base + f[3]});
  }
}

}  // namespace corridor::sim::physics
