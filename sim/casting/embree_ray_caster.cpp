#include "sim/casting/embree_ray_caster.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "sensors/kernel_paths.h"
#include "sim/casting/caster_boxes.h"
#include "sim/geometry/exact_box.h"
#include "sim/physics/solid_mesh.h"

namespace corridor::sim::casting {

namespace {
constexpr int kTile = 4;  // 4x4 pixels: one 16-ray packet
constexpr int kLanes = kTile * kTile;
constexpr int kStreamTiles = 16;  // tiles per rtcIntersectNM call
// Segments stop this fraction short of their end so the target surface itself does not count.
constexpr float kSegmentEndFraction = 1.0f - 1e-4f;
// Embree's meshes are the boxes grown by this much on every side. Embree only proposes
// candidates; each is decided by the exact test of sim/exact_box.h, so that no answer depends on
// the kernels Embree picks for the CPU (their float errors near an edge are about 1e-5 m in a
// 15 m corridor): any box a ray meets exactly, its grown mesh meets for certain, at least this
// much earlier along the ray.
constexpr double kCandidateGrowthM = 2e-4;

// The pixels of one tile: its first column and row, and how many of each lie inside the rows
// being cast (a tile at the image's right or bottom edge may be cut).
struct TileBounds {
  int u0, v0, columns, rows;
  [[nodiscard]] bool full() const { return columns == kTile && rows == kTile; }
};

// One packet's results by lane (lane = row * kTile + column within the tile).
struct TileHits {
  alignas(64) float distance[kLanes];
  alignas(64) float normal_x[kLanes];
  alignas(64) float normal_y[kLanes];
  alignas(64) float normal_z[kLanes];
  alignas(64) std::int32_t surface[kLanes];
};

// Puts the tile's rays into the packet and resets its per-ray state. A lane outside the tile's
// bounds takes the tile's first ray and is switched off (a stream call has no mask: Embree skips
// a ray whose tfar is below its tnear).
void loadTile(const sensors::RayDirections& directions, int width, const TileBounds& tile,
              RTCRayHit16& packet) {
  constexpr float kInfinity = std::numeric_limits<float>::infinity();
  if (tile.full()) {
    for (int r = 0; r < kTile; ++r) {
      const auto at = static_cast<std::size_t>(tile.v0 + r) * width + tile.u0;
      std::memcpy(packet.ray.dir_x + r * kTile, directions.x.data() + at, kTile * sizeof(float));
      std::memcpy(packet.ray.dir_y + r * kTile, directions.y.data() + at, kTile * sizeof(float));
      std::memcpy(packet.ray.dir_z + r * kTile, directions.z.data() + at, kTile * sizeof(float));
    }
    for (int k = 0; k < kLanes; ++k) packet.ray.tfar[k] = kInfinity;
  } else {
    for (int k = 0; k < kLanes; ++k) {
      const int column = k % kTile, row = k / kTile;
      const bool inside = column < tile.columns && row < tile.rows;
      const auto at = static_cast<std::size_t>(tile.v0 + (inside ? row : 0)) * width + tile.u0 +
                      (inside ? column : 0);
      packet.ray.dir_x[k] = directions.x[at];
      packet.ray.dir_y[k] = directions.y[at];
      packet.ray.dir_z[k] = directions.z[at];
      packet.ray.tfar[k] = inside ? kInfinity : -kInfinity;
    }
  }
  for (int k = 0; k < kLanes; ++k) {
    packet.ray.tnear[k] = 0.0f;
    packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
}

// The nearest exact hit of one ray of a call so far.
struct NearestHit {
  double distance = std::numeric_limits<double>::infinity();
  int box = -1;
  int last_tested = -1;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

// What the filters need: Embree hands them the context, which comes first, so they can reach the
// rest.
struct CastContext {
  RTCIntersectContext embree;
  const geometry::ExactBox* boxes = nullptr;
  const int* first_box_of_geometry = nullptr;
  NearestHit* nearest = nullptr;  // by ray id
};

int candidateBox(const CastContext& context, RTCHitN* hit, unsigned n, unsigned i) {
  return context.first_box_of_geometry[RTCHitN_geomID(hit, n, i)] +
         static_cast<int>(RTCHitN_primID(hit, n, i) / physics::kBoxTriangles);
}

Eigen::Vector3d rayOrigin(RTCRayN* ray, unsigned n, unsigned i) {
  return {RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i)};
}

Eigen::Vector3d rayDirection(RTCRayN* ray, unsigned n, unsigned i) {
  return {RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)};
}

// Intersection filter: tests each candidate box exactly and keeps the nearest exact hit (the
// lower box on a tie). A candidate nearer than that hit is rejected, so that Embree keeps looking;
// one at or beyond it is accepted with the ray cut back to it, which loses nothing: a box met
// exactly before the nearest hit is proposed before it too.
void keepNearestExactHit(const RTCFilterFunctionNArguments* args) {
  const auto& context = *reinterpret_cast<const CastContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    NearestHit& nearest = context.nearest[RTCRayN_id(args->ray, args->N, i)];
    const int box = candidateBox(context, args->hit, args->N, i);
    if (box != nearest.last_tested) {
      nearest.last_tested = box;
      geometry::ExactBoxHit hit;
      const bool nearer =
          geometry::rayMeetsBox(context.boxes[box], rayOrigin(args->ray, args->N, i),
                                rayDirection(args->ray, args->N, i), hit) &&
          (hit.distance < nearest.distance ||
           (hit.distance == nearest.distance && box < nearest.box));
      if (nearer) nearest = {hit.distance, box, box, hit.normal};
    }
    float& candidate_distance = RTCRayN_tfar(args->ray, args->N, i);
    if (nearest.distance <= candidate_distance) {
      candidate_distance = static_cast<float>(nearest.distance);
    } else {
      args->valid[i] = 0;
    }
  }
}

// Occlusion filter: a candidate blocks a segment only when the exact box's surface crosses it.
void blockOnExactCrossing(const RTCFilterFunctionNArguments* args) {
  const auto& context = *reinterpret_cast<const CastContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const geometry::ExactBox& box = context.boxes[candidateBox(context, args->hit, args->N, i)];
    if (!geometry::segmentCrossesBox(box, rayOrigin(args->ray, args->N, i),
                                     rayDirection(args->ray, args->N, i), kSegmentEndFraction)) {
      args->valid[i] = 0;
    }
  }
}

