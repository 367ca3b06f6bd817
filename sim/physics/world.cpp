#include "sim/physics/world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/physics/bullet_world.h"

namespace corridor::sim::physics {

namespace {
// Bullet keeps a margin inside every convex shape; thin skirting boards need a smaller one.
constexpr double kMaxMarginM = 0.01;
// Points closer than this count as touching.
constexpr double kTouchDistanceM = 1e-3;
}  // namespace

void PhysicsParams::validate() const {
  auto fail = [](const char* field, double value) {
    throw std::invalid_argument(std::string(field) + ": out of range, got " +
                                std::to_string(value));
  };
  if (!(dt_s > 0.0 && dt_s <= 0.02)) fail("dt_s", dt_s);
  if (!(gravity_mps2 >= 0.0 && std::isfinite(gravity_mps2))) fail("gravity_mps2", gravity_mps2);
  if (solver_iterations < 1 || solver_iterations > 1000)
    fail("solver_iterations", solver_iterations);
  for (const double f : {floor_friction, wall_friction, box_friction}) {
    if (!(f >= 0.0 && f <= 5.0)) fail("friction", f);
  }
}

Eigen::Isometry3d toEigen(const btTransform& t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const btMatrix3x3& r = t.getBasis();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) pose.linear()(i, j) = r[i][j];
  }
  pose.translation() = toEigen(t.getOrigin());
  return pose;
}

World::Impl::Impl(const spec::WorldSpec& s, const PhysicsParams& p) : spec(s), physics(p) {
  physics.validate();
  dynamics.setGravity(btVector3(0, 0, static_cast<btScalar>(-physics.gravity_mps2)));
  dynamics.getSolverInfo().m_numIterations = physics.solver_iterations;
  solids = buildCorridorSolids(spec);
  for (const auto& solid : solids) {
    auto shape = std::make_unique<btBoxShape>(toBullet(solid.half_extents_m));
    const double thinnest = solid.half_extents_m.minCoeff();
    shape->setMargin(static_cast<btScalar>(std::min(kMaxMarginM, 0.4 * thinnest)));
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(toBullet(solid.center_m));
    pose.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(solid.yaw_rad)));
    const double friction = solid.kind == SolidKind::kFloor ? physics.floor_friction
                            : solid.kind == SolidKind::kBox ? physics.box_friction
                                                            : physics.wall_friction;
    addBody(solid.name, std::move(shape), pose, solid.mass_kg, friction);
  }
}

World::Impl::~Impl() {
  // Bullet holds raw pointers: remove constraints and bodies before they are freed.
  for (auto& c : constraints) dynamics.removeConstraint(c.get());
  for (auto& b : bodies) {
    dynamics.removeRigidBody(b.get());
    delete b->getMotionState();
  }
}

int World::Impl::addBody(const std::string& name, std::unique_ptr<btCollisionShape> shape,
                         const btTransform& pose, double mass_kg, double friction) {
  btVector3 inertia(0, 0, 0);
  if (mass_kg > 0.0) shape->calculateLocalInertia(static_cast<btScalar>(mass_kg), inertia);
  auto* motion = new btDefaultMotionState(pose);
  btRigidBody::btRigidBodyConstructionInfo info(static_cast<btScalar>(mass_kg), motion, shape.get(),
                                                inertia);
  info.m_friction = static_cast<btScalar>(friction);
  auto body = std::make_unique<btRigidBody>(info);
  const int id = static_cast<int>(bodies.size());
  body->setUserIndex(id);
  dynamics.addRigidBody(body.get());
  bodies.push_back(std::move(body));
  shapes.push_back(std::move(shape));
  names.push_back(name);
  return id;
}

btTypedConstraint* World::Impl::addConstraint(std::unique_ptr<btTypedConstraint> constraint) {
  dynamics.addConstraint(constraint.get(), /*disableCollisionsBetweenLinkedBodies=*/true);
  constraints.push_back(std::move(constraint));
  return constraints.back().get();
}

void World::Impl::gatherContacts() {
  step_contacts.clear();
  const int manifolds = dispatcher.getNumManifolds();
  for (int m = 0; m < manifolds; ++m) {
    const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
    StepContact contact;
    bool touching = false;
    for (int i = 0; i < manifold->getNumContacts(); ++i) {
      const btManifoldPoint& point = manifold->getContactPoint(i);
      if (point.getDistance() > kTouchDistanceM) continue;
      touching = true;
      contact.impulse_ns += point.getAppliedImpulse();
      contact.penetration_m =
          std::max(contact.penetration_m, -static_cast<double>(point.getDistance()));
    }
    if (!touching) continue;
    contact.body_a = manifold->getBody0()->getUserIndex();
    contact.body_b = manifold->getBody1()->getUserIndex();
    step_contacts.push_back(contact);
  }
}

World::World(const spec::WorldSpec& spec, const PhysicsParams& physics)
    : impl_(std::make_unique<Impl>(spec, physics)) {}

World::~World() = default;

const spec::WorldSpec& World::spec() const { return impl_->spec; }
const PhysicsParams& World::physics() const { return impl_->physics; }
const std::vector<Solid>& World::solids() const { return impl_->solids; }

void World::step() {
  // Fixed step, no sub-stepping: maxSubSteps = 0 makes Bullet take exactly dt.
  impl_->dynamics.stepSimulation(static_cast<btScalar>(impl_->physics.dt_s), 0);
  impl_->time_s += impl_->physics.dt_s;
  impl_->gatherContacts();
}

double World::time() const { return impl_->time_s; }
int World::bodyCount() const { return static_cast<int>(impl_->names.size()); }
const std::string& World::bodyName(int body_id) const { return impl_->names.at(body_id); }

int World::findBody(const std::string& name) const {
  const auto it = std::find(impl_->names.begin(), impl_->names.end(), name);
  return it == impl_->names.end() ? -1 : static_cast<int>(it - impl_->names.begin());
}

Eigen::Isometry3d World::bodyPose(int body_id) const {
  return toEigen(impl_->bodies.at(body_id)->getWorldTransform());
}

const std::vector<StepContact>& World::stepContacts() const { return impl_->step_contacts; }

}  // namespace corridor::sim::physics
