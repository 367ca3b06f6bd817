#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/spec/world_spec.h"

namespace corridor::sim::physics {

/// What a solid is, for reports, colours and the light model.
enum class SolidKind { kFloor, kWall, kSkirting, kBox, kPillar, kDoor };

/// Returns the lower-case name of a kind ("floor", "wall", ...).
const char* solidKindName(SolidKind kind);

/// One named box of the world, in world coordinates. Every surface of a corridor world is one of
/// these: the physics, the ray casters and the renderer all build from the same list.
struct Solid {
  std::string name;
  SolidKind kind = SolidKind::kWall;
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();  ///< in the solid's own axes
  double yaw_rad = 0.0;                                      ///< about world z
  double mass_kg = 0.0;                                      ///< zero: static
};

/// Cuts the corridor of `spec` into solids: floor, wall pieces around windows and door recesses,
/// the recess alcoves with their doors, pillars, skirting boards along every wall face at the
/// floor, and the boxes.
std::vector<Solid> buildCorridorSolids(const spec::WorldSpec& spec);

}  // namespace corridor::sim::physics
