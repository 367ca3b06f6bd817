#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "sensors/hit_image.h"
#include "sensors/kinect_frame_stats.h"
#include "sensors/ray_directions.h"

namespace corridor::sensors {

/// Nguyen, Izadi & Lovell 2012: axial sigma at depth z, `angle_factor` = theta^2 / (pi/2 -
/// theta)^2.
template <typename Real>
Real nguyenAxialSigma(Real z_m, Real angle_factor) {
  const Real offset = z_m - Real(0.4);
  return Real(0.0012) + Real(0.0019) * offset * offset +
         Real(0.0001) / std::sqrt(z_m) * angle_factor;
}

/// The per-pixel arithmetic of the Kinect fault model, as two passes over structure-of-arrays
/// images (row-major, `width` x `height`), written so that the compiler vectorises them. The
/// Kinect class owns the arrays and decides what goes in; these passes only compute.
///
/// Pass 0, surfaceTermsForPixels: the caster's hits as depth, incidence and reflectance images.
/// Pass 1, sourceTermsForRow: what each pixel's surface point gives whichever pixel reports it
/// (the lateral noise moves pixels onto their neighbours' points), computed once per point.
/// Pass 2, faultsForRows: each output pixel draws its lateral shift, reads the terms of the point
/// it lands on, and keeps a noisy, quantised depth or loses it for a counted reason.

/// The length of (x, y, 1), summed as Eigen sums a 3-vector's squares: x^2 + (y^2 + 1). Dividing
/// by it gives the bits of Eigen's normalized().
inline float cameraRayNorm(float x, float y) { return std::sqrt(x * x + (y * y + 1.0f)); }

/// The unit ray through the point (x, y, 1) of the optical frame.
inline Eigen::Vector3f unitCameraRay(float x, float y) {
  const float norm = cameraRayNorm(x, y);
  return {x / norm, y / norm, 1.0f / norm};
}

/// The rays of rows [row_begin, row_end) of a `width`-wide image, indexed from the rows' first
/// pixel: pixel (u, v)'s unit camera ray is unitCameraRay(ray_x[u], ray_y[v]); its optical-axis
/// component goes to `camera_z` and the ray turned by `rotation` (into the world) to `world`, the
/// products summed as Eigen sums a matrix-vector product's (a0 + (a1 + a2)). Both outputs are
/// already sized; the camera ray itself is not kept.
void worldRaysForRows(const float* ray_x, const float* ray_y, int width, int row_begin, int row_end,
                      const Eigen::Matrix3f& rotation, float* camera_z, RayDirections& world);

/// Inputs and outputs of pass 0, whole images indexed by pixel.
struct SurfaceTermImages {
  // The caster's hits (see HitImage).
  const float* distance_m = nullptr;
  const float* normal_x = nullptr;
  const float* normal_y = nullptr;
  const float* normal_z = nullptr;
  const std::int32_t* surface_id = nullptr;
  const float* camera_z = nullptr;  ///< the unit rays' optical-axis component
  // The same unit rays in the world frame, the frame of the normals.
  const float* world_x = nullptr;
  const float* world_y = nullptr;
  const float* world_z = nullptr;
  /// By surface id, surface_count entries, then one more for misses and unknown ids.
  const float* reflectance_by_surface = nullptr;
  int surface_count = 0;
  /// The ambient background of a surface of unit reflectance, in counts (see IrCamera).
  float ambient_counts = 0.0f;
  float dot_counts_at_1m = 590.0f;     ///< a unit-reflectance frontal dot's counts at 1 m
  float* true_depth_m = nullptr;       ///< out: z along the optical axis, NaN for no surface
  float* cos_incidence = nullptr;      ///< out: in [0, 1], 0 for no surface
  float* reflectance = nullptr;        ///< out
  float* dot_counts = nullptr;         ///< out: the projected dot's mean-free counts, 0: no surface
  float* background_counts = nullptr;  ///< out: the ambient's counts, before sun and bounce
  std::uint8_t* light_class = nullptr;  ///< out: cleared (see LightClass)
};

/// What light did to a pixel's surface point, as bits of the light-class image.
enum LightClass : std::uint8_t {
  kSunlit = 1,       ///< the sun reaches it through a window
  kIndirectLit = 2,  ///< sunlit patches' first bounce raises it above the read noise
  kSaturated = 4,    ///< too few of its window's dots are below full scale
  kLowContrast = 8,  ///< not saturated, but its window's pattern is lost in the noise
  /// the light on it hides the pattern from the firmware (see IrCamera::LightVerdict's
  /// pattern_detect): set only with the light fault on
  kPatternHidden = 16,
};

/// Pass 0 for pixels [begin, end).
void surfaceTermsForPixels(const SurfaceTermImages& images, std::size_t begin, std::size_t end);

/// Inputs and outputs of the sun-facing pass, for the pixels of a strip.
struct SunFacingImages {
  const HitImage* hits = nullptr;                    ///< the strip's first hits
  const RayDirections* rays = nullptr;               ///< the strip's world-frame unit rays
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  ///< the rays' origin
  float offset_m = 0.0f;  ///< how far the visibility rays start off their surface
  Eigen::Vector3d sun = Eigen::Vector3d::UnitZ();  ///< unit, towards the sun
  /// Out: origin + distance * ray + offset_m * normal, the start of the pixel's visibility ray,
  /// computed in float and held as double (for the window search, which works in double); NaN
  /// where no surface was hit or the surface does not face the sun.
  double* start_x = nullptr;
  double* start_y = nullptr;
  double* start_z = nullptr;
};

/// The sun-facing pass for the strip's pixels: the same values, bit for bit, as Eigen gives for
/// `normal.cast<double>().dot(sun) > 0` and `origin + distance * ray + offset_m * normal`.
void sunFacingPoints(const SunFacingImages& images);

/// Where the projector sees each of `count` pixels' points, in the camera's columns: u - fb / z for
/// the pixel in column u of its `width`-wide row (NaN where z is NaN), `fb` the focal length
/// times the projector's offset. `true_depth_m` and `column` start at a row's first pixel.
void projectorColumns(const float* true_depth_m, int width, std::size_t count, float fb,
                      float* column);

/// Functions of the incidence angle, tabulated over its cosine (acos and pow per pixel would
/// cost more than the ray casting): `size` entries at cosines k / (size - 1).
struct AngleTables {
  const float* lateral_sigma_px = nullptr;
  const float* grazing_keep = nullptr;
  const float* axial_angle_factor = nullptr;  ///< theta^2 / (pi/2 - theta)^2, capped
  int size = 0;
};

/// Inputs and outputs of pass 1 for one image row of `width` pixels, each pointer at the row's
/// first pixel. The edge test also reads the true depth of the rows above and below; at the
/// image's top or bottom, the row itself stands in for the one missing.
struct SourceTermRow {
  int width = 0;
  const float* true_depth_m = nullptr;        ///< NaN: no surface
  const float* true_depth_above_m = nullptr;  ///< the row above's
  const float* true_depth_below_m = nullptr;  ///< the row below's
  const float* cos_incidence = nullptr;       ///< in [0, 1]
  const float* dot_counts = nullptr;          ///< the projected dot's mean-free counts
  const float* background_counts = nullptr;   ///< ambient, sun and first bounce, in counts
  const std::uint8_t* shadowed = nullptr;     ///< 1: the projector cannot light the point
  std::uint8_t* light_class = nullptr;        ///< in and out: kSaturated, kLowContrast added
  float* lateral_sigma_px = nullptr;          ///< out: 0 where the pixel has no surface
  float* keep_probability = nullptr;          ///< out: negative where the projector cannot light it
  float* noise_sigma_m = nullptr;             ///< out: axial sigma, raised where contrast is low
  /// Scratch of width + 2 floats: the row's depth with its end pixels repeated beyond it.
  float* padded_depth_scratch = nullptr;
};

/// The constants of pass 1, the same for every pixel of a frame. Faults are switched off through
/// the values, so that no pixel branches on a switch: grazing dropout off is a grazing-keep table
/// of ones, lateral noise off a lateral-sigma table of zeros, edge dropout off an edge_keep of 1,
/// projector shadows off a shadow image of zeros, and the two below.
struct SourceTermConstants {
  float edge_jump_fraction = 0.04f;
  float edge_keep = 0.5f;
  // The IR camera (see IrCamera): full scale, noise, and its tables, each of `table_size`
  // entries over [0, its range].
  float full_scale_counts = 1023.0f;
  float read_variance = 108.16f;  ///< read noise squared
  float inverse_electrons_per_count = 1.0f / 30.9f;
  float gamma_mean = 0.89f;
  float window_dots = 81.0f;
  float sqrt_window_dots = 9.0f;  ///< std::sqrt(window_dots), once a frame rather than per pixel
  const float* gamma_cdf = nullptr;
  const float* window_keep = nullptr;
  const float* detect = nullptr;
  int table_size = 1;
  float gamma_index_scale = 1.0f;  ///< (table_size - 1) / the gamma table's range
  float snr_index_scale = 1.0f;
  /// The light's keep probability is raised to at least this: 0 with the light fault on, 1 off.
  float contrast_keep_floor = 0.0f;
  /// Whether the light fault is on: only then does the light hide the pattern.
  bool light_fault = true;
  /// The axial sigma is capped here: infinity with axial noise on, 0 off.
  float axial_sigma_cap = 1e30f;
};

/// Pass 1 for one row.
void sourceTermsForRow(const SourceTermRow& row, const AngleTables& angles,
                       const SourceTermConstants& constants);

/// Inputs and output of pass 2. The true depth and pass 1's source terms are held for a ring of
/// `ring_rows` image rows (a power of two): pixel (u, v) is at (v % ring_rows) * width + u, and a
/// whole image is a ring at least as tall as it. The output depth is the whole image, written for
/// the rows asked.
struct FaultImages {
  int width = 0;
  int height = 0;
  int ring_rows = 1;
  const float* true_depth_m = nullptr;
  const float* lateral_sigma_px = nullptr;
  const float* keep_probability = nullptr;
  const float* noise_sigma_m = nullptr;
  const std::uint8_t* light_class = nullptr;  ///< see LightClass; counted at the pixel itself
  float* depth_m = nullptr;                   ///< out: NaN where the pixel has no depth
};

/// The constants of pass 2.
struct FaultConstants {
  std::uint64_t frame_key = 0;  ///< PixelRandom::frameKey of the frame
  bool disparity_quantisation = true;
  bool range_limits = true;
  float disparity_focal_times_baseline = 43.5f;  ///< f * b in px * m
  float disparity_step_px = 0.125f;
  float min_depth_m = 0.5f;
  float max_depth_m = 4.0f;
};

/// Pass 2 for rows [row_begin, row_end), which read the ring's rows up to the lateral noise's
/// largest shift away; adds their pixels to `counts` by the first reason each has no depth, and
/// by the light classes of their own surface points.
void faultsForRows(const FaultImages& images, const FaultConstants& constants, int row_begin,
                   int row_end, KinectFrameStats& counts);

}  // namespace corridor::sensors
