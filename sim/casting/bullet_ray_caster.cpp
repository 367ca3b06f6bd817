#include "sim/casting/bullet_ray_caster.h"

#include <btBulletDynamicsCommon.h>

#include <limits>

#include "sim/physics/bullet_world.h"
#include "sim/physics/solid_mesh.h"

namespace corridor::sim::casting {

namespace {

// Rays longer than this find nothing: far beyond the Kinect's 4 m.
constexpr float kMaxRayM = 30.0f;
constexpr float kSegmentEndFraction = 1.0f - 1e-4f;

// Keeps the closest hit and which triangle it was on.
struct ClosestTriangleCallback : btCollisionWorld::RayResultCallback {
  btVector3 normal{0, 0, 0};
  int triangle = -1;
  btScalar addSingleResult(btCollisionWorld::LocalRayResult& result,
                           bool normal_in_world) override {
    if (result.m_hitFraction >= m_closestHitFraction) return m_closestHitFraction;
    m_closestHitFraction = result.m_hitFraction;
    m_collisionObject = result.m_collisionObject;
    normal = normal_in_world
                 ? result.m_hitNormalLocal
                 : m_collisionObject->getWorldTransform().getBasis() * result.m_hitNormalLocal;
    triangle = result.m_localShapeInfo != nullptr ? result.m_localShapeInfo->m_triangleIndex : -1;
    return result.m_hitFraction;
  }
};

struct MeshBody {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::unique_ptr<btTriangleIndexVertexArray> arrays;
  std::unique_ptr<btBvhTriangleMeshShape> shape;
  btCollisionObject object;
  std::vector<int> body_of_box;  // triangle / 12 -> body id
  int moving_body = -1;          // for a box: its body id, posed each sync

  void build() {
    arrays = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(triangles.size()), reinterpret_cast<int*>(triangles.data()),
        static_cast<int>(3 * sizeof(std::uint32_t)), static_cast<int>(vertices.size()),
        reinterpret_cast<btScalar*>(vertices.data()), static_cast<int>(sizeof(Eigen::Vector3f)));
    shape = std::make_unique<btBvhTriangleMeshShape>(arrays.get(), true);
    object.setCollisionShape(shape.get());
  }
};

}  // namespace

static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(btScalar), "vertex layout shared with Bullet");

struct BulletRayCaster::Impl {
  const physics::World& world;
  std::vector<std::unique_ptr<MeshBody>> meshes;  // [0] static scene, then one per box

  explicit Impl(const physics::World& w) : world(w) {
    auto scene = std::make_unique<MeshBody>();
    const auto& solids = world.solids();
    for (std::size_t id = 0; id < solids.size(); ++id) {
      const physics::Solid& s = solids[id];
      if (s.mass_kg > 0.0) {
        auto box = std::make_unique<MeshBody>();
        physics::appendBoxMesh(Eigen::Isometry3d::Identity(), s.half_extents_m, box->vertices,
                               box->triangles);
        box->moving_body = static_cast<int>(id);
        box->build();
        meshes.push_back(std::move(box));
        continue;
      }
      physics::appendBoxMesh(physics::solidPose(s), s.half_extents_m, scene->vertices,
                             scene->triangles);
      scene->body_of_box.push_back(static_cast<int>(id));
    }
    scene->build();
    scene->object.setWorldTransform(btTransform::getIdentity());
    meshes.insert(meshes.begin(), std::move(scene));
  }

  // Closest hit along from + f (to - from), f in [0, 1]; returns false for none.
  bool cast(const btVector3& from, const btVector3& to, float& fraction, btVector3& normal,
            int& body) const {
    const btTransform from_t(btQuaternion::getIdentity(), from);
    const btTransform to_t(btQuaternion::getIdentity(), to);
    fraction = 1.0f;
    body = -1;
    for (const auto& mesh : meshes) {
      ClosestTriangleCallback callback;
      btCollisionWorld::rayTestSingle(from_t, to_t, &mesh->object, mesh->shape.get(),
                                      mesh->object.getWorldTransform(), callback);
      if (!callback.hasHit() || callback.m_closestHitFraction >= fraction) continue;
      fraction = callback.m_closestHitFraction;
      normal = callback.normal;
      body = mesh->moving_body >= 0 ? mesh->moving_body
                                    : mesh->body_of_box[static_cast<std::size_t>(
                                          callback.triangle / physics::kBoxTriangles)];
    }
    return body >= 0;
  }
};

BulletRayCaster::BulletRayCaster(const physics::World& world)
    : impl_(std::make_unique<Impl>(world)) {
  sync();
}
BulletRayCaster::~BulletRayCaster() = default;

void BulletRayCaster::sync() {
  for (auto& mesh : impl_->meshes) {
    if (mesh->moving_body < 0) continue;
    const Eigen::Isometry3d pose = impl_->world.bodyPose(mesh->moving_body);
    btTransform t;
    t.setOrigin(physics::toBullet(pose.translation()));
    btMatrix3x3 basis;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) basis[i][j] = static_cast<btScalar>(pose.linear()(i, j));
    }
    t.setBasis(basis);
    mesh->object.setWorldTransform(t);
  }
}

void BulletRayCaster::castRows(const Eigen::Vector3f& origin,
                               const sensors::RayDirections& directions, int /*width*/,
                               sensors::HitImage& hits) {
  const btVector3 from(origin.x(), origin.y(), origin.z());
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const btVector3 d(directions.x[i], directions.y[i], directions.z[i]);
    const btVector3 to = from + kMaxRayM * d;
    float fraction = 1.0f;
    btVector3 normal;
    int body = -1;
    if (!impl_->cast(from, to, fraction, normal, body)) {
      hits.setMiss(i);
      continue;
    }
    normal.normalize();
    if (normal.dot(d) > 0) normal = -normal;
    hits.setHit(i, fraction * kMaxRayM, normal.x(), normal.y(), normal.z(), body);
  }
}

void BulletRayCaster::occluded(const std::vector<sensors::Segment>& segments,
                               std::vector<std::uint8_t>& blocked) {
  blocked.resize(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const btVector3 from(segments[i].from.x(), segments[i].from.y(), segments[i].from.z());
    const btVector3 full(segments[i].to.x(), segments[i].to.y(), segments[i].to.z());
    const btVector3 to = from + kSegmentEndFraction * (full - from);
    float fraction = 1.0f;
    btVector3 normal;
    int body = -1;
    blocked[i] = impl_->cast(from, to, fraction, normal, body) ? 1 : 0;
  }
}

}  // namespace corridor::sim::casting
