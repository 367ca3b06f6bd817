// The casters' reference answer, worked out by brute force: for each ray, the nearest exact hit
// over every box of the world (sim/geometry/exact_box), the lower box on a tie.
#pragma once

#include <limits>
#include <vector>

#include "sensors/hit_image.h"
#include "sensors/ray_directions.h"
#include "sim/geometry/exact_box.h"
#include "sim/physics/solid_mesh.h"
#include "sim/physics/world.h"

namespace corridor::sim::testing {

/// The world's boxes in the casters' order: static solids first, then the moving ones at their
/// current Bullet poses.
inline std::vector<geometry::ExactBox> worldBoxes(const physics::World& world) {
  std::vector<geometry::ExactBox> boxes;
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t id = 0; id < world.solids().size(); ++id) {
      const physics::Solid& s = world.solids()[id];
      if ((s.mass_kg > 0.0) != (pass == 1)) continue;
      const Eigen::Isometry3d pose =
          pass == 0 ? physics::solidPose(s) : world.bodyPose(static_cast<int>(id));
      boxes.push_back({pose.linear(), pose.translation(), s.half_extents_m, static_cast<int>(id)});
    }
  }
  return boxes;
}

/// The index of the box the ray meets first (the lower on a tie), or -1; its hit in `nearest`.
inline int nearestExactBox(const std::vector<geometry::ExactBox>& boxes,
                           const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                           geometry::ExactBoxHit& nearest) {
  int best = -1;
  nearest.distance = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    geometry::ExactBoxHit hit;
    if (geometry::rayMeetsBox(boxes[b], origin, direction, hit) &&
        hit.distance < nearest.distance) {
      nearest = hit;
      best = static_cast<int>(b);
    }
  }
  return best;
}

/// Every ray's nearest exact hit, as a caster writes it.
inline sensors::HitImage exactHitImage(const std::vector<geometry::ExactBox>& boxes,
                                       const Eigen::Vector3f& origin,
                                       const sensors::RayDirections& rays) {
  sensors::HitImage image;
  image.resize(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    geometry::ExactBoxHit hit;
    const int box = nearestExactBox(boxes, origin.cast<double>(),
                                    Eigen::Vector3d(rays.x[i], rays.y[i], rays.z[i]), hit);
    if (box < 0) {
      image.setMiss(i);
      continue;
    }
    image.setHit(i, static_cast<float>(hit.distance), static_cast<float>(hit.normal.x()),
                 static_cast<float>(hit.normal.y()), static_cast<float>(hit.normal.z()),
                 boxes[static_cast<std::size_t>(box)].body_id);
  }
  return image;
}

}  // namespace corridor::sim::testing
