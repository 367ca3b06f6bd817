#pragma once

#include <memory>

#include "sensors/ray_caster.h"
#include "sim/physics/world.h"

namespace corridor::sim::casting {

/// The reference ray caster, on Bullet itself: btCollisionWorld::rayTestSingle against a
/// btBvhTriangleMeshShape of the static scene and one per box (at the box's Bullet pose). Slow,
/// and independent of Embree: tests compare the two. (Plain rayTest on box shapes is not used:
/// it returns metre-scale errors on a fraction of a percent of pixels.)
class BulletRayCaster final : public sensors::RayCaster {
 public:
  /// Builds the meshes from `world`'s solids; the world must outlive the caster.
  explicit BulletRayCaster(const physics::World& world);
  ~BulletRayCaster() override;
  BulletRayCaster(const BulletRayCaster&) = delete;
  BulletRayCaster& operator=(const BulletRayCaster&) = delete;

  void sync() override;
  void castRows(const Eigen::Vector3f& origin, const sensors::RayDirections& directions, int width,
                sensors::HitImage& hits) override;
  void occluded(const std::vector<sensors::Segment>& segments,
                std::vector<std::uint8_t>& blocked) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace corridor::sim::casting