// A tile's results by lane from the nearest exact hits of its rays.
void readOutTile(const NearestHit* nearest, const geometry::ExactBox* boxes, TileHits& out) {
  for (int k = 0; k < kLanes; ++k) {
    const NearestHit& n = nearest[k];
    const bool hit = n.box >= 0;
    out.distance[k] = hit ? static_cast<float>(n.distance) : sensors::HitImage::kMissDistance;
    out.normal_x[k] = static_cast<float>(n.normal.x());
    out.normal_y[k] = static_cast<float>(n.normal.y());
    out.normal_z[k] = static_cast<float>(n.normal.z());
    out.surface[k] = hit ? boxes[n.box].body_id : -1;
  }
}

// Copies the tile's lanes that lie inside its bounds to their pixels.
void storeTile(const TileHits& tile_hits, int width, const TileBounds& tile,
               sensors::HitImage& hits) {
  for (int r = 0; r < tile.rows; ++r) {
    const auto at = static_cast<std::size_t>(tile.v0 + r) * width + tile.u0;
    const int lane = r * kTile;
    if (tile.columns == kTile) {  // whole rows of a tile: fixed-size copies, no library call
      std::memcpy(hits.distance_m.data() + at, tile_hits.distance + lane, sizeof(float) * kTile);
      std::memcpy(hits.normal_x.data() + at, tile_hits.normal_x + lane, sizeof(float) * kTile);
      std::memcpy(hits.normal_y.data() + at, tile_hits.normal_y + lane, sizeof(float) * kTile);
      std::memcpy(hits.normal_z.data() + at, tile_hits.normal_z + lane, sizeof(float) * kTile);
      std::memcpy(hits.surface_id.data() + at, tile_hits.surface + lane,
                  sizeof(std::int32_t) * kTile);
      continue;
    }
    for (int c = 0; c < tile.columns; ++c) {
      hits.setHit(at + c, tile_hits.distance[lane + c], tile_hits.normal_x[lane + c],
                  tile_hits.normal_y[lane + c], tile_hits.normal_z[lane + c],
                  tile_hits.surface[lane + c]);
    }
  }
}
}  // namespace

