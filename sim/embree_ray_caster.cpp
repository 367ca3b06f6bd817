#include "sim/embree_ray_caster.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/solid_mesh.h"

namespace corridor::sim {

namespace {
constexpr int kTile = 4;  // 4x4 pixels: one 16-ray packet
// Segments stop this fraction short of their end so the target surface itself does not count.
constexpr float kSegmentEndFraction = 1.0f - 1e-4f;
}  // namespace

struct EmbreeRayCaster::Impl {
  const World& world;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<int> static_solid_of_box;  // static mesh: triangle / 12 -> body id
  struct MovingBox {
    int body_id;
    unsigned geom_id;
    RTCGeometry geometry;
    Eigen::Vector3d half_extents;
    Eigen::Isometry3d pose;
  };
  std::vector<MovingBox> moving;
  std::vector<int> body_of_geometry;  // geomID -> body id for moving boxes (-1: static mesh)
  // Reused by sync(): a moved box's mesh.
  std::vector<Eigen::Vector3f> box_vertices;
  std::vector<std::array<std::uint32_t, 3>> box_triangles;

  explicit Impl(const World& w) : world(w) {
    device = rtcNewDevice("threads=1");
    if (device == nullptr) throw std::runtime_error("Embree: cannot create a device");
    scene = rtcNewScene(device);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);

    std::vector<Eigen::Vector3f> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    const auto& solids = world.solids();
    for (std::size_t id = 0; id < solids.size(); ++id) {
      const Solid& s = solids[id];
      if (s.mass_kg > 0.0) continue;
      appendBoxMesh(solidPose(s), s.half_extents_m, vertices, triangles);
      static_solid_of_box.push_back(static_cast<int>(id));
    }
    const unsigned static_id = attachMesh(vertices, triangles, RTC_BUILD_QUALITY_HIGH);
    body_of_geometry.resize(static_id + 1, -1);

    for (std::size_t id = 0; id < solids.size(); ++id) {
      const Solid& s = solids[id];
      if (s.mass_kg <= 0.0) continue;
      vertices.clear();
      triangles.clear();
      const Eigen::Isometry3d pose = world.bodyPose(static_cast<int>(id));
      appendBoxMesh(pose, s.half_extents_m, vertices, triangles);
      const unsigned geom_id = attachMesh(vertices, triangles, RTC_BUILD_QUALITY_LOW);
      if (body_of_geometry.size() <= geom_id) body_of_geometry.resize(geom_id + 1, -1);
      body_of_geometry[geom_id] = static_cast<int>(id);
      moving.push_back(
          {static_cast<int>(id), geom_id, rtcGetGeometry(scene, geom_id), s.half_extents_m, pose});
    }
    rtcCommitScene(scene);
  }

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  unsigned attachMesh(const std::vector<Eigen::Vector3f>& vertices,
                      const std::vector<std::array<std::uint32_t, 3>>& triangles,
                      RTCBuildQuality quality) {
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          vertices.size()));
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      v[3 * i] = vertices[i].x();
      v[3 * i + 1] = vertices[i].y();
      v[3 * i + 2] = vertices[i].z();
    }
    auto* t = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0,
                                                             RTC_FORMAT_UINT3, 3 * sizeof(unsigned),
                                                             triangles.size()));
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      t[3 * i] = triangles[i][0];
      t[3 * i + 1] = triangles[i][1];
      t[3 * i + 2] = triangles[i][2];
    }
    rtcSetGeometryBuildQuality(geometry, quality);
    rtcCommitGeometry(geometry);
    const unsigned id = rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);  // the scene holds it
    return id;
  }

  int bodyOf(unsigned geom_id, unsigned prim_id) const {
    const int moving_body = body_of_geometry[geom_id];
    if (moving_body >= 0) return moving_body;
    return static_solid_of_box[prim_id / kBoxTriangles];
  }
};

EmbreeRayCaster::EmbreeRayCaster(const World& world) : impl_(std::make_unique<Impl>(world)) {}
EmbreeRayCaster::~EmbreeRayCaster() = default;

void EmbreeRayCaster::sync() {
  bool changed = false;
  auto& vertices = impl_->box_vertices;
  auto& triangles = impl_->box_triangles;
  for (auto& box : impl_->moving) {
    const Eigen::Isometry3d pose = impl_->world.bodyPose(box.body_id);
    if (pose.matrix() == box.pose.matrix()) continue;
    box.pose = pose;
    vertices.clear();
    triangles.clear();
    appendBoxMesh(pose, box.half_extents, vertices, triangles);
    auto* v =
        static_cast<float*>(rtcGetGeometryBufferData(box.geometry, RTC_BUFFER_TYPE_VERTEX, 0));
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      v[3 * i] = vertices[i].x();
      v[3 * i + 1] = vertices[i].y();
      v[3 * i + 2] = vertices[i].z();
    }
    rtcUpdateGeometryBuffer(box.geometry, RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(box.geometry);
    changed = true;
  }
  if (changed) rtcCommitScene(impl_->scene);
}

