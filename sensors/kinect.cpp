#include "sensors/kinect.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>

namespace corridor::sensors {

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
// Offsets that keep visibility rays off the surface they start on.
constexpr float kSurfaceOffsetM = 1e-3f;
// The Nguyen angle terms blow up at 90 deg; the model was fitted up to about 80 deg.
constexpr double kMaxModelAngleRad = 85.0 * kDegToRad;

// Runs fn(band, row_begin, row_end) over `threads` bands of rows. Bands are contiguous, fixed by
// the row count alone, and made of whole strips of `strip_rows` rows counted from the image's top,
// so that every strip is the same rows whatever the thread count: the caster sees the same ray
// packets and the same batches of visibility queries, which is what keeps a frame bit-identical
// (Embree may decide a grazing ray differently beside other rays of its packet).
template <typename Fn>
void forEachBand(int threads, int height, int strip_rows, Fn&& fn) {
  const int strips = (height + strip_rows - 1) / strip_rows;
  const int bands = std::clamp(threads, 1, std::max(strips, 1));
  const auto first_row = [=](int band) {
    return std::min(band * strips / bands * strip_rows, height);
  };
  if (bands == 1) {
    fn(0, 0, height);
    return;
  }
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(bands - 1));
  for (int b = 1; b < bands; ++b) {
    workers.emplace_back([&fn, &first_row, b] { fn(b, first_row(b), first_row(b + 1)); });
  }
  fn(0, 0, first_row(1));
  for (auto& w : workers) w.join();
}

// The projector-shadow sweep over `Rows` consecutive rows of projector columns (`width` apart)
// at once: each row's running extreme is a chain of dependent min (or max) operations, and
// interleaving the rows lets them overlap. Writes 1 to `shadowed` where the projector cannot see
// the point, 0 elsewhere. The extreme is taken over every point (NaN compares false and leaves
// it), which equals taking it over the points not in shadow: a point in shadow lies beyond it.
template <bool kProjectorRight, int Rows>
void sweepProjectorShadows(const float* column, int width, std::uint8_t* shadowed) {
  constexpr float kTolerancePx = 1e-3f;
  constexpr float kStart = kProjectorRight ? std::numeric_limits<float>::infinity()
                                           : -std::numeric_limits<float>::infinity();
  float extreme[Rows];
  for (int r = 0; r < Rows; ++r) extreme[r] = kStart;
  for (int k = 0; k < width; ++k) {
    const int u = kProjectorRight ? width - 1 - k : k;
    for (int r = 0; r < Rows; ++r) {
      const std::size_t i = static_cast<std::size_t>(r) * width + u;
      const float c = column[i];
      const float e = extreme[r];
      shadowed[i] = kProjectorRight ? c > e + kTolerancePx : c < e - kTolerancePx;
      extreme[r] = kProjectorRight ? (c < e ? c : e) : (c > e ? c : e);
    }
  }
}

}  // namespace