namespace {

// The pose a box was made from.
Eigen::Isometry3d poseOf(const geometry::ExactBox& box) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = box.axes;
  pose.translation() = box.center;
  return pose;
}

Eigen::Vector3d grown(const Eigen::Vector3d& half_extents) {
  return half_extents + Eigen::Vector3d::Constant(kCandidateGrowthM);
}

}  // namespace

struct EmbreeRayCaster::Impl {
  const physics::World& world;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  // Every box of every mesh: a hit on primitive p of geometry g is on box
  // boxes[first_box_of_geometry[g] + p / physics::kBoxTriangles].
  std::vector<geometry::ExactBox> boxes;
  std::vector<int> first_box_of_geometry;
  struct MovingBox {
    int box;
    RTCGeometry geometry;
    Eigen::Isometry3d pose;
  };
  std::vector<MovingBox> moving;
  // Reused by sync(): a moved box's mesh.
  std::vector<Eigen::Vector3f> box_vertices;
  std::vector<std::array<std::uint32_t, 3>> box_triangles;

  explicit Impl(const physics::World& w) : world(w) {
    const std::string config = "threads=1,isa=" + sensors::kernelPaths().embree_isa;
    device = rtcNewDevice(config.c_str());
    if (device == nullptr) throw std::runtime_error("Embree: cannot create a device");
    scene = rtcNewScene(device);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);

    CasterBoxes all = casterBoxes(world);
    boxes = std::move(all.boxes);
    std::vector<Eigen::Vector3f> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
    for (int b = 0; b < all.static_count; ++b) {
      physics::appendBoxMesh(poseOf(boxes[b]), grown(boxes[b].half_extents), vertices, triangles);
    }
    const unsigned static_id = attachMesh(vertices, triangles, RTC_BUILD_QUALITY_HIGH);
    first_box_of_geometry.resize(static_id + 1, 0);

    for (int b = all.static_count; b < static_cast<int>(boxes.size()); ++b) {
      vertices.clear();
      triangles.clear();
      const Eigen::Isometry3d pose = poseOf(boxes[b]);
      physics::appendBoxMesh(pose, grown(boxes[b].half_extents), vertices, triangles);
      const unsigned geom_id = attachMesh(vertices, triangles, RTC_BUILD_QUALITY_LOW);
      if (first_box_of_geometry.size() <= geom_id) first_box_of_geometry.resize(geom_id + 1, 0);
      first_box_of_geometry[geom_id] = b;
      moving.push_back({b, rtcGetGeometry(scene, geom_id), pose});
    }
    rtcCommitScene(scene);
  }

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  // A context for one call, whose filter decides every candidate exactly.
  CastContext context(RTCFilterFunctionN filter, NearestHit* nearest) const {
    CastContext c;
    rtcInitIntersectContext(&c.embree);
    c.embree.filter = filter;
    c.boxes = boxes.data();
    c.first_box_of_geometry = first_box_of_geometry.data();
    c.nearest = nearest;
    return c;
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
};

EmbreeRayCaster::EmbreeRayCaster(const physics::World& world)
    : impl_(std::make_unique<Impl>(world)) {}
