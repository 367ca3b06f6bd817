#include "sensors/kinect_pixel_passes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "sensors/pixel_random.h"
#include "sensors/vector_clones.h"

namespace corridor::sensors {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr double kNaNDouble = std::numeric_limits<double>::quiet_NaN();

// Every pixel's arithmetic is unconditional and switched-off faults are neutral values (a product
// with 1.0f, a sum with 0.0f, a min or max with a bound are exact), so that the loops below have
// no branches and vectorise; each pass is built for several instruction sets (see
// vector_clones.h), all giving the same bits.

// The entry of a table of `size` entries that `value` (finite) falls in, `scale` entries per unit.
inline int tableEntry(float value, float scale, int size) {
  const float at = std::min(std::max(value * scale + 0.5f, 0.0f), static_cast<float>(size - 1));
  return static_cast<int>(at);
}

// The arrays of pass 1 as restrict pointers, each at its row's first pixel: no output overlaps an
// input, and saying so is what lets the compiler vectorise (it cannot version a loop with gathers
// for aliasing).
struct SourceTermArrays {
  const float* __restrict true_depth_m;
  const float* __restrict cos_incidence;
  const float* __restrict dot_counts;
  const float* __restrict background_counts;
  const std::uint8_t* __restrict shadowed;
  std::uint8_t* __restrict light_class;
  const float* __restrict angle_lateral_sigma_px;
  const float* __restrict angle_grazing_keep;
  const float* __restrict angle_axial_factor;
  float* __restrict lateral_sigma_px;
  float* __restrict keep_probability;
  float* __restrict noise_sigma_m;
};

// Pass 1 for one pixel whose four neighbours' true depths are given (a missing neighbour is
// passed as the pixel's own depth, which is never an edge). Loads are unconditional and the
// conditions bitwise, so that the compiler can turn the whole body into selects.
inline void sourceTermsOfPixel(SourceTermArrays a, int angle_count, SourceTermConstants c,
                               std::size_t i, float left, float right, float up, float down) {
  const float z = a.true_depth_m[i];
  const bool surface = !std::isnan(z);
  const float cos_theta = a.cos_incidence[i];
  const int k = std::min(
      std::max(static_cast<int>(cos_theta * static_cast<float>(angle_count - 1) + 0.5f), 0),
      angle_count - 1);
  const float grazing_keep = a.angle_grazing_keep[k];
  const float lateral_sigma = a.angle_lateral_sigma_px[k];
  const float axial_factor = a.angle_axial_factor[k];
  float keep = grazing_keep;
  const float jump = c.edge_jump_fraction * z;
  // A neighbour without depth is an edge too.
  const bool left_edge = !(std::abs(left - z) <= jump);
  const bool right_edge = !(std::abs(right - z) <= jump);
  const bool up_edge = !(std::abs(up - z) <= jump);
  const bool down_edge = !(std::abs(down - z) <= jump);
  const bool edge = left_edge | right_edge | up_edge | down_edge;
  keep *= edge ? c.edge_keep : 1.0f;
  // The IR camera (IrCamera::verdict, in float): the share of the window's dots below full
  // scale, whether enough are, and whether their pattern stands out of the noise.
  const float dot = a.dot_counts[i];
  const float background = a.background_counts[i];
  const float headroom = (c.full_scale_counts - background) / std::max(dot, 1e-6f);
  const float unsaturated = c.gamma_cdf[tableEntry(headroom, c.gamma_index_scale, c.table_size)];
  const float window_keep =
      c.window_keep[tableEntry(unsaturated, static_cast<float>(c.table_size - 1), c.table_size)];
  const float signal = c.gamma_mean * dot;
  const float noise =
      std::sqrt(c.read_variance + (background + signal) * c.inverse_electrons_per_count);
  const float snr = std::sqrt(c.window_dots * unsaturated) * signal / noise;
  const float detect = c.detect[tableEntry(snr, c.snr_index_scale, c.table_size)];
  keep *= std::max(window_keep * detect, c.contrast_keep_floor);
  const bool saturated = window_keep < 0.5f;
  const bool low_contrast = !saturated & (detect < 0.5f);
  const float clipped = std::max(std::min(signal, c.full_scale_counts - background), 0.0f);
  const float pattern_snr = c.sqrt_window_dots * clipped / noise;
  const bool hidden =
      (c.detect[tableEntry(pattern_snr, c.snr_index_scale, c.table_size)] < 0.5f) & c.light_fault;
  const auto light_loss = static_cast<std::uint8_t>(((surface & saturated) ? kSaturated : 0) |
                                                    ((surface & low_contrast) ? kLowContrast : 0) |
                                                    ((surface & hidden) ? kPatternHidden : 0));
  a.light_class[i] = static_cast<std::uint8_t>(a.light_class[i] | light_loss);
  const float sigma = std::min(nguyenAxialSigma(z, axial_factor), c.axial_sigma_cap);
  keep = a.shadowed[i] != 0 ? -1.0f : keep;
  a.lateral_sigma_px[i] = surface ? lateral_sigma : 0.0f;
  a.keep_probability[i] = surface ? keep : 0.0f;
  a.noise_sigma_m[i] = surface ? sigma : 0.0f;
}

}  // namespace

