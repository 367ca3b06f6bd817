#include "sim/casting/caster_boxes.h"

#include "sim/physics/solid_mesh.h"

namespace corridor::sim::casting {

namespace {

geometry::ExactBox exactBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half_extents,
                            int body) {
  return geometry::makeExactBox(pose.linear(), pose.translation(), half_extents, body);
}

}  // namespace

CasterBoxes casterBoxes(const physics::World& world) {
  CasterBoxes out;
  const auto& solids = world.solids();
  for (std::size_t id = 0; id < solids.size(); ++id) {
    const physics::Solid& s = solids[id];
    if (s.mass_kg > 0.0) continue;
    out.boxes.push_back(exactBox(physics::solidPose(s), s.half_extents_m, static_cast<int>(id)));
  }
  out.static_count = static_cast<int>(out.boxes.size());
  for (std::size_t id = 0; id < solids.size(); ++id) {
    const physics::Solid& s = solids[id];
    if (s.mass_kg <= 0.0) continue;
    out.boxes.push_back(
        exactBox(world.bodyPose(static_cast<int>(id)), s.half_extents_m, static_cast<int>(id)));
  }
  return out;
}

geometry::ExactBox movedBox(const physics::World& world, const geometry::ExactBox& box) {
  return exactBox(world.bodyPose(box.body_id), box.half_extents, box.body_id);
}

}  // namespace corridor::sim::casting
