#include "sim/casting/raster_ray_caster.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sensors/vector_clones.h"
#include "sim/casting/caster_boxes.h"
#include "sim/casting/embree_ray_caster.h"
#include "sim/casting/raster_faces.h"

namespace corridor::sim::casting {

namespace {

// The codes of DepthBuffer::decided besides face indices (a pixel no face won is kMissed).
constexpr std::int32_t kMissed = -1;        // nothing is there
constexpr std::int32_t kTestTwoBoxes = -2;  // the exact test of the winner's box and the rival's
constexpr std::int32_t kScanEveryBox = -3;  // the exact test of every box

// The z-buffer of the rows being cast, per pixel: the trusted face nearest so far (its 1/z, depth
// band, index and box) and the two largest 1/z any other candidate may have (a face not nearer,
// or one whose edge band holds the ray), each raised by its band, with the box of the larger.
// 0 stands for nothing (1/z of infinity). A pixel is decided by its face when every rival lies
// behind the face's band, by the exact test of the two boxes when one rival does, and by the
// exact test of every box otherwise (see RasterRayCaster::Impl::resolve).
struct DepthBuffer {
  std::vector<float> inverse_z;
  std::vector<float> band;
  std::vector<std::int32_t> face;
  std::vector<std::int32_t> box;
  std::vector<float> rival;
  std::vector<std::int32_t> rival_box;
  std::vector<float> second_rival;
  // What resolve decides each pixel by: a face's index, or one of the codes below.
  std::vector<std::int32_t> decided;