[[gnu::always_inline]] inline void worldRaysForRowsBody(const float* ray_x, const float* ray_y,
                                                        int width, int row_begin, int row_end,
                                                        const Eigen::Matrix3f& rotation,
                                                        float* camera_z, RayDirections& world) {
  const float* __restrict columns = ray_x;
  float* __restrict out_camera_z = camera_z;
  float* __restrict out_x = world.x.data();
  float* __restrict out_y = world.y.data();
  float* __restrict out_z = world.z.data();
  const float r00 = rotation(0, 0), r01 = rotation(0, 1), r02 = rotation(0, 2);
  const float r10 = rotation(1, 0), r11 = rotation(1, 1), r12 = rotation(1, 2);
  const float r20 = rotation(2, 0), r21 = rotation(2, 1), r22 = rotation(2, 2);
  for (int v = row_begin; v < row_end; ++v) {
    const float y = ray_y[v];
    const auto row = static_cast<std::size_t>(v - row_begin) * width;
#pragma omp simd
    for (int u = 0; u < width; ++u) {
      // unitCameraRay, spelt out so that it vectorises, then the rotation, in one pass: the
      // camera ray never leaves the registers.
      const float x = columns[u];
      const float norm = cameraRayNorm(x, y);
      const float cx = x / norm, cy = y / norm, cz = 1.0f / norm;
      out_camera_z[row + u] = cz;
      out_x[row + u] = r00 * cx + (r01 * cy + r02 * cz);
      out_y[row + u] = r10 * cx + (r11 * cy + r12 * cz);
      out_z[row + u] = r20 * cx + (r21 * cy + r22 * cz);
    }
  }
}
CORRIDOR_VECTOR_KERNEL(worldRaysForRows,
                       (const float* ray_x, const float* ray_y, int width, int row_begin,
                        int row_end, const Eigen::Matrix3f& rotation, float* camera_z,
                        RayDirections& world),
                       (ray_x, ray_y, width, row_begin, row_end, rotation, camera_z, world))

