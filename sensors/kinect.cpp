#include "sensors/kinect.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <thread>
#include <vector>

#include "sensors/ir_camera.h"
#include "sensors/kinect_pixel_passes.h"
#include "sensors/pixel_random.h"
#include "sensors/projector_shadows.h"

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

// The IR camera's part of pass 1's constants: its scalars and its tables.
void setIrCameraConstants(const IrCamera& camera, const KinectParams& params,
                          SourceTermConstants& sc) {
  const IrCamera::Tables& tables = camera.tables();
  sc.full_scale_counts = static_cast<float>(params.full_scale_dn);
  sc.read_variance = static_cast<float>(params.read_noise_dn * params.read_noise_dn);
  sc.inverse_electrons_per_count = static_cast<float>(1.0 / params.electrons_per_dn);
  sc.gamma_mean = static_cast<float>(camera.gammaMean());
  sc.window_dots = static_cast<float>(params.window_dots);
  sc.sqrt_window_dots = std::sqrt(sc.window_dots);
  sc.gamma_cdf = tables.gamma_cdf.data();
  sc.window_keep = tables.window_keep.data();
  sc.detect = tables.detect.data();
  sc.table_size = static_cast<int>(tables.gamma_cdf.size());
  sc.gamma_index_scale = static_cast<float>(sc.table_size - 1) / tables.gamma_range;
  sc.snr_index_scale = static_cast<float>(sc.table_size - 1) / tables.snr_range;
}

}  // namespace

void KinectParams::validate() const { nav::checkFields(*this, "KinectParams"); }

struct Kinect::Impl {
  Impl(const KinectParams& params, const nav::CameraMount& mount, std::uint64_t seed);

  void recordGroundTruth(bool on);
  void setEnvironment(const KinectEnvironment& environment);
  void capture(RayCaster& caster, const Eigen::Isometry3d& T_world_base, std::uint64_t frame_index,
               double stamp_s, nav::DepthFrame& out);
  [[nodiscard]] double lateralSigmaPx(double incidence_rad) const;
  [[nodiscard]] double quantisationStep(double z_m) const;

  // The passes' per-pixel terms for a ring of ring_rows_ image rows (see FaultImages): rows pass
  // through it strip after strip, kept for as long as a later pass reads them. At VGA it holds 32
  // rows, about 600 KB, which with a strip's rays and hits stays in a core's L2 cache; whole
  // images of these terms (10 MB a frame) cost memory traffic that slowed two trials run side by
  // side most.
  struct TermRing {
    std::vector<float> true_depth;  // z along the optical axis; NaN for no surface
    std::vector<float> cos_incidence;
    std::vector<float> reflectance;         // in-band reflectance of the surface hit
    std::vector<float> dot_counts;          // the projected dot's mean-free IR counts
    std::vector<float> background;          // ambient, sun and first bounce, in IR counts
    std::vector<std::uint8_t> light_class;  // LightClass bits
    std::vector<std::uint8_t> shadowed;  // written by the shadow pass only; zeros while it is off
    // What each pixel's surface point gives whichever pixel reports it (lateral noise moves
    // pixels onto their neighbours' points): computed once per point, then gathered.
    std::vector<float> lateral_sigma_px;
    std::vector<float> keep;           // probability of keeping its depth; negative: in shadow
    std::vector<float> noise_sigma_m;  // axial sigma, raised where the contrast is low
    void resize(std::size_t pixels);
  };
  // One band's working state: the current strip's rays and hits (strip-local, reused strip after
  // strip, so they stay in the cache), the strip's sun-visibility queries, and the band's ring of
  // per-pixel terms.
  struct BandScratch {
    std::vector<float> camera_z;  // the unit camera rays' optical-axis components
    RayDirections world_rays;
    HitImage hits;
    std::vector<Segment> segments;      // from each queried surface point towards the sun
    std::vector<std::uint8_t> blocked;  // the caster's answers
    std::vector<std::int32_t> pixel;    // the pixel of each query, within the strip
    std::vector<float> sun_facing;      // cosine between each queried surface and the sun
    // Per pixel of the strip: its visibility ray's start (NaN: no surface facing the sun), and
    // whether and where that ray leaves through a window.
    std::vector<double> sun_start_x;
    std::vector<double> sun_start_y;
    std::vector<double> sun_start_z;
    std::vector<std::uint8_t> sun_crossed;
    std::vector<double> sun_crossing_x;
    std::vector<double> sun_crossing_y;
    std::vector<double> sun_crossing_z;
    std::vector<float> projector_column;  // the strip's projector columns, row by row
    std::vector<float> padded_depth;      // pass 1's copy of a row's depth (width + 2)
    TermRing ring;
  };