void KinectParams::validate() const {
  auto fail = [](const char* field, double value) {
    throw std::invalid_argument(std::string(field) + ": out of range, got " +
                                std::to_string(value));
  };
  auto positive = [&](const char* field, double value) {
    if (!(std::isfinite(value) && value > 0.0)) fail(field, value);
  };
  positive("rate_hz", rate_hz);
  positive("disparity_focal_px", disparity_focal_px);
  positive("disparity_step_px", disparity_step_px);
  positive("min_depth_m", min_depth_m);
  if (!(std::isfinite(max_depth_m) && max_depth_m > min_depth_m)) fail("max_depth_m", max_depth_m);
  if (!(std::isfinite(projector_offset_x_m) && std::abs(projector_offset_x_m) < 1.0)) {
    fail("projector_offset_x_m", projector_offset_x_m);
  }
  if (!(lateral_sigma_vga_px >= 0.0 && lateral_sigma_vga_px < 10.0))
    fail("lateral_sigma_vga_px", lateral_sigma_vga_px);
  if (!(grazing_start_deg >= 0.0 && grazing_start_deg < 90.0))
    fail("grazing_start_deg", grazing_start_deg);
  positive("grazing_exponent", grazing_exponent);
  positive("edge_jump_fraction", edge_jump_fraction);
  if (!(edge_dropout_probability >= 0.0 && edge_dropout_probability <= 1.0)) {
    fail("edge_dropout_probability", edge_dropout_probability);
  }
  positive("projector_irradiance_at_1m_w_m2", projector_irradiance_at_1m_w_m2);
  positive("sensor_floor_irradiance_w_m2", sensor_floor_irradiance_w_m2);
  positive("contrast_threshold", contrast_threshold);
  if (contrast_softness < 1 || contrast_softness > 16) fail("contrast_softness", contrast_softness);
  if (!(sun_blind_radius_deg >= 0.0 && sun_blind_radius_deg < 90.0))
    fail("sun_blind_radius_deg", sun_blind_radius_deg);
  if (threads < 1 || threads > 256) fail("threads", threads);
}

Kinect::Kinect(const KinectParams& params, const nav::CameraMount& mount, std::uint64_t seed)
    : params_(params),
      mount_(mount),
      intrinsics_(kinectIntrinsics(params.resolution)),
      random_(deriveStreamKey(seed, "kinect")) {
  params_.validate();
  mount_.validate();
  const auto pixels = static_cast<std::size_t>(intrinsics_.width) * intrinsics_.height;
  camera_ray_x_.resize(static_cast<std::size_t>(intrinsics_.width));
  camera_ray_y_.resize(static_cast<std::size_t>(intrinsics_.height));
  for (int u = 0; u < intrinsics_.width; ++u) {
    camera_ray_x_[u] = static_cast<float>((u - intrinsics_.cx_px) / intrinsics_.fx_px);
  }
  for (int v = 0; v < intrinsics_.height; ++v) {
    camera_ray_y_[v] = static_cast<float>((v - intrinsics_.cy_px) / intrinsics_.fy_px);
  }
  surface_id_.resize(pixels);
  true_depth_.resize(pixels);
  cos_incidence_.resize(pixels);
  sunlit_.resize(pixels);
  shadowed_.resize(pixels);
  reflectance_.resize(pixels);
  background_.resize(pixels);
  lateral_sigma_px_.resize(pixels);
  source_keep_.resize(pixels);
  source_noise_sigma_m_.resize(pixels);
  scratch_.resize(static_cast<std::size_t>(params_.threads));
  const double lateral_scale = intrinsics_.fx_px / 571.26;  // the lateral noise was measured at VGA
  const double grazing_start = params_.grazing_start_deg * kDegToRad;
  angle_lateral_sigma_px_.resize(kAngleTableSize);
  angle_grazing_keep_.resize(kAngleTableSize);
  angle_axial_factor_.resize(kAngleTableSize);
  for (int k = 0; k < kAngleTableSize; ++k) {
    const double theta = std::acos(static_cast<double>(k) / (kAngleTableSize - 1));
    const double t = std::min(theta, kMaxModelAngleRad);
    const double t_ratio = t / (std::numbers::pi / 2 - t);
    const auto at = static_cast<std::size_t>(k);
    // A switched-off fault is a neutral table (see SourceTermConstants).
    angle_lateral_sigma_px_[at] =
        params_.faults.lateral_noise
            ? static_cast<float>(lateral_scale * (params_.lateral_sigma_vga_px + 0.035 * t_ratio))
            : 0.0f;
    angle_grazing_keep_[at] =
        !params_.faults.grazing_dropout || theta <= grazing_start
            ? 1.0f
            : static_cast<float>(
                  1.0 - std::pow((theta - grazing_start) / (std::numbers::pi / 2 - grazing_start),
                                 params_.grazing_exponent));
    angle_axial_factor_[at] = static_cast<float>(t_ratio * t_ratio);
  }
  angle_tables_ = {angle_lateral_sigma_px_.data(), angle_grazing_keep_.data(),
                   angle_axial_factor_.data(), kAngleTableSize};
  const float* gaussian = PixelRandom::gaussianQuantiles();
  const double extreme_sample =
      std::max(std::abs(gaussian[0]), std::abs(gaussian[PixelRandom::kGaussianLevels - 1]));
  const double widest_sigma =
      *std::max_element(angle_lateral_sigma_px_.begin(), angle_lateral_sigma_px_.end());
  // roundToInt moves a pixel by at most |shift| + 1/2 rows; one more row covers float rounding.
  max_shift_rows_ = static_cast<int>(std::ceil(widest_sigma * extreme_sample + 0.5)) + 1;

  const KinectFaults& f = params_.faults;
  constexpr float kNoCap = std::numeric_limits<float>::infinity();
  SourceTermConstants& sc = source_constants_;
  sc.contrast_keep_floor = f.light ? 0.0f : 1.0f;
  sc.contrast_noise_cap = f.light ? kNoCap : 1.0f;
  sc.axial_sigma_cap = f.axial_noise ? kNoCap : 0.0f;
  sc.edge_jump_fraction = static_cast<float>(params_.edge_jump_fraction);
  sc.edge_keep = f.edge_dropout ? static_cast<float>(1.0 - params_.edge_dropout_probability) : 1.0f;
  sc.projector_over_threshold =
      static_cast<float>(params_.projector_irradiance_at_1m_w_m2 / params_.contrast_threshold);
  sc.sensor_floor_w_m2 = static_cast<float>(params_.sensor_floor_irradiance_w_m2);
  sc.contrast_softness = params_.contrast_softness;

  FaultConstants& fc = fault_constants_;
  fc.disparity_quantisation = f.disparity_quantisation;
  fc.range_limits = f.range_limits;
  fc.disparity_focal_times_baseline =
      static_cast<float>(params_.disparity_focal_px * std::abs(params_.projector_offset_x_m));
  fc.disparity_step_px = static_cast<float>(params_.disparity_step_px);
  fc.min_depth_m = static_cast<float>(params_.min_depth_m);
  fc.max_depth_m = static_cast<float>(params_.max_depth_m);
  band_stats_.resize(static_cast<std::size_t>(params_.threads));
}

