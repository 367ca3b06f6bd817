#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "sim/physics/corridor_solids.h"
#include "sim/spec/world_spec.h"

namespace corridor::sim::physics {

/// Settings of the physics engine, the same for every world.
struct PhysicsParams {
  double dt_s = 1.0 / 240.0;  ///< fixed step
  double gravity_mps2 = 9.81;
  int solver_iterations = 20;
  double floor_friction = 0.9;
  double wall_friction = 0.5;
  double box_friction = 0.6;

  /// Throws std::invalid_argument naming the field and the bad value.
  void validate() const;
};

/// A body in contact with another during the last step.
struct StepContact {
  int body_a = -1;  ///< body ids (see World::bodyName)
  int body_b = -1;
  double impulse_ns = 0.0;     ///< summed normal impulse over the contact points
  double penetration_m = 0.0;  ///< deepest overlap, positive
};

/// A Bullet dynamics world built from a world spec: one static body per solid (boxes with a mass
/// are dynamic), each with its name. Single-threaded and deterministic: the same calls give the
/// same states bit for bit.
class World {
 public:
  /// Builds the Bullet world; `spec` must come from loadWorldSpec (it is copied).
  explicit World(const spec::WorldSpec& spec, const PhysicsParams& physics = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  [[nodiscard]] const spec::WorldSpec& spec() const;
  [[nodiscard]] const PhysicsParams& physics() const;
  /// The solids the world was built from, in body-id order (robot parts come after them).
  [[nodiscard]] const std::vector<Solid>& solids() const;

  /// Advances the physics by one fixed step and gathers the contacts of that step.
  void step();
  /// Simulated time since construction.
  [[nodiscard]] double time() const;

  /// Number of named bodies (solids and any robot parts added since).
  [[nodiscard]] int bodyCount() const;
  /// The name of a body id; throws std::out_of_range for a bad id.
  [[nodiscard]] const std::string& bodyName(int body_id) const;
  /// The id of the body called `name`, or -1.
  [[nodiscard]] int findBody(const std::string& name) const;
  /// The current pose of a body (boxes move when pushed).
  [[nodiscard]] Eigen::Isometry3d bodyPose(int body_id) const;
  /// Contacts of the last step (reused storage: copy what you keep).
  [[nodiscard]] const std::vector<StepContact>& stepContacts() const;

  /// Internal state for other sim/ classes (defined in sim/bullet_world.h).
  struct Impl;
  [[nodiscard]] Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace corridor::sim::physics