  // Everything of a frame that a band of rows can do on its own (see runBand's comment).
  void runBand(RayCaster& caster, std::uint64_t frame_index, int row_begin, int row_end,
               BandScratch& scratch, nav::DepthFrame& out, KinectFrameStats& stats);
  // The row-local steps of runBand, run strip by strip.
  void castAndDescribeRows(RayCaster& caster, int row_begin, int row_end, BandScratch& scratch);
  void collectSunQueries(int row_begin, int row_end, BandScratch& scratch) const;
  void markProjectorShadows(int row_begin, int row_end, BandScratch& scratch) const;
  void applySunlight(RayCaster& caster, int row_begin, BandScratch& scratch) const;
  // The first bounce of the sunlit patches, evaluated per block of the strip (see the .cpp).
  void applyIndirectLight(int row_begin, int row_end, BandScratch& scratch) const;
  void copyGroundTruth(int row_begin, int row_end, const BandScratch& scratch);
  void prepareSourceTermsForRows(int row_begin, int row_end, BandScratch& scratch) const;
  void applyFaultsToRows(std::uint64_t frame_index, int row_begin, int row_end,
                         const BandScratch& scratch, nav::DepthFrame& out,
                         KinectFrameStats& stats) const;
  // Where image row v starts in a band's ring of per-pixel terms.
  [[nodiscard]] std::size_t ringOffset(int v) const {
    return static_cast<std::size_t>(v & (ring_rows_ - 1)) * intrinsics_.width;
  }
  // Whether the sun, seen through a window and unblocked, blinds this frame.
  void prepareSunBlinding(RayCaster& caster);
  // The unit ray of pixel (u, v) in the optical frame, as worldRaysForRows makes it.
  [[nodiscard]] Eigen::Vector3f cameraRay(int u, int v) const;

  KinectParams params_;
  IrCamera ir_camera_;
  nav::CameraMount mount_;
  nav::CameraIntrinsics intrinsics_;
  PixelRandom random_;
  KinectEnvironment environment_;
  std::vector<float> reflectance_by_surface_{0.5f};  // environment_'s, then 0.5 for the rest
  Eigen::Vector3d sun_direction_world_ = Eigen::Vector3d::UnitZ();
  WindowsTowards sun_windows_;  // environment_'s windows, towards the sun