void Kinect::setEnvironment(const KinectEnvironment& environment) {
  environment.lighting.validate();
  environment_ = environment;
  reflectance_by_surface_ = environment_.reflectance;
  reflectance_by_surface_.push_back(0.5f);  // misses and surfaces without a value
  sun_direction_world_ = environment_.lighting.sunDirection();
  sun_windows_ = WindowsTowards(environment_.windows, sun_direction_world_);
}

double Kinect::axialSigma(double z_m, double incidence_rad) {
  const double theta = std::min(std::abs(incidence_rad), kMaxModelAngleRad);
  const double ratio = theta / (std::numbers::pi / 2 - theta);
  return nguyenAxialSigma(z_m, ratio * ratio);
}

double Kinect::quantisationStep(double z_m) const {
  return z_m * z_m * params_.disparity_step_px /
         (params_.disparity_focal_px * std::abs(params_.projector_offset_x_m));
}

void Kinect::prepareSunBlinding(RayCaster& caster) {
  sun_blinding_ = false;
  const Lighting& light = environment_.lighting;
  if (!params_.faults.light || !light.sun || light.sun_irradiance_w_m2 <= 0.0) return;
  const Eigen::Vector3d s_cam = T_world_camera_.linear().transpose() * sun_direction_world_;
  if (s_cam.z() <= 0.0) return;
  // Blinding needs the sun within reach of the image and seen through a window.
  const double radius = params_.sun_blind_radius_deg * kDegToRad;
  const double half_h = std::atan(0.5 * intrinsics_.width / intrinsics_.fx_px) + radius;
  const double half_v = std::atan(0.5 * intrinsics_.height / intrinsics_.fy_px) + radius;
  if (std::abs(std::atan2(s_cam.x(), s_cam.z())) > half_h ||
      std::abs(std::atan2(s_cam.y(), s_cam.z())) > half_v) {
    return;
  }
  const Eigen::Vector3d origin = T_world_camera_.translation();
  Eigen::Vector3d at;
  if (!sun_windows_.firstCrossing(origin, at)) return;
  // The sun is seen only if nothing stands between the camera and the window.
  std::vector<Segment>& query = scratch_[0].segments;  // cleared before the strips' own queries
  query.assign(1, {origin.cast<float>(), at.cast<float>()});
  caster.occluded(query, scratch_[0].blocked);
  sun_blinding_ = scratch_[0].blocked[0] == 0;
  sun_direction_camera_ = s_cam.cast<float>();
}

