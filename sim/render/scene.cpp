#include "sim/render/scene.h"

#include <Eigen/Geometry>

#include "sim/casting/kinect_environment.h"
#include "sim/experiment/trial.h"

namespace corridor::sim::render {

namespace {

SceneSolid sceneSolid(const physics::Solid& solid) {
  SceneSolid s;
  s.name = solid.name;
  s.kind = solid.kind;
  s.pose_world = Eigen::Translation3d(solid.center_m) *
                 Eigen::AngleAxisd(solid.yaw_rad, Eigen::Vector3d::UnitZ());
  s.half_extents_m = solid.half_extents_m;
  return s;
}

// Sutherland-Hodgman against one half-plane {p : a.dot(p) <= b}.
std::vector<Eigen::Vector2d> clipHalfPlane(const std::vector<Eigen::Vector2d>& polygon,
                                           const Eigen::Vector2d& a, double b) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& p = polygon[i];
    const Eigen::Vector2d& q = polygon[(i + 1) % polygon.size()];
    const double dp = a.dot(p) - b;
    const double dq = a.dot(q) - b;
    if (dp <= 0.0) out.push_back(p);
    if ((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0))
      out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return out;
}

}  // namespace

Scene sceneOfWorld(const spec::WorldSpec& world, const sensors::Lighting& lighting) {
  Scene scene;
  scene.world = world;
  scene.lighting = lighting;
  for (const physics::Solid& solid : physics::buildCorridorSolids(world))
    scene.solids.push_back(sceneSolid(solid));
  return scene;
}

Scene sceneOfTrial(const experiment::Trial& trial) {
  Scene scene;
  const physics::World& world = trial.world();
  scene.world = world.spec();
  scene.lighting = trial.lighting();
  scene.reference_y_m = trial.referenceLineY();
  scene.time_s = trial.time();
  const auto& solids = world.solids();
  for (std::size_t id = 0; id < solids.size(); ++id) {
    SceneSolid s = sceneSolid(solids[id]);
    // Bodies keep their solid's order, so the id is the index; pushed boxes have moved.
    s.pose_world = world.bodyPose(static_cast<int>(id));
    scene.solids.push_back(std::move(s));
  }
  scene.robot = SceneRobot{trial.robot().baseTransform(), trial.robot().spec()};
  return scene;
}

std::vector<std::vector<Eigen::Vector2d>> sunlitFloorPatches(const spec::WorldSpec& world,
                                                             const sensors::Lighting& lighting) {
  std::vector<std::vector<Eigen::Vector2d>> patches;
  if (!lighting.sun || lighting.sun_irradiance_w_m2 <= 0.0) return patches;
  const Eigen::Vector3d to_sun = lighting.sunDirection();
  if (to_sun.z() <= 1e-6) return patches;
  const double half_width = 0.5 * world.corridor.width_m;
  for (const auto& opening : casting::windowOpenings(world)) {
    if (to_sun.dot(opening.outward) <= 0.0) continue;
    // Each corner of the opening, followed back along the sun's rays down to the floor.
    const Eigen::Vector3d corners[4] = {opening.corner, opening.corner + opening.edge_a,
                                        opening.corner + opening.edge_a + opening.edge_b,
                                        opening.corner + opening.edge_b};
    std::vector<Eigen::Vector2d> polygon;
    for (const auto& c : corners) {
      const Eigen::Vector3d p = c - to_sun * (c.z() / to_sun.z());
      polygon.emplace_back(p.x(), p.y());
    }
    polygon = clipHalfPlane(polygon, {0.0, 1.0}, half_width);
    polygon = clipHalfPlane(polygon, {0.0, -1.0}, half_width);
    polygon = clipHalfPlane(polygon, {1.0, 0.0}, world.corridor.length_m);
    polygon = clipHalfPlane(polygon, {-1.0, 0.0}, 0.0);
    if (polygon.size() >= 3) patches.push_back(std::move(polygon));
  }
  return patches;
}

}  // namespace corridor::sim::render
