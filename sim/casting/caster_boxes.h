#pragma once

#include <vector>

#include "sim/geometry/exact_box.h"
#include "sim/physics/world.h"

namespace corridor::sim::casting {

/// The world's solids as the casters' exact boxes, in the one order every caster breaks ties by:
/// the static solids first, then the moving ones (at their current Bullet poses), each group in
/// the world's order. On a tie in distance the lower box of this list is the hit.
struct CasterBoxes {
  /// Every box, static ones first.
  std::vector<geometry::ExactBox> boxes;
  /// How many of `boxes` are static: the rest move with the physics.
  int static_count = 0;
};

/// The world's boxes in the casters' order.
CasterBoxes casterBoxes(const physics::World& world);

/// The exact box of a moving solid at its current pose.
geometry::ExactBox movedBox(const physics::World& world, const geometry::ExactBox& box);

}  // namespace corridor::sim::casting