void Kinect::runBand(RayCaster& caster, std::uint64_t frame_index, int row_begin, int row_end,
                     BandScratch& scratch, nav::DepthFrame& out, KinectFrameStats& stats) {
  const int height = intrinsics_.height;
  // The rows this band can take through passes 1 and 2 alone: pass 1 reads the depth of the rows
  // above and below, pass 2 the terms of rows up to max_shift_rows_ away, and rows across a band
  // boundary are another thread's. Image edges have no such neighbour.
  const int source_first = row_begin == 0 ? 0 : std::min(row_begin + 1, row_end);
  const int source_last = row_end == height ? height : row_end - 1;
  const int fault_first = row_begin == 0 ? 0 : std::min(source_first + max_shift_rows_, row_end);
  int source_done = source_first;
  int fault_done = fault_first;
  // Strip by strip, each pass as soon as the rows it reads are ready, so that what a pass reads
  // was written a few strips before and is still in the cache: run image by image, the passes
  // spent more time on memory than on arithmetic at VGA.
  for (int strip = row_begin; strip < row_end; strip += kStripRows) {
    const int strip_end = std::min(strip + kStripRows, row_end);
    castAndDescribeRows(caster, strip, strip_end, scratch);
    collectSunQueries(strip, strip_end, scratch);
    markProjectorShadows(strip, strip_end, scratch);
    applySunlight(caster, scratch, stats);
    const int source_ready = std::min(strip_end == height ? height : strip_end - 1, source_last);
    if (source_ready > source_done) {
      prepareSourceTermsForRows(source_done, source_ready);
      source_done = source_ready;
    }
    const int fault_ready =
        std::min(source_done == height ? height : source_done - max_shift_rows_, row_end);
    if (fault_ready > fault_done) {
      applyFaultsToRows(frame_index, fault_done, fault_ready, out, stats);
      fault_done = fault_ready;
    }
  }
  scratch.source_rows = {source_first, source_done};
  scratch.fault_rows = {fault_first, fault_done};
}