  void reset(std::size_t pixels) {
    inverse_z.assign(pixels, 0.0f);
    band.assign(pixels, 0.0f);
    face.assign(pixels, kMissed);
    box.assign(pixels, -1);
    rival.assign(pixels, 0.0f);
    rival_box.assign(pixels, -1);
    second_rival.assign(pixels, 0.0f);
  }
};

// One per thread: bands cast their rows concurrently.
thread_local DepthBuffer t_buffer;

// The columns of row `y` whose rays may lie inside the face (edge functions above -kEdgeBand):
// the edges' thresholds on X turned into columns a pixel wider, within the face's bounds.
bool rowSpan(const RasterFace& face, const sensors::PinholeCamera& camera, const float* row_terms,
             int& first, int& last) {
  double lo = face.col_first, hi = face.col_last;
  for (int k = 0; k < 4; ++k) {
    const double a = face.a[k];
    if (a == 0.0) {
      if (!(row_terms[k] > -kEdgeBand)) return false;
      continue;
    }
    const double u =
        camera.intrinsics.fx_px * ((-kEdgeBand - row_terms[k]) / a) + camera.intrinsics.cx_px;
    if (a > 0.0) {
      lo = std::max(lo, std::floor(u) - 1.0);
    } else {
      hi = std::min(hi, std::ceil(u) + 1.0);
    }
  }
  if (!(lo <= hi)) return false;
  first = static_cast<int>(lo);
  last = static_cast<int>(hi);
  return true;
}

// One row's span of a face, drawn by drawSpan: the face's constants and the row's.
struct SpanInputs {
  float a[4];         // the edges' X coefficients
  float row_term[4];  // the edges' b Y + c for the row
  float p;            // 1/z = p X + row_depth
  float row_depth;
  float band;
  std::int32_t face;
  std::int32_t box;
};

// Draws one row's span of a face into the buffer (`at` is the row's first pixel). Branch-free, so
// that it vectorises (on the AVX2 and AVX-512 paths: baseline x86-64 has no blend, and GCC keeps
// the selects scalar there): every pixel of the span is read and written whether the face covers
// it. Each path does the same IEEE operations, so every path gives the same bits.
[[gnu::always_inline]] inline void drawSpanBody(const SpanInputs& in, const float* ray_x, int first,
                                                int last, DepthBuffer& buffer, std::size_t at) {
  float* __restrict inverse_z = buffer.inverse_z.data() + at;
  float* __restrict band = buffer.band.data() + at;
  std::int32_t* __restrict winner = buffer.face.data() + at;
  std::int32_t* __restrict winner_box = buffer.box.data() + at;
  float* __restrict rival = buffer.rival.data() + at;
  std::int32_t* __restrict rival_box = buffer.rival_box.data() + at;
  float* __restrict second_rival = buffer.second_rival.data() + at;
  const float* __restrict columns = ray_x;
  const float a0 = in.a[0], a1 = in.a[1], a2 = in.a[2], a3 = in.a[3];
  const float r0 = in.row_term[0], r1 = in.row_term[1], r2 = in.row_term[2], r3 = in.row_term[3];
  const float p = in.p, row_depth = in.row_depth, face_band = in.band;
  const std::int32_t face = in.face, box = in.box;
  const float lower = -kEdgeBand, upper = kEdgeBand;
#pragma omp simd
  for (int u = first; u <= last; ++u) {
    const float x = columns[u];
    const float old_z = inverse_z[u], old_band = band[u];
    const float old_rival = rival[u], old_second = second_rival[u];
    const std::int32_t old_face = winner[u], old_box = winner_box[u], old_rival_box = rival_box[u];
    const float e01 = std::min(a0 * x + r0, a1 * x + r1);
    const float e23 = std::min(a2 * x + r2, a3 * x + r3);
    const float e = std::min(e01, e23);
    const float z_inverse = p * x + row_depth;
    const bool candidate = e > lower;
    const bool nearer = (e > upper) & (z_inverse > old_z);
    // What stops being the nearest candidate: the old winner when the face is nearer, else the
    // face itself (nothing when the face does not cover the pixel).
    const float displaced = nearer ? old_z + old_band : z_inverse + face_band;
    const float loser = candidate ? displaced : 0.0f;
    const std::int32_t loser_box = nearer ? old_box : box;
    const bool largest = loser > old_rival;
    second_rival[u] = largest ? old_rival : std::max(old_second, loser);
    rival_box[u] = largest ? loser_box : old_rival_box;
    rival[u] = largest ? loser : old_rival;
    inverse_z[u] = nearer ? z_inverse : old_z;
    band[u] = nearer ? face_band : old_band;
    winner[u] = nearer ? face : old_face;
    winner_box[u] = nearer ? box : old_box;
  }
}
CORRIDOR_VECTOR_KERNEL(drawSpan,
                       (const SpanInputs& in, const float* ray_x, int first, int last,
                        DepthBuffer& buffer, std::size_t at),
                       (in, ray_x, first, last, buffer, at))

// What decides each pixel (DepthBuffer::decided): its face when no rival comes within the face's
// depth band, kTestTwoBoxes when one does, kScanEveryBox when two do or `everywhere` says so, and
// kMissed when nothing is there. Writes every pixel as a miss, but for the surface id of the
// pixels a face decides. Counts in `undecided` the pixels that need an exact test.
[[gnu::always_inline]] inline void classifyPixelsBody(DepthBuffer& buffer, std::int32_t everywhere,
                                                      const std::int32_t* face_body,
                                                      std::uint32_t face_count, std::size_t count,
                                                      sensors::HitImage& hits,
                                                      std::int32_t& undecided_out) {
  const float* __restrict inverse_z = buffer.inverse_z.data();
  const float* __restrict band = buffer.band.data();
  const float* __restrict rival = buffer.rival.data();
  const float* __restrict second_rival = buffer.second_rival.data();
  const std::int32_t* __restrict face = buffer.face.data();
  std::int32_t* __restrict decided = buffer.decided.data();
  float* __restrict distance = hits.distance_m.data();
  float* __restrict normal_x = hits.normal_x.data();
  float* __restrict normal_y = hits.normal_y.data();
  float* __restrict normal_z = hits.normal_z.data();
  std::int32_t* __restrict surface = hits.surface_id.data();
  std::int32_t undecided = 0;
#pragma omp simd reduction(+ : undecided)
  for (std::size_t i = 0; i < count; ++i) {
    const float reach = inverse_z[i] - band[i];
    const bool one_rival = (rival[i] > 0.0f) & (rival[i] >= reach);
    const bool two_rivals = (second_rival[i] > 0.0f) & (second_rival[i] >= reach);
    const std::int32_t by_rivals = two_rivals ? kScanEveryBox : kTestTwoBoxes;
    const std::int32_t code = everywhere != 0 ? everywhere : (one_rival ? by_rivals : face[i]);
    decided[i] = code;
    undecided += code < kMissed ? 1 : 0;
    distance[i] = sensors::HitImage::kMissDistance;
    normal_x[i] = 0.0f;
    normal_y[i] = 0.0f;
    normal_z[i] = 0.0f;
    // A code below 0 wraps to a large unsigned value, so one min sends it to face_body's trailing
    // -1 (a select in the index would keep the gather from vectorising).
    surface[i] = face_body[std::min(static_cast<std::uint32_t>(code), face_count)];
  }
  undecided_out = undecided;
}
CORRIDOR_VECTOR_KERNEL(classifyPixels,
                       (DepthBuffer & buffer, std::int32_t everywhere,
                        const std::int32_t* face_body, std::uint32_t face_count, std::size_t count,
                        sensors::HitImage& hits, std::int32_t& undecided_out),
                       (buffer, everywhere, face_body, face_count, count, hits, undecided_out))

}  // namespace

struct RasterRayCaster::Impl {
  const physics::World& world;
  EmbreeRayCaster embree;
  CasterBoxes boxes;
  // The prepared camera and what was worked out for it.
  sensors::PinholeCamera camera;
  std::vector<RasterFace> faces;
  std::vector<geometry::BoxFaceEntry> face_entries;  // by face
  std::vector<std::int32_t> face_body;         // by face: its box's body id; then -1 for no face
  std::vector<Eigen::Vector3d> origin_in_box;  // by box
  bool exact_everywhere = false;               // the camera is too close to a box to rasterise
  std::atomic<std::int64_t> pixels{0};
  std::atomic<std::int64_t> pair_tests{0};
  std::atomic<std::int64_t> exact_scans{0};