[[gnu::always_inline]] inline void surfaceTermsForPixelsBody(const SurfaceTermImages& in,
                                                             std::size_t begin, std::size_t end) {
  const float* __restrict distance = in.distance_m;
  const float* __restrict normal_x = in.normal_x;
  const float* __restrict normal_y = in.normal_y;
  const float* __restrict normal_z = in.normal_z;
  const std::int32_t* __restrict surface_id = in.surface_id;
  const float* __restrict camera_z = in.camera_z;
  const float* __restrict world_x = in.world_x;
  const float* __restrict world_y = in.world_y;
  const float* __restrict world_z = in.world_z;
  const float* __restrict by_surface = in.reflectance_by_surface;
  float* __restrict true_depth = in.true_depth_m;
  float* __restrict cos_incidence = in.cos_incidence;
  float* __restrict reflectance = in.reflectance;
  float* __restrict dot_counts = in.dot_counts;
  float* __restrict background = in.background_counts;
  std::uint8_t* __restrict light_class = in.light_class;
  const auto unknown_surface = static_cast<std::uint32_t>(in.surface_count);
  const float ambient = in.ambient_counts;
  const float dot_at_1m = in.dot_counts_at_1m;
#pragma omp simd
  for (std::size_t i = begin; i < end; ++i) {
    const std::int32_t id = surface_id[i];
    const bool surface = id >= 0;
    // A miss (-1) wraps to the largest unsigned value, so one min sends misses and unknown ids to
    // the trailing entry (a select in the index would keep the gather from vectorising).
    const float rho = by_surface[std::min(static_cast<std::uint32_t>(id), unknown_surface)];
    reflectance[i] = rho;
    const float facing =
        normal_x[i] * world_x[i] + normal_y[i] * world_y[i] + normal_z[i] * world_z[i];
    const float range = distance[i];
    true_depth[i] = surface ? range * camera_z[i] : kNaN;
    // The select inside the clamp: outside it, GCC 12 gives up on vectorising the loop.
    const float cos_theta = std::min(std::max(surface ? -facing : 0.0f, 0.0f), 1.0f);
    cos_incidence[i] = cos_theta;
    // Landau et al.'s dot: reflectance * counts at 1 m * cos / range^2 (range in metres).
    const float safe_range = surface ? range : 1.0f;
    dot_counts[i] = rho * dot_at_1m * cos_theta / (safe_range * safe_range);
    background[i] = rho * ambient;
  }
  // The byte image apart, with a vector width of its own.
  std::memset(light_class + begin, 0, end - begin);
}
CORRIDOR_VECTOR_KERNEL(surfaceTermsForPixels,
                       (const SurfaceTermImages& in, std::size_t begin, std::size_t end),
                       (in, begin, end))

[[gnu::always_inline]] inline void sunFacingPointsBody(const SunFacingImages& in) {
  const std::size_t count = in.hits->size();
  const float* __restrict distance = in.hits->distance_m.data();
  const float* __restrict normal_x = in.hits->normal_x.data();
  const float* __restrict normal_y = in.hits->normal_y.data();
  const float* __restrict normal_z = in.hits->normal_z.data();
  const std::int32_t* __restrict surface_id = in.hits->surface_id.data();
  const float* __restrict ray_x = in.rays->x.data();
  const float* __restrict ray_y = in.rays->y.data();
  const float* __restrict ray_z = in.rays->z.data();
  double* __restrict start_x = in.start_x;
  double* __restrict start_y = in.start_y;
  double* __restrict start_z = in.start_z;
  const float ox = in.origin.x(), oy = in.origin.y(), oz = in.origin.z();
  const float offset = in.offset_m;
  const double sx = in.sun.x(), sy = in.sun.y(), sz = in.sun.z();
#pragma omp simd
  for (std::size_t k = 0; k < count; ++k) {
    // Eigen sums a 3-vector dot product left to right.
    const double towards_sun =
        (static_cast<double>(normal_x[k]) * sx + static_cast<double>(normal_y[k]) * sy) +
        static_cast<double>(normal_z[k]) * sz;
    const bool facing = (surface_id[k] >= 0) & (towards_sun > 0.0);
    const float d = distance[k];
    const float x = (ox + d * ray_x[k]) + offset * normal_x[k];
    const float y = (oy + d * ray_y[k]) + offset * normal_y[k];
    const float z = (oz + d * ray_z[k]) + offset * normal_z[k];
    start_x[k] = facing ? x : kNaNDouble;
    start_y[k] = facing ? y : kNaNDouble;
    start_z[k] = facing ? z : kNaNDouble;
  }
}
CORRIDOR_VECTOR_KERNEL(sunFacingPoints, (const SunFacingImages& in), (in))