EmbreeRayCaster::~EmbreeRayCaster() = default;

void EmbreeRayCaster::sync() {
  bool changed = false;
  auto& vertices = impl_->box_vertices;
  auto& triangles = impl_->box_triangles;
  for (auto& box : impl_->moving) {
    geometry::ExactBox& exact = impl_->boxes[static_cast<std::size_t>(box.box)];
    const Eigen::Isometry3d pose = impl_->world.bodyPose(exact.body_id);
    if (pose.matrix() == box.pose.matrix()) continue;
    box.pose = pose;
    exact = movedBox(impl_->world, exact);
    vertices.clear();
    triangles.clear();
    physics::appendBoxMesh(pose, grown(exact.half_extents), vertices, triangles);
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
                               const sensors::RayDirections& directions, int width,
                               sensors::HitImage& hits) {
  const int rows = width > 0 ? static_cast<int>(directions.size() / width) : 0;
  NearestHit nearest[kStreamTiles * kLanes];
  CastContext context = impl_->context(keepNearestExactHit, nearest);
  context.embree.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  // The tiles go to Embree as a coherent stream of packets, a chunk of a tile row per call: its
  // stream traversal takes a VGA frame's rays in ~10 % less time than one rtcIntersect16 call per
  // tile.
  alignas(64) RTCRayHit16 packets[kStreamTiles];
  for (RTCRayHit16& packet : packets) {
    // Fields that are the same for every ray of every packet.
    for (int k = 0; k < kLanes; ++k) {
      packet.ray.org_x[k] = origin.x();
      packet.ray.org_y[k] = origin.y();
      packet.ray.org_z[k] = origin.z();
      packet.ray.time[k] = 0.0f;
      packet.ray.mask[k] = 0xFFFFFFFFu;
      packet.ray.flags[k] = 0;
    }
  }
  for (int t = 0; t < kStreamTiles; ++t) {
    for (int k = 0; k < kLanes; ++k) packets[t].ray.id[k] = static_cast<unsigned>(t * kLanes + k);
  }
  TileHits tile;
  const int tiles_per_row = (width + kTile - 1) / kTile;
  for (int v0 = 0; v0 < rows; v0 += kTile) {
    for (int t0 = 0; t0 < tiles_per_row; t0 += kStreamTiles) {
      const int count = std::min(kStreamTiles, tiles_per_row - t0);
      auto bounds = [&](int t) {
        const int u0 = (t0 + t) * kTile;
        return TileBounds{u0, v0, std::min(kTile, width - u0), std::min(kTile, rows - v0)};
      };
      for (int t = 0; t < count; ++t) loadTile(directions, width, bounds(t), packets[t]);
      std::fill_n(nearest, count * kLanes, NearestHit{});
      rtcIntersectNM(impl_->scene, &context.embree, reinterpret_cast<RTCRayHitN*>(packets), kLanes,
                     static_cast<unsigned>(count), sizeof(RTCRayHit16));
      for (int t = 0; t < count; ++t) {
        readOutTile(nearest + t * kLanes, impl_->boxes.data(), tile);
        storeTile(tile, width, bounds(t), hits);
      }
    }
  }
}

void EmbreeRayCaster::occluded(const std::vector<sensors::Segment>& segments,
                               std::vector<std::uint8_t>& blocked) {
  blocked.resize(segments.size());
  CastContext context = impl_->context(blockOnExactCrossing, nullptr);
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
    rtcOccluded16(valid, impl_->scene, &context.embree, &packet);
    for (int k = 0; k < 16 && base + static_cast<std::size_t>(k) < segments.size(); ++k) {
      // Embree marks an occluded ray by setting tfar to -inf.
      blocked[base + static_cast<std::size_t>(k)] = packet.tfar[k] < 0.0f ? 1 : 0;
    }
  }
}

std::string embreeVersion() { return RTC_VERSION_STRING; }

}  // namespace corridor::sim::casting