  explicit Impl(const physics::World& w) : world(w), embree(w), boxes(casterBoxes(w)) {}

  // Offers box b's exact hit: kept when nearer than `nearest` (whose box is `best`), so that boxes
  // offered in ascending order keep the lower box on a tie.
  void offer(int b, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, int& best,
             geometry::ExactBoxHit& nearest) const {
    geometry::ExactBoxHit hit;
    if (geometry::rayMeetsBox(boxes.boxes[static_cast<std::size_t>(b)], origin, direction, hit) &&
        hit.distance < nearest.distance) {
      nearest = hit;
      best = b;
    }
  }

  // The nearest exact hit over every box, the lower box on a tie: the exact answer.
  [[nodiscard]] int nearestExactHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                    geometry::ExactBoxHit& nearest) const {
    int best = -1;
    nearest.distance = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < boxes.boxes.size(); ++b) {
      offer(static_cast<int>(b), origin, direction, best, nearest);
    }
    return best;
  }

  void drawFaces(int row_begin, int row_end, DepthBuffer& buffer) const {
    const int w = camera.intrinsics.width;
    SpanInputs span;
    for (std::size_t f = 0; f < faces.size(); ++f) {
      const RasterFace& face = faces[f];
      const int first_row = std::max(face.row_first, row_begin);
      const int last_row = std::min(face.row_last, row_end - 1);
      std::copy(face.a, face.a + 4, span.a);
      span.p = face.p;
      span.band = face.depth_band;
      span.face = static_cast<std::int32_t>(f);
      span.box = face.box;
      for (int v = first_row; v <= last_row; ++v) {
        const float y = camera.ray_y[v];
        for (int k = 0; k < 4; ++k) span.row_term[k] = face.b[k] * y + face.c[k];
        span.row_depth = face.q * y + face.s;
        int first = 0, last = -1;
        if (!rowSpan(face, camera, span.row_term, first, last)) continue;
        drawSpan(span, camera.ray_x, first, last, buffer,
                 static_cast<std::size_t>(v - row_begin) * w);
      }
    }
  }

  // The nearer exact hit of two boxes (either may be -1, or both the same), the lower on a tie.
  [[nodiscard]] int nearerExactHit(int first, int second, const Eigen::Vector3d& origin,
                                   const Eigen::Vector3d& direction,
                                   geometry::ExactBoxHit& nearest) const {
    int best = -1;
    nearest.distance = std::numeric_limits<double>::infinity();
    const int lower = std::min(first, second), higher = std::max(first, second);
    if (lower >= 0) offer(lower, origin, direction, best, nearest);
    if (higher >= 0 && higher != lower) offer(higher, origin, direction, best, nearest);
    return best;
  }

  // Each pixel's hit: from its face where no rival comes within the face's depth band (the face
  // is surely the nearest, and where it is entered is known), from the exact test of the face's
  // box and the one rival where only that rival does (every other box surely lies behind), and
  // from the exact test of every box otherwise.
  void resolve(const sensors::RayDirections& rays, DepthBuffer& buffer, sensors::HitImage& hits,
               RasterFrameStats& stats) const {
    const std::size_t count = rays.size();
    buffer.decided.resize(count);
    const std::int32_t everywhere = exact_everywhere ? kScanEveryBox : 0;
    std::int32_t undecided = 0;
    classifyPixels(buffer, everywhere, face_body.data(), static_cast<std::uint32_t>(faces.size()),
                   count, hits, undecided);
    const std::vector<std::int32_t>& decided = buffer.decided;
    geometry::entriesThroughFaces(face_entries.data(), decided.data(), rays.x.data(), rays.y.data(),
                                  rays.z.data(), count, hits.distance_m.data(),
                                  hits.normal_x.data(), hits.normal_y.data(), hits.normal_z.data());
    const Eigen::Vector3d origin = camera.origin.cast<double>();
    for (std::size_t i = 0; i < count; ++i) {
      if (decided[i] >= kMissed) continue;  // decided by its face, or nothing there
      const Eigen::Vector3d direction(rays.x[i], rays.y[i], rays.z[i]);
      geometry::ExactBoxHit hit;
      int box = -1;
      if (decided[i] == kScanEveryBox) {
        ++stats.exact_scans;
        box = nearestExactHit(origin, direction, hit);
      } else {
        ++stats.pair_tests;
        box = nearerExactHit(buffer.box[i], buffer.rival_box[i], origin, direction, hit);
      }
      if (box >= 0) {
        hits.setHit(i, static_cast<float>(hit.distance), static_cast<float>(hit.normal.x()),
                    static_cast<float>(hit.normal.y()), static_cast<float>(hit.normal.z()),
                    boxes.boxes[static_cast<std::size_t>(box)].body_id);
      }
    }
  }
};