[[gnu::always_inline]] inline void projectorColumnsBody(const float* true_depth_m, int width,
                                                        std::size_t count, float fb,
                                                        float* column) {
  const float* __restrict z = true_depth_m;
  float* __restrict out = column;
  for (std::size_t at = 0; at < count; at += static_cast<std::size_t>(width)) {
#pragma omp simd
    for (int u = 0; u < width; ++u) out[at + u] = static_cast<float>(u) - fb / z[at + u];
  }
}
CORRIDOR_VECTOR_KERNEL(projectorColumns,
                       (const float* true_depth_m, int width, std::size_t count, float fb,
                        float* column),
                       (true_depth_m, width, count, fb, column))

[[gnu::always_inline]] inline void sourceTermsForRowBody(const SourceTermRow& in,
                                                         const AngleTables& angles,
                                                         const SourceTermConstants& constants) {
  const SourceTermArrays a{in.true_depth_m,         in.cos_incidence,    in.dot_counts,
                           in.background_counts,    in.shadowed,         in.light_class,
                           angles.lateral_sigma_px, angles.grazing_keep, angles.axial_angle_factor,
                           in.lateral_sigma_px,     in.keep_probability, in.noise_sigma_m};
  const SourceTermConstants c = constants;  // a local copy: no store in the loop can alias it
  const int w = in.width;
  const int n = angles.size;
  const float* __restrict up = in.true_depth_above_m;
  const float* __restrict down = in.true_depth_below_m;
  // The image's left and right border have no neighbour beyond them: the pixel stands in for it.
  // A copy of the row with its end pixels repeated beyond its ends gives every pixel, the
  // border ones too, its left and right neighbour at the same offsets, so that the whole row is
  // one vector loop (a loop over the inner pixels leaves a scalar remainder on most widths, and
  // the two border pixels scalar: about a fifth of the pass's samples at VGA).
  float* __restrict padded = in.padded_depth_scratch;
  padded[0] = in.true_depth_m[0];
  std::memcpy(padded + 1, in.true_depth_m, sizeof(float) * static_cast<std::size_t>(w));
  padded[w + 1] = in.true_depth_m[w - 1];
#pragma omp simd
  for (int u = 0; u < w; ++u) {
    sourceTermsOfPixel(a, n, c, u, padded[u], padded[u + 2], up[u], down[u]);
  }
}
CORRIDOR_VECTOR_KERNEL(sourceTermsForRow,
                       (const SourceTermRow& in, const AngleTables& angles,
                        const SourceTermConstants& constants),
                       (in, angles, constants))