  // Per-frame working state, reused from frame to frame.
  Eigen::Isometry3d T_world_camera_ = Eigen::Isometry3d::Identity();
  // The unnormalised ray of pixel (u, v) is (camera_rays_.x[u], camera_rays_.y[v], 1): rays are
  // made per strip from these, which is cheaper than reading a whole image of them back.
  CameraRayTables camera_rays_;
  PinholeCamera camera_;  // the frame's camera for the caster: the rays above, posed
  // The ground truth, whole images, while recordGroundTruth is on.
  bool record_ground_truth_ = false;
  std::vector<std::int32_t> surface_id_;  // what each nominal ray met first; -1 for nothing
  std::vector<float> true_depth_;         // z along the optical axis; NaN for no surface
  std::vector<std::uint8_t> sunlit_;
  std::vector<std::uint8_t> shadowed_;
  std::vector<float> dot_counts_;
  std::vector<float> background_counts_;
  std::vector<BandScratch> scratch_;
  // Functions of the incidence angle, tabulated over its cosine (see AngleTables).
  static constexpr int kAngleTableSize = 2048;
  // Rows per strip of runBand: two ray tiles high; a VGA strip's rays and hits take about 250 KB,
  // well inside a core's L2 cache.
  static constexpr int kStripRows = 8;
  // The most rows the lateral noise can move a pixel (with a margin), from the lateral sigma
  // table and the Gaussian table's extreme quantile.
  int max_shift_rows_ = 1;
  // The rows a band works out beyond its own on each side: whole strips covering the rows its
  // own rows read through the lateral shift, plus the row above or below those for the edge test.
  int halo_rows_ = kStripRows;
  // The height of each band's ring: a power of two, enough for the rows still read while a strip
  // is written (see runBand).
  int ring_rows_ = kStripRows;
  std::vector<float> angle_lateral_sigma_px_;
  std::vector<float> angle_grazing_keep_;
  std::vector<float> angle_axial_factor_;
  // The passes' per-frame constants, fixed by the params (a switched-off fault is a neutral
  // value here and in the angle tables); only the fault pass's frame key changes per frame.
  // angle_tables_ points into the angle_ vectors above, which is safe because an Impl never
  // moves: the Kinect moves its pointer.
  AngleTables angle_tables_;
  SourceTermConstants source_constants_;
  FaultConstants fault_constants_;
  std::vector<KinectFrameStats> band_stats_;
  bool sun_blinding_ = false;
  Eigen::Vector3f sun_direction_camera_ = Eigen::Vector3f::UnitZ();
  KinectFrameStats stats_;
  KinectFirmware firmware_;
};

