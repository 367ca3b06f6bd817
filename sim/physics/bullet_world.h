#pragma once
// Internal to corridor_sim: the Bullet objects behind sim::World, shared with sim::Pioneer.

#include <btBulletDynamicsCommon.h>

#include <memory>
#include <string>
#include <vector>

#include "sim/physics/world.h"

namespace corridor::sim::physics {

/// Converts between Eigen (double) and Bullet (float in Debian's build).
inline btVector3 toBullet(const Eigen::Vector3d& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}
inline Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Isometry3d toEigen(const btTransform& t);

/// Owns the Bullet world and every shape and body in it. Bodies carry their id in userIndex.
struct World::Impl {
  spec::WorldSpec spec;
  PhysicsParams physics;
  std::vector<Solid> solids;
  double time_s = 0.0;

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &collision_config};

  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;  // index == body id
  std::vector<std::unique_ptr<btTypedConstraint>> constraints;
  std::vector<std::string> names;
  std::vector<StepContact> step_contacts;

  Impl(const spec::WorldSpec& s, const PhysicsParams& p);
  ~Impl();

  /// Adds a rigid body under `name` and returns its id. Static when mass is zero.
  int addBody(const std::string& name, std::unique_ptr<btCollisionShape> shape,
              const btTransform& pose, double mass_kg, double friction);
  /// Adds a constraint owned by the world; collisions between the linked bodies are disabled.
  btTypedConstraint* addConstraint(std::unique_ptr<btTypedConstraint> constraint);
  void gatherContacts();
};

}  // namespace corridor::sim::physics