void EmbreeRayCaster::castRows(const Eigen::Vector3f& origin,
                               const std::vector<Eigen::Vector3f>& directions, int width,
                               int row_begin, int row_end, std::vector<sensors::RayHit>& hits) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRayHit16 packet;
  alignas(64) int valid[16];
  int pixel[16];
  // Fields that are the same for every ray of every packet.
  for (int k = 0; k < 16; ++k) {
    packet.ray.org_x[k] = origin.x();
    packet.ray.org_y[k] = origin.y();
    packet.ray.org_z[k] = origin.z();
    packet.ray.time[k] = 0.0f;
    packet.ray.mask[k] = 0xFFFFFFFFu;
    packet.ray.id[k] = static_cast<unsigned>(k);
    packet.ray.flags[k] = 0;
  }
  alignas(64) float scale[16];
  std::memset(&packet.hit, 0, sizeof(packet.hit));  // lanes that miss keep defined normals
  for (int v0 = row_begin; v0 < row_end; v0 += kTile) {
    for (int u0 = 0; u0 < width; u0 += kTile) {
      const bool full_tile = u0 + kTile <= width && v0 + kTile <= row_end;
      for (int k = 0; k < 16; ++k) {
        const int u = u0 + k % kTile;
        const int v = v0 + k / kTile;
        const bool inside = full_tile || (u < width && v < row_end);
        valid[k] = inside ? -1 : 0;
        pixel[k] = inside ? v * width + u : -1;
        const Eigen::Vector3f& d = directions[static_cast<std::size_t>(inside ? pixel[k] : 0)];
        packet.ray.dir_x[k] = d.x();
        packet.ray.dir_y[k] = d.y();
        packet.ray.dir_z[k] = d.z();
        packet.ray.tnear[k] = 0.0f;
        packet.ray.tfar[k] = std::numeric_limits<float>::infinity();
        packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
        packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, impl_->scene, &context, &packet);
      // Unit normals facing back along the rays, for all lanes at once (the packet is SoA).
      for (int k = 0; k < 16; ++k) {
        const float nx = packet.hit.Ng_x[k], ny = packet.hit.Ng_y[k], nz = packet.hit.Ng_z[k];
        const float facing =
            nx * packet.ray.dir_x[k] + ny * packet.ray.dir_y[k] + nz * packet.ray.dir_z[k];
        scale[k] = (facing > 0.0f ? -1.0f : 1.0f) / std::sqrt(nx * nx + ny * ny + nz * nz);
      }
      for (int k = 0; k < 16; ++k) {
        if (pixel[k] < 0) continue;
        sensors::RayHit& out = hits[static_cast<std::size_t>(pixel[k])];
        if (packet.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
          out = sensors::RayHit{};
          continue;
        }
        out.distance_m = packet.ray.tfar[k];
        out.normal[0] = packet.hit.Ng_x[k] * scale[k];
        out.normal[1] = packet.hit.Ng_y[k] * scale[k];
        out.normal[2] = packet.hit.Ng_z[k] * scale[k];
        out.surface_id = impl_->bodyOf(packet.hit.geomID[k], packet.hit.primID[k]);
      }
    }
  }
}

void EmbreeRayCaster::occluded(const std::vector<sensors::Segment>& segments,
                               std::vector<std::uint8_t>& blocked) {
  blocked.resize(segments.size());
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) RTCRay16 packet;
  alignas(64) int valid[16];
  for (std::size_t base = 0; base < segments.size(); base += 16) {
    for (int k = 0; k < 16; ++k) {
      const std::size_t i = base + static_cast<std::size_t>(k);
      const bool inside = i < segments.size();
      valid[k] = inside ? -1 : 0;
      const sensors::Segment& s = inside ? segments[i] : segments[base];
      const Eigen::Vector3f d = s.to - s.from;
      packet.org_x[k] = s.from.x();
      packet.org_y[k] = s.from.y();
      packet.org_z[k] = s.from.z();
      packet.dir_x[k] = d.x();
      packet.dir_y[k] = d.y();
      packet.dir_z[k] = d.z();
      packet.tnear[k] = 0.0f;
      packet.tfar[k] = kSegmentEndFraction;
      packet.time[k] = 0.0f;
      packet.mask[k] = 0xFFFFFFFFu;
      packet.id[k] = static_cast<unsigned>(k);
      packet.flags[k] = 0;
    }
    rtcOccluded16(valid, impl_->scene, &context, &packet);
    for (int k = 0; k < 16 && base + static_cast<std::size_t>(k) < segments.size(); ++k) {
      // Embree marks an occluded ray by setting tfar to -inf.
      blocked[base + static_cast<std::size_t>(k)] = packet.tfar[k] < 0.0f ? 1 : 0;
    }
  }
}

}  // namespace corridor::sim
