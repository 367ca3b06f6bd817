#pragma once

#include <memory>
#include <string>

#include "sensors/ray_caster.h"
#include "sim/physics/world.h"

namespace corridor::sim::casting {

/// Embree 3 over triangle meshes of the world's solids: the z-buffer's caster of segments, and a
/// reference for its pixels. The static scene is one mesh; each box with a mass is its own mesh,
/// moved to its Bullet pose on sync(). Primary rays go in 16-ray packets over 4x4 pixel tiles.
/// The robot is not in the scene: it does not see itself.
class EmbreeRayCaster final : public sensors::RayCaster {
 public:
  /// Builds the scene from `world`'s solids; the world must outlive the caster.
  explicit EmbreeRayCaster(const physics::World& world);
  ~EmbreeRayCaster() override;
  EmbreeRayCaster(const EmbreeRayCaster&) = delete;
  EmbreeRayCaster& operator=(const EmbreeRayCaster&) = delete;

  void sync() override;
  void castRows(const Eigen::Vector3f& origin, const sensors::RayDirections& directions, int width,
                sensors::HitImage& hits) override;
  void occluded(const std::vector<sensors::Segment>& segments,
                std::vector<std::uint8_t>& blocked) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The version of the Embree library the caster is built with, e.g. "3.13.5" (a build's identity).
[[nodiscard]] std::string embreeVersion();

}  // namespace corridor::sim::casting