void Kinect::castAndDescribeRows(RayCaster& caster, int row_begin, int row_end,
                                 BandScratch& scratch) {
  const int w = intrinsics_.width;
  const std::size_t begin = static_cast<std::size_t>(row_begin) * w;
  const std::size_t count = static_cast<std::size_t>(row_end - row_begin) * w;
  scratch.camera_rays.resize(count);
  scratch.world_rays.resize(count);
  scratch.hits.resize(count);
  cameraRaysForRows(camera_ray_x_.data(), camera_ray_y_.data(), w, row_begin, row_end,
                    scratch.camera_rays);
  rotateDirections(T_world_camera_.linear().cast<float>(), scratch.camera_rays, 0, count,
                   scratch.world_rays);
  caster.castRows(T_world_camera_.translation().cast<float>(), scratch.world_rays, w, scratch.hits);
  // Inputs are the strip's, outputs the whole image's from the strip's first pixel on.
  SurfaceTermImages images;
  images.distance_m = scratch.hits.distance_m.data();
  images.normal_x = scratch.hits.normal_x.data();
  images.normal_y = scratch.hits.normal_y.data();
  images.normal_z = scratch.hits.normal_z.data();
  images.surface_id = scratch.hits.surface_id.data();
  images.camera_z = scratch.camera_rays.z.data();
  images.world_x = scratch.world_rays.x.data();
  images.world_y = scratch.world_rays.y.data();
  images.world_z = scratch.world_rays.z.data();
  images.reflectance_by_surface = reflectance_by_surface_.data();
  images.surface_count = static_cast<std::int32_t>(environment_.reflectance.size());
  images.ambient_w_m2 = static_cast<float>(environment_.lighting.ambient_irradiance_w_m2);
  images.surface_id_out = surface_id_.data() + begin;
  images.true_depth_m = true_depth_.data() + begin;
  images.cos_incidence = cos_incidence_.data() + begin;
  images.reflectance = reflectance_.data() + begin;
  images.background_w_m2 = background_.data() + begin;
  images.shadowed = shadowed_.data() + begin;
  images.sunlit = sunlit_.data() + begin;
  surfaceTermsForPixels(images, 0, count);
}

void Kinect::collectSunQueries(int row_begin, int row_end, BandScratch& scratch) const {
  scratch.segments.clear();
  scratch.pixel.clear();
  scratch.sun_facing.clear();
  const Lighting& light = environment_.lighting;
  if (!(params_.faults.light && light.sun && light.sun_irradiance_w_m2 > 0.0)) return;
  const Eigen::Vector3f sun_direction = sun_direction_world_.cast<float>();
  const std::size_t begin = static_cast<std::size_t>(row_begin) * intrinsics_.width;
  const std::size_t count = static_cast<std::size_t>(row_end - row_begin) * intrinsics_.width;
  const HitImage& hits = scratch.hits;
  const RayDirections& rays = scratch.world_rays;
  // The surface points facing the sun, just off their surface, in pixel order.
  SunFacingImages images;
  images.hits = &hits;
  images.rays = &rays;
  images.origin = T_world_camera_.translation().cast<float>();
  images.offset_m = kSurfaceOffsetM;
  images.sun = sun_direction_world_;
  scratch.sun_facing_pixel.resize(count);
  scratch.sun_start_x.resize(count);
  scratch.sun_start_y.resize(count);
  scratch.sun_start_z.resize(count);
  images.facing = scratch.sun_facing_pixel.data();
  images.start_x = scratch.sun_start_x.data();
  images.start_y = scratch.sun_start_y.data();
  images.start_z = scratch.sun_start_z.data();
  sunFacingPoints(images);
  // Compacted without a branch (facing and not alternate too often for a predictor): every pixel
  // writes the next slot, and only a facing one keeps it.
  scratch.sun_starts.resize(count);
  scratch.sun_pixels.resize(count);
  const std::uint8_t* is_facing = scratch.sun_facing_pixel.data();
  const float* x = scratch.sun_start_x.data();
  const float* y = scratch.sun_start_y.data();
  const float* z = scratch.sun_start_z.data();
  Eigen::Vector3d* starts = scratch.sun_starts.data();
  std::int32_t* pixels = scratch.sun_pixels.data();
  std::size_t facing = 0;
  for (std::size_t k = 0; k < count; ++k) {
    starts[facing] = Eigen::Vector3d(x[k], y[k], z[k]);
    pixels[facing] = static_cast<std::int32_t>(k);
    facing += is_facing[k];
  }
  scratch.sun_starts.resize(facing);
  scratch.sun_pixels.resize(facing);
  // Those whose ray to the sun leaves through a window are queried.
  sun_windows_.firstCrossings(scratch.sun_starts, scratch.sun_crossed, scratch.sun_crossings);
  for (std::size_t j = 0; j < scratch.sun_starts.size(); ++j) {
    if (scratch.sun_crossed[j] == 0) continue;
    const auto k = static_cast<std::size_t>(scratch.sun_pixels[j]);
    scratch.segments.push_back(
        {scratch.sun_starts[j].cast<float>(), scratch.sun_crossings[j].cast<float>()});
    scratch.pixel.push_back(static_cast<std::int32_t>(begin + k));
    scratch.sun_facing.push_back(hits.normal_x[k] * sun_direction.x() +
                                 hits.normal_y[k] * sun_direction.y() +
                                 hits.normal_z[k] * sun_direction.z());
  }
}