Kinect::Impl::Impl(const KinectParams& params, const nav::CameraMount& mount, std::uint64_t seed)
    : params_(params),
      ir_camera_(params),
      mount_(mount),
      intrinsics_(kinectIntrinsics(params.resolution)),
      random_(deriveStreamKey(seed, "kinect")),
      firmware_(params.firmware, params.rate_hz) {
  params_.validate();
  mount_.validate();
  camera_rays_ = cameraRayTables(intrinsics_);
  camera_ = pinholeCamera(intrinsics_, camera_rays_);
  scratch_.resize(static_cast<std::size_t>(params_.threads));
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
        params_.faults.lateral_noise ? static_cast<float>(lateralSigmaPx(theta)) : 0.0f;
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
  halo_rows_ = (max_shift_rows_ + 1 + kStripRows - 1) / kStripRows * kStripRows;
  // While a strip is written, the fault pass still reads rows back to 2 * max_shift_rows_ + 1
  // above it (see runBand): the ring must not wrap onto those.
  ring_rows_ =
      static_cast<int>(std::bit_ceil(static_cast<unsigned>(2 * max_shift_rows_ + kStripRows + 1)));
  const auto ring_pixels = static_cast<std::size_t>(ring_rows_) * intrinsics_.width;
  for (BandScratch& scratch : scratch_) {
    scratch.ring.resize(ring_pixels);
    scratch.padded_depth.resize(static_cast<std::size_t>(intrinsics_.width) + 2);
  }

  const KinectFaults& f = params_.faults;
  constexpr float kNoCap = std::numeric_limits<float>::infinity();
  SourceTermConstants& sc = source_constants_;
  sc.contrast_keep_floor = f.light ? 0.0f : 1.0f;
  sc.light_fault = f.light;
  sc.axial_sigma_cap = f.axial_noise ? kNoCap : 0.0f;
  sc.edge_jump_fraction = static_cast<float>(params_.edge_jump_fraction);
  sc.edge_keep = f.edge_dropout ? static_cast<float>(1.0 - params_.edge_dropout_probability) : 1.0f;
  setIrCameraConstants(ir_camera_, params_, sc);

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

void Kinect::Impl::TermRing::resize(std::size_t pixels) {
  true_depth.resize(pixels);
  cos_incidence.resize(pixels);
  reflectance.resize(pixels);
  dot_counts.resize(pixels);
  background.resize(pixels);
  light_class.resize(pixels);
  shadowed.resize(pixels);
  lateral_sigma_px.resize(pixels);
  keep.resize(pixels);
  noise_sigma_m.resize(pixels);
}

void Kinect::Impl::recordGroundTruth(bool on) {
  record_ground_truth_ = on;
  const auto pixels = on ? static_cast<std::size_t>(intrinsics_.width) * intrinsics_.height : 0;
  surface_id_.assign(pixels, -1);
  true_depth_.assign(pixels, std::numeric_limits<float>::quiet_NaN());
  sunlit_.assign(pixels, 0);
  shadowed_.assign(pixels, 0);
  dot_counts_.assign(pixels, 0.0f);
  background_counts_.assign(pixels, 0.0f);
}

void Kinect::Impl::setEnvironment(const KinectEnvironment& environment) {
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

double Kinect::Impl::lateralSigmaPx(double incidence_rad) const {
  const double t = std::min(std::abs(incidence_rad), kMaxModelAngleRad);
  const double lateral_scale = intrinsics_.fx_px / 571.26;  // the lateral noise was measured at VGA
  return lateral_scale * (params_.lateral_sigma_vga_px + 0.035 * (t / (std::numbers::pi / 2 - t)));
}

double Kinect::Impl::quantisationStep(double z_m) const {
  return z_m * z_m * params_.disparity_step_px /
         (params_.disparity_focal_px * std::abs(params_.projector_offset_x_m));
}

void Kinect::Impl::prepareSunBlinding(RayCaster& caster) {
  sun_blinding_ = false;
  const Lighting& light = environment_.lighting;
  if (!params_.faults.light || light.sunThroughWindow() <= 0.0) return;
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

void Kinect::Impl::runBand(RayCaster& caster, std::uint64_t frame_index, int row_begin, int row_end,
                           BandScratch& scratch, nav::DepthFrame& out, KinectFrameStats& stats) {
  const int height = intrinsics_.height;
  // The band's rows read the terms of rows up to max_shift_rows_ away, and those the depth of the
  // rows beside them: the band works out those rows of its neighbours too (a halo of whole
  // strips, which come out as the neighbour's own, bit for bit), so that bands share nothing.
  const int first = std::max(row_begin - halo_rows_, 0);
  const int last = std::min(row_end + halo_rows_, height);
  // Pass 1 reads the rows above and below, which a halo's outer row lacks.
  int source_done = first == 0 ? 0 : first + 1;
  const int source_last = last == height ? height : last - 1;
  int fault_done = row_begin;
  // Strip by strip, each pass as soon as the rows it reads are ready, so that what a pass reads
  // was written a few strips before and is still in the cache. While strip [s, s + 8) is written,
  // pass 2 has done the rows above s - 1 - max_shift_rows_ and reads the terms from
  // max_shift_rows_ rows above those on: ring_rows_ covers them.
  for (int strip = first; strip < last; strip += kStripRows) {
    const int strip_end = std::min(strip + kStripRows, last);
    const bool own = strip >= row_begin && strip < row_end;
    castAndDescribeRows(caster, strip, strip_end, scratch);
    collectSunQueries(strip, strip_end, scratch);
    markProjectorShadows(strip, strip_end, scratch);
    applySunlight(caster, strip, scratch);
    applyIndirectLight(strip, strip_end, scratch);
    if (own && record_ground_truth_) copyGroundTruth(strip, strip_end, scratch);
    const int source_ready = std::min(strip_end == height ? height : strip_end - 1, source_last);
    if (source_ready > source_done) {
      prepareSourceTermsForRows(source_done, source_ready, scratch);
      source_done = source_ready;
    }
    const int fault_ready =
        std::min(source_done == height ? height : source_done - max_shift_rows_, row_end);
    if (fault_ready > fault_done) {
      applyFaultsToRows(frame_index, fault_done, fault_ready, scratch, out, stats);
      fault_done = fault_ready;
    }
  }
}

void Kinect::Impl::castAndDescribeRows(RayCaster& caster, int row_begin, int row_end,
                                       BandScratch& scratch) {
  const int w = intrinsics_.width;
  const std::size_t count = static_cast<std::size_t>(row_end - row_begin) * w;
  scratch.camera_z.resize(count);
  scratch.world_rays.resize(count);
  scratch.hits.resize(count);
  worldRaysForRows(camera_rays_.x.data(), camera_rays_.y.data(), w, row_begin, row_end,
                   camera_.world_from_camera, scratch.camera_z.data(), scratch.world_rays);
  caster.castCameraRows(camera_, row_begin, row_end, scratch.world_rays, scratch.hits);
  // Inputs are the strip's, outputs the ring's from the strip's first pixel on.
  TermRing& ring = scratch.ring;
  const std::size_t at = ringOffset(row_begin);
  SurfaceTermImages images;
  images.distance_m = scratch.hits.distance_m.data();
  images.normal_x = scratch.hits.normal_x.data();
  images.normal_y = scratch.hits.normal_y.data();
  images.normal_z = scratch.hits.normal_z.data();
  images.surface_id = scratch.hits.surface_id.data();
  images.camera_z = scratch.camera_z.data();
  images.world_x = scratch.world_rays.x.data();
  images.world_y = scratch.world_rays.y.data();
  images.world_z = scratch.world_rays.z.data();
  images.reflectance_by_surface = reflectance_by_surface_.data();
  images.surface_count = static_cast<std::int32_t>(environment_.reflectance.size());
  images.ambient_counts = static_cast<float>(
      params_.faults.light
          ? ir_camera_.backgroundCounts(
                1.0, ir_camera_.inBand(environment_.lighting.ambient_spectral_irradiance_w_m2_nm))
          : 0.0);
  images.dot_counts_at_1m = static_cast<float>(params_.dot_intensity_at_1m_dn);
  images.true_depth_m = ring.true_depth.data() + at;
  images.cos_incidence = ring.cos_incidence.data() + at;
  images.reflectance = ring.reflectance.data() + at;
  images.dot_counts = ring.dot_counts.data() + at;
  images.background_counts = ring.background.data() + at;
  images.light_class = ring.light_class.data() + at;
  surfaceTermsForPixels(images, 0, count);
}

void Kinect::Impl::collectSunQueries(int row_begin, int row_end, BandScratch& scratch) const {
  scratch.segments.clear();
  scratch.pixel.clear();
  scratch.sun_facing.clear();
  const Lighting& light = environment_.lighting;
  if (!(params_.faults.light && light.sunThroughWindow() > 0.0)) return;
  const Eigen::Vector3f sun_direction = sun_direction_world_.cast<float>();
  const std::size_t count = static_cast<std::size_t>(row_end - row_begin) * intrinsics_.width;
  const HitImage& hits = scratch.hits;
  const RayDirections& rays = scratch.world_rays;
  // The surface points facing the sun, just off their surface.
  SunFacingImages images;
  images.hits = &hits;
  images.rays = &rays;
  images.origin = T_world_camera_.translation().cast<float>();
  images.offset_m = kSurfaceOffsetM;
  images.sun = sun_direction_world_;
  scratch.sun_start_x.resize(count);
  scratch.sun_start_y.resize(count);
  scratch.sun_start_z.resize(count);
  images.start_x = scratch.sun_start_x.data();
  images.start_y = scratch.sun_start_y.data();
  images.start_z = scratch.sun_start_z.data();
  sunFacingPoints(images);
  // Those whose ray to the sun leaves through a window are queried, in pixel order.
  scratch.sun_crossed.resize(count);
  scratch.sun_crossing_x.resize(count);
  scratch.sun_crossing_y.resize(count);
  scratch.sun_crossing_z.resize(count);
  const WindowsTowards::Crossings crossings{
      scratch.sun_crossed.data(), scratch.sun_crossing_x.data(), scratch.sun_crossing_y.data(),
      scratch.sun_crossing_z.data()};
  sun_windows_.firstCrossings({count, images.start_x, images.start_y, images.start_z}, crossings);
  for (std::size_t k = 0; k < count; ++k) {
    if (crossings.crossed[k] == 0) continue;
    scratch.segments.push_back({Eigen::Vector3f(static_cast<float>(images.start_x[k]),
                                                static_cast<float>(images.start_y[k]),
                                                static_cast<float>(images.start_z[k])),
                                Eigen::Vector3f(static_cast<float>(crossings.at_x[k]),
                                                static_cast<float>(crossings.at_y[k]),
                                                static_cast<float>(crossings.at_z[k]))});
    scratch.pixel.push_back(static_cast<std::int32_t>(k));
    scratch.sun_facing.push_back(hits.normal_x[k] * sun_direction.x() +
                                 hits.normal_y[k] * sun_direction.y() +
                                 hits.normal_z[k] * sun_direction.z());
  }
}

void Kinect::Impl::applySunlight(RayCaster& caster, int row_begin, BandScratch& scratch) const {
  // The strip's queries go to the caster in one call, so that each is answered beside the same
  // others whatever the thread count (see forEachBand).
  if (scratch.segments.empty()) return;
  caster.occluded(scratch.segments, scratch.blocked);
  // The counts a unit-reflectance surface facing the sun gets from it.
  const auto sun_counts = static_cast<float>(ir_camera_.backgroundCounts(
      1.0, ir_camera_.inBand(environment_.lighting.sunThroughWindow())));
  const std::size_t at = ringOffset(row_begin);
  float* background = scratch.ring.background.data() + at;
  const float* reflectance = scratch.ring.reflectance.data() + at;
  std::uint8_t* light_class = scratch.ring.light_class.data() + at;
  for (std::size_t k = 0; k < scratch.segments.size(); ++k) {
    if (scratch.blocked[k] != 0) continue;
    const auto i = static_cast<std::size_t>(scratch.pixel[k]);
    light_class[i] = static_cast<std::uint8_t>(light_class[i] | kSunlit);
    background[i] += reflectance[i] * sun_counts * std::max(0.0f, scratch.sun_facing[k]);
  }
}

void Kinect::Impl::applyIndirectLight(int row_begin, int row_end, BandScratch& scratch) const {
  const Lighting& light = environment_.lighting;
  if (!params_.faults.light || environment_.sun_patches.empty() || light.sunThroughWindow() <= 0.0)
    return;
  // The bounce varies slowly over a surface: its irradiance vector is worked out at the centre
  // pixel of each block of kStripRows x kStripRows pixels and shared by the block's pixels, each
  // taking its own normal's share (a block whose centre has no surface gets none).
  const auto sun_counts = static_cast<float>(
      ir_camera_.backgroundCounts(1.0, ir_camera_.inBand(light.sunThroughWindow())));
  const auto visible = static_cast<float>(params_.read_noise_dn);
  const int w = intrinsics_.width;
  const std::size_t at = ringOffset(row_begin);
  float* background = scratch.ring.background.data() + at;
  const float* reflectance = scratch.ring.reflectance.data() + at;
  std::uint8_t* light_class = scratch.ring.light_class.data() + at;
  const HitImage& hits = scratch.hits;
  const RayDirections& rays = scratch.world_rays;
  const Eigen::Vector3d origin = T_world_camera_.translation();
  const int rows = row_end - row_begin;
  const int centre_row = std::min(kStripRows / 2, rows - 1);
  for (int u0 = 0; u0 < w; u0 += kStripRows) {
    const int u1 = std::min(u0 + kStripRows, w);
    const auto centre =
        static_cast<std::size_t>(centre_row * w + std::min(u0 + kStripRows / 2, u1 - 1));
    if (hits.surface_id[centre] < 0) continue;
    const Eigen::Vector3d point =
        origin + static_cast<double>(hits.distance_m[centre]) *
                     Eigen::Vector3d(rays.x[centre], rays.y[centre], rays.z[centre]);
    const Eigen::Vector3f bounce =
        (sun_counts * patchIrradianceVector(environment_.sun_patches, point)).cast<float>();
    for (int v = 0; v < rows; ++v) {
      for (int u = u0; u < u1; ++u) {
        const auto i = static_cast<std::size_t>(v * w + u);
        if (hits.surface_id[i] < 0) continue;
        const float facing = hits.normal_x[i] * bounce.x() + hits.normal_y[i] * bounce.y() +
                             hits.normal_z[i] * bounce.z();
        const float counts = reflectance[i] * std::max(0.0f, facing);
        background[i] += counts;
        light_class[i] =
            static_cast<std::uint8_t>(light_class[i] | (counts > visible ? kIndirectLit : 0));
      }
    }
  }
}

void Kinect::Impl::copyGroundTruth(int row_begin, int row_end, const BandScratch& scratch) {
  const std::size_t count = static_cast<std::size_t>(row_end - row_begin) * intrinsics_.width;
  const std::size_t begin = static_cast<std::size_t>(row_begin) * intrinsics_.width;
  const std::size_t at = ringOffset(row_begin);
  std::copy_n(scratch.hits.surface_id.data(), count, surface_id_.data() + begin);
  std::copy_n(scratch.ring.true_depth.data() + at, count, true_depth_.data() + begin);
  for (std::size_t k = 0; k < count; ++k)
    sunlit_[begin + k] = (scratch.ring.light_class[at + k] & kSunlit) != 0 ? 1 : 0;
  std::copy_n(scratch.ring.shadowed.data() + at, count, shadowed_.data() + begin);
  std::copy_n(scratch.ring.dot_counts.data() + at, count, dot_counts_.data() + begin);
  std::copy_n(scratch.ring.background.data() + at, count, background_counts_.data() + begin);
}

void Kinect::Impl::markProjectorShadows(int row_begin, int row_end, BandScratch& scratch) const {
  // The sweep writes every byte of the strip's rows; with the fault off, the ring's shadow bytes
  // keep the zeros they were made with.
  if (!params_.faults.projector_shadows) return;
  const std::size_t begin = ringOffset(row_begin);
  markProjectorShadowRows(scratch.ring.true_depth.data() + begin, intrinsics_.width,
                          row_end - row_begin,
                          static_cast<float>(intrinsics_.fx_px * params_.projector_offset_x_m),
                          params_.projector_offset_x_m > 0.0, scratch.projector_column,
                          scratch.ring.shadowed.data() + begin);
}

void Kinect::Impl::prepareSourceTermsForRows(int row_begin, int row_end,
                                             BandScratch& scratch) const {
  TermRing& ring = scratch.ring;
  const int height = intrinsics_.height;
  for (int v = row_begin; v < row_end; ++v) {
    const std::size_t at = ringOffset(v);
    SourceTermRow row;
    row.width = intrinsics_.width;
    row.true_depth_m = ring.true_depth.data() + at;
    row.true_depth_above_m = ring.true_depth.data() + (v > 0 ? ringOffset(v - 1) : at);
    row.true_depth_below_m = ring.true_depth.data() + (v + 1 < height ? ringOffset(v + 1) : at);
    row.cos_incidence = ring.cos_incidence.data() + at;
    row.dot_counts = ring.dot_counts.data() + at;
    row.background_counts = ring.background.data() + at;
    row.shadowed = ring.shadowed.data() + at;
    row.light_class = ring.light_class.data() + at;
    row.lateral_sigma_px = ring.lateral_sigma_px.data() + at;
    row.keep_probability = ring.keep.data() + at;
    row.noise_sigma_m = ring.noise_sigma_m.data() + at;
    row.padded_depth_scratch = scratch.padded_depth.data();
    sourceTermsForRow(row, angle_tables_, source_constants_);
  }

  if (!sun_blinding_) return;
  // The sun seen through a window blinds the image around it.
  const auto cos_blind = static_cast<float>(std::cos(params_.sun_blind_radius_deg * kDegToRad));
  const auto blind_radius = static_cast<float>(params_.sun_blind_radius_deg * kDegToRad);
  for (int v = row_begin; v < row_end; ++v) {
    float* keep = ring.keep.data() + ringOffset(v);
    for (int u = 0; u < intrinsics_.width; ++u) {
      const float c = cameraRay(u, v).dot(sun_direction_camera_);
      if (c > cos_blind && keep[u] > 0.0f) {
        const float fraction = std::acos(std::min(1.0f, c)) / blind_radius;
        keep[u] *= fraction * fraction;
      }
    }
  }
}

Eigen::Vector3f Kinect::Impl::cameraRay(int u, int v) const {
  return unitCameraRay(camera_rays_.x[u], camera_rays_.y[v]);
}

void Kinect::Impl::applyFaultsToRows(std::uint64_t frame_index, int row_begin, int row_end,
                                     const BandScratch& scratch, nav::DepthFrame& out,
                                     KinectFrameStats& stats) const {
  FaultImages images;
  images.width = intrinsics_.width;
  images.height = intrinsics_.height;
  images.ring_rows = ring_rows_;
  images.true_depth_m = scratch.ring.true_depth.data();
  images.lateral_sigma_px = scratch.ring.lateral_sigma_px.data();
  images.keep_probability = scratch.ring.keep.data();
  images.noise_sigma_m = scratch.ring.noise_sigma_m.data();
  images.light_class = scratch.ring.light_class.data();
  images.depth_m = out.depth_m.data();
  FaultConstants constants = fault_constants_;
  constants.frame_key = random_.frameKey(frame_index);
  faultsForRows(images, constants, row_begin, row_end, stats);
}

void Kinect::Impl::capture(RayCaster& caster, const Eigen::Isometry3d& T_world_base,
                           std::uint64_t frame_index, double stamp_s, nav::DepthFrame& out) {
  T_world_camera_ = T_world_base * mount_.T_base_camera();
  caster.sync();
  camera_.origin = T_world_camera_.translation().cast<float>();
  camera_.world_from_camera = T_world_camera_.linear().cast<float>();
  caster.prepareCamera(camera_);
  prepareSunBlinding(caster);
  out.intrinsics = intrinsics_;
  out.stamp_s = stamp_s;
  out.depth_m.resize(static_cast<std::size_t>(intrinsics_.width) * intrinsics_.height);
  forEachBand(params_.threads, intrinsics_.height, kStripRows, [&](int band, int begin, int end) {
    auto& stats = band_stats_[static_cast<std::size_t>(band)];
    stats = {};
    runBand(caster, frame_index, begin, end, scratch_[static_cast<std::size_t>(band)], out, stats);
  });
  stats_ = {};
  for (const auto& s : band_stats_) stats_ += s;
}

Kinect::Kinect(const KinectParams& params, const nav::CameraMount& mount, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(params, mount, seed)) {}

Kinect::~Kinect() = default;
Kinect::Kinect(Kinect&&) noexcept = default;
Kinect& Kinect::operator=(Kinect&&) noexcept = default;

void Kinect::setEnvironment(const KinectEnvironment& environment) {
  impl_->setEnvironment(environment);
}

void Kinect::capture(RayCaster& caster, const Eigen::Isometry3d& T_world_base,
                     std::uint64_t frame_index, double stamp_s, nav::DepthFrame& out) {
  impl_->capture(caster, T_world_base, frame_index, stamp_s, out);
}

bool Kinect::stream(RayCaster& caster, const Eigen::Isometry3d& T_world_base,
                    std::uint64_t frame_index, double stamp_s, nav::DepthFrame& out) {
  if (!impl_->firmware_.deliversSlot()) return false;
  impl_->capture(caster, T_world_base, frame_index, stamp_s, out);
  impl_->firmware_.judge(impl_->stats_);
  return true;
}

const KinectFirmware& Kinect::firmware() const { return impl_->firmware_; }

const KinectParams& Kinect::params() const { return impl_->params_; }

const nav::CameraMount& Kinect::mount() const { return impl_->mount_; }

const nav::CameraIntrinsics& Kinect::intrinsics() const { return impl_->intrinsics_; }

void Kinect::recordGroundTruth(bool on) { impl_->recordGroundTruth(on); }

const std::vector<std::int32_t>& Kinect::lastSurfaceIds() const { return impl_->surface_id_; }

const std::vector<float>& Kinect::lastTrueDepth() const { return impl_->true_depth_; }

const std::vector<std::uint8_t>& Kinect::lastSunlit() const { return impl_->sunlit_; }

const std::vector<std::uint8_t>& Kinect::lastShadowed() const { return impl_->shadowed_; }

const std::vector<float>& Kinect::lastDotCounts() const { return impl_->dot_counts_; }

const std::vector<float>& Kinect::lastBackgroundCounts() const { return impl_->background_counts_; }

const KinectFrameStats& Kinect::lastStats() const { return impl_->stats_; }

double Kinect::lateralSigmaPx(double incidence_rad) const {
  return impl_->lateralSigmaPx(incidence_rad);
}

double Kinect::quantisationStep(double z_m) const { return impl_->quantisationStep(z_m); }

}  // namespace corridor::sensors