RasterRayCaster::RasterRayCaster(const physics::World& world)
    : impl_(std::make_unique<Impl>(world)) {}
RasterRayCaster::~RasterRayCaster() = default;

void RasterRayCaster::sync() {
  impl_->embree.sync();
  auto& boxes = impl_->boxes.boxes;
  for (std::size_t b = static_cast<std::size_t>(impl_->boxes.static_count); b < boxes.size(); ++b) {
    boxes[b] = movedBox(impl_->world, boxes[b]);
  }
}

void RasterRayCaster::castRows(const Eigen::Vector3f& origin,
                               const sensors::RayDirections& directions, int width,
                               sensors::HitImage& hits) {
  impl_->embree.castRows(origin, directions, width, hits);
}

void RasterRayCaster::prepareCamera(const sensors::PinholeCamera& camera) {
  Impl& impl = *impl_;
  impl.camera = camera;
  const Eigen::Vector3d origin = camera.origin.cast<double>();
  const auto& boxes = impl.boxes.boxes;
  impl.origin_in_box.resize(boxes.size());
  impl.exact_everywhere = false;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    impl.origin_in_box[b] = geometry::originInBox(boxes[b], origin);
    if (distanceToBox(boxes[b], origin) <= kNearestTrustedSurfaceM) impl.exact_everywhere = true;
  }
  impl.faces.clear();
  if (!impl.exact_everywhere) cameraFaces(boxes, camera, impl.faces);
  impl.face_entries.clear();
  impl.face_body.clear();
  for (const RasterFace& face : impl.faces) {
    const auto b = static_cast<std::size_t>(face.box);
    impl.face_entries.push_back(geometry::boxFaceEntry(boxes[b], impl.origin_in_box[b], face.axis));
    impl.face_body.push_back(boxes[b].body_id);
  }
  impl.face_body.push_back(-1);
  impl.pixels = 0;
  impl.pair_tests = 0;
  impl.exact_scans = 0;
}

void RasterRayCaster::castCameraRows(const sensors::PinholeCamera& camera, int row_begin,
                                     int row_end, const sensors::RayDirections& world_rays,
                                     sensors::HitImage& hits) {
  const Impl& impl = *impl_;
  if (camera.origin != impl.camera.origin ||
      camera.world_from_camera != impl.camera.world_from_camera ||
      camera.intrinsics.width != impl.camera.intrinsics.width ||
      camera.intrinsics.height != impl.camera.intrinsics.height) {
    throw std::logic_error("RasterRayCaster: castCameraRows for a camera that was not prepared");
  }
  DepthBuffer& buffer = t_buffer;
  buffer.reset(world_rays.size());
  impl.drawFaces(row_begin, row_end, buffer);
  RasterFrameStats stats;
  impl.resolve(world_rays, buffer, hits, stats);
  impl_->pixels += static_cast<std::int64_t>(world_rays.size());
  impl_->pair_tests += stats.pair_tests;
  impl_->exact_scans += stats.exact_scans;
}

void RasterRayCaster::occluded(const std::vector<sensors::Segment>& segments,
                               std::vector<std::uint8_t>& blocked) {
  impl_->embree.occluded(segments, blocked);
}

RasterFrameStats RasterRayCaster::lastFrameStats() const {
  return {impl_->pixels.load(), impl_->pair_tests.load(), impl_->exact_scans.load()};
}

}  // namespace corridor::sim::casting