void Kinect::applySunlight(RayCaster& caster, BandScratch& scratch, KinectFrameStats& stats) {
  // The strip's queries go to the caster in one call, so that each is answered beside the same
  // others whatever the thread count (see forEachBand).
  if (scratch.segments.empty()) return;
  caster.occluded(scratch.segments, scratch.blocked);
  const Lighting& light = environment_.lighting;
  const auto ambient = static_cast<float>(light.ambient_irradiance_w_m2);
  const auto sun_irradiance = static_cast<float>(light.sun_irradiance_w_m2);
  for (std::size_t k = 0; k < scratch.segments.size(); ++k) {
    if (scratch.blocked[k] != 0) continue;
    const auto i = static_cast<std::size_t>(scratch.pixel[k]);
    sunlit_[i] = 1;
    ++stats.sunlit;
    background_[i] = ambient + sun_irradiance * std::max(0.0f, scratch.sun_facing[k]);
  }
}

void Kinect::markProjectorShadows(int row_begin, int row_end, BandScratch& scratch) {
  // Along each row, the projector's epipolar line: sweeping away from the projector, a point
  // whose projector column falls behind one already passed is hidden from it.
  if (!params_.faults.projector_shadows) return;
  const int w = intrinsics_.width;
  const int rows = row_end - row_begin;
  const auto fb = static_cast<float>(intrinsics_.fx_px * params_.projector_offset_x_m);
  std::vector<float>& column = scratch.projector_column;
  column.resize(static_cast<std::size_t>(rows) * w);
  const std::size_t begin = static_cast<std::size_t>(row_begin) * w;
  // Where the projector sees each pixel's point, in the camera's columns (NaN: no surface).
  for (int r = 0; r < rows; ++r) {
    const std::size_t at = static_cast<std::size_t>(r) * w;
    for (int u = 0; u < w; ++u) {
      column[at + u] = static_cast<float>(u) - fb / true_depth_[begin + at + u];
    }
  }
  const bool projector_right = params_.projector_offset_x_m > 0.0;
  std::uint8_t* shadowed = shadowed_.data() + begin;
  int r = 0;
  for (; r + kStripRows <= rows; r += kStripRows) {
    const std::size_t at = static_cast<std::size_t>(r) * w;
    if (projector_right) {
      sweepProjectorShadows<true, kStripRows>(column.data() + at, w, shadowed + at);
    } else {
      sweepProjectorShadows<false, kStripRows>(column.data() + at, w, shadowed + at);
    }
  }
  for (; r < rows; ++r) {
    const std::size_t at = static_cast<std::size_t>(r) * w;
    if (projector_right) {
      sweepProjectorShadows<true, 1>(column.data() + at, w, shadowed + at);
    } else {
      sweepProjectorShadows<false, 1>(column.data() + at, w, shadowed + at);
    }
  }
}