[[gnu::always_inline]] inline void faultsForRowsBody(const FaultImages& images,
                                                     const FaultConstants& constants, int row_begin,
                                                     int row_end, KinectFrameStats& counts) {
  const FaultConstants c = constants;  // a local copy: no store in the loop can alias it
  const float* __restrict true_depth = images.true_depth_m;
  const float* __restrict lateral_sigma = images.lateral_sigma_px;
  const float* __restrict keep_probability = images.keep_probability;
  const float* __restrict noise_sigma = images.noise_sigma_m;
  const std::uint8_t* __restrict light_class = images.light_class;
  float* __restrict depth = images.depth_m;
  const float* __restrict gaussian = PixelRandom::gaussianQuantiles();
  const int w = images.width;
  const int h = images.height;
  const int ring_mask = images.ring_rows - 1;
  const float fb = c.disparity_focal_times_baseline;
  const float step = c.disparity_step_px;
  const float inv_step = 1.0f / step;
  const float min_depth = c.range_limits ? c.min_depth_m : -std::numeric_limits<float>::infinity();
  const float max_depth = c.range_limits ? c.max_depth_m : std::numeric_limits<float>::infinity();
  constexpr float kMaxSteps = 1e9f;  // beyond any real disparity; keeps the int conversion defined
  for (int v = row_begin; v < row_end; ++v) {
    const int row = v * w;  // images are far smaller than 2^31 pixels; int indices gather
    const int ring_row = (v & ring_mask) * w;
    int valid = 0, no_surface = 0, shadow = 0, dropped = 0, out_of_range = 0;
#pragma omp simd reduction(+ : valid, no_surface, shadow, dropped, out_of_range)
    for (int u = 0; u < w; ++u) {
      const int i = row + u;
      const std::uint64_t bits = PixelRandom::bits(c.frame_key, static_cast<std::uint64_t>(i));
      // Lateral noise: the pixel reports the surface a little beside its nominal ray.
      const float lateral = lateral_sigma[ring_row + u];
      const float du = lateral * gaussian[PixelRandom::gaussianIndex(bits)];
      const float dv = lateral * gaussian[PixelRandom::gaussianIndex(bits >> 16)];
      const int su = std::min(std::max(u + roundToInt(du), 0), w - 1);
      const int sv = std::min(std::max(v + roundToInt(dv), 0), h - 1);
      const int src = (sv & ring_mask) * w + su;
      const float z_true = true_depth[src];
      const float keep = keep_probability[src];
      const bool surface = !std::isnan(z_true);
      const bool lit = keep >= 0.0f;
      const bool kept = PixelRandom::uniform(static_cast<std::uint16_t>(bits >> 48)) < keep;
      float z = z_true + noise_sigma[src] * gaussian[PixelRandom::gaussianIndex(bits >> 32)];
      float steps = fb / z * inv_step;
      steps = ((steps > 0.0f) & (steps < kMaxSteps)) ? steps : 0.0f;
      const float quantised = static_cast<float>(roundToInt(steps)) * step;
      const float z_quantised =
          quantised > 0.0f ? fb / quantised : std::numeric_limits<float>::infinity();
      z = (c.disparity_quantisation & (z > 0.0f)) ? z_quantised : z;
      const bool in_range = (z >= min_depth) & (z <= max_depth);
      const bool has_depth = surface & lit & kept & in_range;
      depth[i] = has_depth ? z : kNaN;
      valid += has_depth;
      no_surface += !surface;
      shadow += surface & !lit;
      dropped += surface & lit & !kept;
      out_of_range += surface & lit & kept & !in_range;
    }
    // The light classes in loops of their own: bytes beside the floats and 64-bit random words
    // keep the loop above from vectorising, and a byte loop that also reads the depth is not
    // vectorised either. The classes are single bits (kinect_pixel_passes.h).
    static_assert(kSunlit == 1 && kIndirectLit == 2 && kSaturated == 4 && kLowContrast == 8 &&
                  kPatternHidden == 16);
    int sunlit = 0, sunlit_kept = 0, saturated = 0, low_contrast = 0, indirect = 0, hidden = 0;
    const std::uint8_t* __restrict light_row = light_class + ring_row;
#pragma omp simd reduction(+ : sunlit, saturated, low_contrast, indirect, hidden)
    for (int u = 0; u < w; ++u) {
      const int light = light_row[u];
      sunlit += light & kSunlit;
      indirect += (light >> 1) & 1;
      saturated += (light >> 2) & 1;
      low_contrast += (light >> 3) & 1;
      hidden += (light >> 4) & 1;
    }
    if (sunlit > 0) {
#pragma omp simd reduction(+ : sunlit_kept)
      for (int u = 0; u < w; ++u) {
        sunlit_kept += ((light_row[u] & kSunlit) != 0) & !std::isnan(depth[row + u]);
      }
    }
    counts.pixels += w;
    counts.valid += valid;
    counts.no_surface += no_surface;
    counts.projector_shadow += shadow;
    counts.dropped += dropped;
    counts.out_of_range += out_of_range;
    counts.sunlit += sunlit;
    counts.sunlit_kept += sunlit_kept;
    counts.saturated += saturated;
    counts.low_contrast += low_contrast;
    counts.indirect_lit += indirect;
    counts.pattern_hidden += hidden;
  }
}
CORRIDOR_VECTOR_KERNEL(faultsForRows,
                       (const FaultImages& images, const FaultConstants& constants, int row_begin,
                        int row_end, KinectFrameStats& counts),
                       (images, constants, row_begin, row_end, counts))

}  // namespace corridor::sensors