void Kinect::prepareSourceTermsForRows(int row_begin, int row_end) {
  SourceTermImages images;
  images.width = intrinsics_.width;
  images.height = intrinsics_.height;
  images.true_depth_m = true_depth_.data();
  images.cos_incidence = cos_incidence_.data();
  images.reflectance = reflectance_.data();
  images.background_w_m2 = background_.data();
  images.shadowed = shadowed_.data();
  images.lateral_sigma_px = lateral_sigma_px_.data();
  images.keep_probability = source_keep_.data();
  images.noise_sigma_m = source_noise_sigma_m_.data();
  sourceTermsForRows(images, angle_tables_, source_constants_, row_begin, row_end);

  if (!sun_blinding_) return;
  // The sun seen through a window blinds the image around it.
  const auto cos_blind = static_cast<float>(std::cos(params_.sun_blind_radius_deg * kDegToRad));
  const auto blind_radius = static_cast<float>(params_.sun_blind_radius_deg * kDegToRad);
  for (int v = row_begin; v < row_end; ++v) {
    for (int u = 0; u < intrinsics_.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * intrinsics_.width + u;
      const float c = cameraRay(u, v).dot(sun_direction_camera_);
      if (c > cos_blind && source_keep_[i] > 0.0f) {
        const float fraction = std::acos(std::min(1.0f, c)) / blind_radius;
        source_keep_[i] *= fraction * fraction;
      }
    }
  }
}

Eigen::Vector3f Kinect::cameraRay(int u, int v) const {
  return unitCameraRay(camera_ray_x_[u], camera_ray_y_[v]);
}

void Kinect::applyFaultsToRows(std::uint64_t frame_index, int row_begin, int row_end,
                               nav::DepthFrame& out, KinectFrameStats& stats) const {
  FaultImages images;
  images.width = intrinsics_.width;
  images.height = intrinsics_.height;
  images.true_depth_m = true_depth_.data();
  images.lateral_sigma_px = lateral_sigma_px_.data();
  images.keep_probability = source_keep_.data();
  images.noise_sigma_m = source_noise_sigma_m_.data();
  images.depth_m = out.depth_m.data();
  FaultConstants constants = fault_constants_;
  constants.frame_key = random_.frameKey(frame_index);
  faultsForRows(images, constants, row_begin, row_end, stats);
}

void Kinect::capture(RayCaster& caster, const Eigen::Isometry3d& T_world_base,
                     std::uint64_t frame_index, double stamp_s, nav::DepthFrame& out) {
  T_world_camera_ = T_world_base * mount_.T_base_camera();
  caster.sync();
  prepareSunBlinding(caster);
  out.intrinsics = intrinsics_;
  out.stamp_s = stamp_s;
  out.depth_m.resize(surface_id_.size());
  forEachBand(params_.threads, intrinsics_.height, kStripRows, [&](int band, int begin, int end) {
    auto& stats = band_stats_[static_cast<std::size_t>(band)];
    stats = {};
    runBand(caster, frame_index, begin, end, scratch_[static_cast<std::size_t>(band)], out, stats);
  });
  if (params_.threads > 1) {
    // The rows beside band boundaries, which read rows of the neighbouring band: pass 1 for all
    // of them first, since pass 2 reads pass 1's terms across the boundary.
    forEachBand(params_.threads, intrinsics_.height, kStripRows, [&](int band, int begin, int end) {
      const BandScratch& scratch = scratch_[static_cast<std::size_t>(band)];
      prepareSourceTermsForRows(begin, scratch.source_rows.first);
      prepareSourceTermsForRows(scratch.source_rows.second, end);
    });
    forEachBand(params_.threads, intrinsics_.height, kStripRows, [&](int band, int begin, int end) {
      const BandScratch& scratch = scratch_[static_cast<std::size_t>(band)];
      auto& stats = band_stats_[static_cast<std::size_t>(band)];
      applyFaultsToRows(frame_index, begin, scratch.fault_rows.first, out, stats);
      applyFaultsToRows(frame_index, scratch.fault_rows.second, end, out, stats);
    });
  }
  stats_ = {};
  for (const auto& s : band_stats_) stats_ += s;
}

}  // namespace corridor::sensors
