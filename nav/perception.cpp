// One of the two translation units of nav/ that see PCL (with plane_segmentation.cpp): its
// headers are heavy and its types stay out of every public header.
#include "nav/perception.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <pcl/ModelCoefficients.h>
#include <pcl/console/print.h>
#include <pcl/PointIndices.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <Eigen/Eigenvalues>

#include "nav/ground_transform.h"
#include "nav/plane_segmentation.h"

namespace corridor::nav {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// Least-squares plane (unit normal, d) through points, normal oriented like `towards`.
bool fitPlane(const Cloud& cloud, const std::vector<int>& indices, const Eigen::Vector3d& towards,
              Eigen::Vector4d& plane) {
  if (indices.size() < 3) return false;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const int i : indices) mean += cloud[i].getVector3fMap().cast<double>();
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const int i : indices) {
    const Eigen::Vector3d d = cloud[i].getVector3fMap().cast<double>() - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() != Eigen::Success) return false;
  // Eigenvalues come in increasing order: the normal is the direction of least spread.
  Eigen::Vector3d normal = solver.eigenvectors().col(0);
  if (normal.dot(towards) < 0.0) normal = -normal;
  plane << normal, -normal.dot(mean);
  return true;
}

}  // namespace

struct Perception::Impl {
  explicit Impl(const PerceptionParams& p) : params(p), detector(p.lines), result(p.grid) {
    sampled.reset(new Cloud);
    voxels.reset(new Cloud);
    remaining.reset(new pcl::Indices);
    voxel_filter.setLeafSize(static_cast<float>(p.voxel_leaf_m), static_cast<float>(p.voxel_leaf_m),
                             static_cast<float>(p.voxel_leaf_m));
    // A plane model whose normal must lie near the expected floor normal (the prior), plain
    // RANSAC with adaptive early stopping. SACSegmentation builds its model and RANSAC afresh
    // per call with PCL's fixed seed (random = false): each frame samples the same way whatever
    // came before, and no state is shared between instances.
    segmentation.setModelType(pcl::SACMODEL_PERPENDICULAR_PLANE);
    segmentation.setMethodType(pcl::SAC_RANSAC);
    segmentation.setDistanceThreshold(p.ransac_distance_m);
    segmentation.setMaxIterations(p.ransac_max_iterations);
    segmentation.setProbability(p.ransac_probability);
    segmentation.setEpsAngle(p.floor_normal_tolerance_rad);
    segmentation.setOptimizeCoefficients(false);  // refitted below, in double
    segmentation.setNumberOfThreads(-1);
  }

  void backProject(const DepthFrame& frame);
  void findFloor(const CameraMount& nominal);
  void classify();
  void updateMaps();

  PerceptionParams params;
  SkirtingLineDetector detector;
  PerceptionResult result;
  bool have_pose = false;

  // Per-frame buffers, reused.
  CameraIntrinsics ray_intrinsics{0, 0, 0, 0, 0, 0};
  std::vector<float> ray_x;  // (u - cx) / fx per column
  std::vector<float> ray_y;  // (v - cy) / fy per row
  Cloud::Ptr sampled;
  Cloud::Ptr voxels;
  pcl::VoxelGrid<pcl::PointXYZ> voxel_filter;
  PlaneSegmentation segmentation;
  pcl::IndicesPtr remaining;
  pcl::Indices next_remaining;
  pcl::PointIndices plane_inliers;
  pcl::ModelCoefficients plane_coefficients;
  std::vector<int> floor_indices;
  std::vector<Eigen::Vector3f> voxels_base;
  std::vector<unsigned char> is_floor;
  std::vector<Eigen::Vector2f> floor_points_base;
};

void Perception::Impl::backProject(const DepthFrame& frame) {
  const CameraIntrinsics& in = frame.intrinsics;
  if (in.width != ray_intrinsics.width || in.height != ray_intrinsics.height ||
      in.fx_px != ray_intrinsics.fx_px || in.fy_px != ray_intrinsics.fy_px ||
      in.cx_px != ray_intrinsics.cx_px || in.cy_px != ray_intrinsics.cy_px) {
    ray_intrinsics = in;
    ray_x.resize(in.width);
    ray_y.resize(in.height);
    for (int u = 0; u < in.width; ++u) ray_x[u] = static_cast<float>((u - in.cx_px) / in.fx_px);
    for (int v = 0; v < in.height; ++v) ray_y[v] = static_cast<float>((v - in.cy_px) / in.fy_px);
  }
  // Organised sub-sampling first: the voxel grid then sorts a few thousand points, not 300 k.
  int stride = params.subsample_stride_px;
  if (stride == 0) {
    const double spacing_px =
        params.voxel_leaf_m * std::min(in.fx_px, in.fy_px) / params.max_depth_m;
    stride = std::max(1, static_cast<int>(std::floor(spacing_px)));
  }
  PerceptionCounts& counts = result.counts;
  counts.stride_px = stride;
  const float z_min = static_cast<float>(params.min_depth_m);
  const float z_max = static_cast<float>(params.max_depth_m);
  Cloud& cloud = *sampled;
  cloud.clear();
  // Centre the sampling lattice in each stride cell.
  const int offset = stride / 2;
  for (int v = offset; v < in.height; v += stride) {
    const float* row = &frame.depth_m[static_cast<std::size_t>(v) * in.width];
    const float ry = ray_y[v];
    for (int u = offset; u < in.width; u += stride) {
      ++counts.sampled_pixels;
      const float z = row[u];
      // NaN fails both comparisons.
      if (!(z >= z_min && z <= z_max)) continue;
      cloud.push_back(pcl::PointXYZ(ray_x[u] * z, ry * z, z));
    }
  }
  counts.sampled_points = static_cast<int>(cloud.size());
}

void Perception::Impl::findFloor(const CameraMount& nominal) {
  const Eigen::Vector3d prior_up = expectedFloorNormal(nominal.pitch_down_rad);
  const double cos_tolerance = std::cos(params.floor_normal_tolerance_rad);
  const std::size_t n = voxels->size();
  remaining->resize(n);
  for (std::size_t i = 0; i < n; ++i) (*remaining)[i] = static_cast<int>(i);
  segmentation.setInputCloud(voxels);
  segmentation.setAxis(prior_up.cast<float>());

  FloorPlane& floor = result.floor;
  for (int plane = 0; plane < params.max_planes; ++plane) {
    if (remaining->size() < static_cast<std::size_t>(params.floor_min_inliers)) break;
    segmentation.setIndices(remaining);
    segmentation.segment(plane_inliers, plane_coefficients);
    ++result.counts.planes_tried;
    const std::vector<int>& inliers = plane_inliers.indices;
    if (inliers.size() < static_cast<std::size_t>(params.floor_min_inliers) ||
        plane_coefficients.values.size() != 4) {
      break;
    }
    const FloorPlane candidate =
        floorFromPlane(Eigen::Vector4f(plane_coefficients.values.data()).cast<double>());
    // Section III.A: a horizontal plane (the model enforces the normal) is the floor when it is
    // below the sensor, i.e. its normal towards the camera points up, at about the mount height.
    const bool below =
        candidate.found && candidate.coefficients_camera.head<3>().dot(prior_up) > cos_tolerance;
    if (below &&
        std::abs(candidate.height_m - nominal.height_m) <= params.floor_height_tolerance_m) {
      floor_indices.assign(inliers.begin(), inliers.end());
      break;
    }
    // Not the floor (a box top, a ceiling): drop its points and look again. Both lists are
    // ascending, so a merge keeps what is left.
    next_remaining.clear();
    std::set_difference(remaining->begin(), remaining->end(), inliers.begin(), inliers.end(),
                        std::back_inserter(next_remaining));
    remaining->swap(next_remaining);
  }
  if (floor_indices.empty()) return;

  // Refine: least squares on the inliers, then re-select the inliers against the refined plane
  // among all voxels and fit again.
  Eigen::Vector4d plane;
  for (int iteration = 0; iteration < 2; ++iteration) {
    if (!fitPlane(*voxels, floor_indices, prior_up, plane)) return;
    floor_indices.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const double distance =
          plane.head<3>().dot((*voxels)[i].getVector3fMap().cast<double>()) + plane[3];
      if (std::abs(distance) <= params.ransac_distance_m)
        floor_indices.push_back(static_cast<int>(i));
    }
  }
  if (!fitPlane(*voxels, floor_indices, prior_up, plane)) return;
  FloorPlane refined = floorFromPlane(plane);
  if (!refined.found || refined.coefficients_camera.head<3>().dot(prior_up) <= cos_tolerance ||
      std::abs(refined.height_m - nominal.height_m) > params.floor_height_tolerance_m) {
    return;
  }
  double sum_sq = 0.0;
  for (const int i : floor_indices) {
    const double distance =
        refined.coefficients_camera.head<3>().dot((*voxels)[i].getVector3fMap().cast<double>()) +
        refined.coefficients_camera[3];
    sum_sq += distance * distance;
  }
  refined.inliers = static_cast<int>(floor_indices.size());
  refined.rms_m = std::sqrt(sum_sq / std::max<std::size_t>(1, floor_indices.size()));
  floor = refined;
}

void Perception::Impl::classify() {
  // Eq. 2 for every voxel, then split by height above the floor.
  const Eigen::Matrix3f rotation = result.T_base_camera.linear().cast<float>();
  const Eigen::Vector3f translation = result.T_base_camera.translation().cast<float>();
  const float band = static_cast<float>(params.floor_band_m);
  const float boundary_top = static_cast<float>(params.boundary_height_fraction * result.height_m);
  const float obstacle_top = static_cast<float>(params.obstacle_max_height_m);
  PerceptionCounts& counts = result.counts;
  const std::size_t n = voxels->size();
  voxels_base.resize(n);
  is_floor.assign(n, 0);
  floor_points_base.clear();
  result.obstacle_points_base.clear();
  result.boundary_points_base.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f p = rotation * (*voxels)[i].getVector3fMap() + translation;
    voxels_base[i] = p;
    if (p.z() < -band) {
      ++counts.below_floor_points;
    } else if (p.z() <= band) {
      ++counts.floor_points;
      is_floor[i] = 1;
      floor_points_base.push_back(p.head<2>());
    } else {
      ++counts.non_floor_points;
      if (p.z() <= boundary_top) result.boundary_points_base.push_back(p);
      if (p.z() <= obstacle_top) result.obstacle_points_base.push_back(p);
    }
  }
  counts.boundary_points = static_cast<int>(result.boundary_points_base.size());
  counts.obstacle_points = static_cast<int>(result.obstacle_points_base.size());
}

void Perception::Impl::updateMaps() {
  // Without a floor the heights are only nominal: keep obstacle evidence (safer to see a wall
  // than not), but mark no free space and no skirting. The paper's method, which takes Eq. 2's
  // T and theta from the floor, maps nothing then.
  const bool floor_found = result.floor.found;
  if (floor_found || params.nominal_mount_without_floor) {
    for (const Eigen::Vector3f& p : result.obstacle_points_base) {
      result.obstacle_grid.addObstacle(p.head<2>().cast<double>());
    }
  }
  if (floor_found) {
    for (const Eigen::Vector2f& p : floor_points_base) {
      result.obstacle_grid.addFree(p.cast<double>());
      result.skirting_grid.addFree(p.cast<double>());
    }
    for (const WallSide side : {WallSide::kLeft, WallSide::kRight}) {
      for (const int i : detector.inlierIndices(side)) {
        result.skirting_grid.addObstacle(result.boundary_points_base[i].head<2>().cast<double>());
      }
    }
  }
  result.obstacle_grid.commitFrame();
  result.skirting_grid.commitFrame();
}

Perception::Perception(const PerceptionParams& params) {
  params.validate();
  impl_ = std::make_unique<Impl>(params);
}

Perception::~Perception() = default;
Perception::Perception(Perception&&) noexcept = default;
Perception& Perception::operator=(Perception&&) noexcept = default;

void Perception::reset() { impl_->have_pose = false; }

const PerceptionResult& Perception::result() const { return impl_->result; }

const PerceptionParams& Perception::params() const { return impl_->params; }

const PerceptionResult& Perception::process(const DepthFrame& frame, const CameraMount& nominal,
                                            const Pose2& pose_odom_base) {
  nominal.validate();
  Impl& s = *impl_;
  PerceptionResult& r = s.result;
  const bool empty = frame.depth_m.empty();
  if (!empty) {
    frame.intrinsics.validate();
    const std::size_t expected =
        static_cast<std::size_t>(frame.intrinsics.width) * frame.intrinsics.height;
    if (frame.depth_m.size() != expected) {
      throw std::invalid_argument(
          "DepthFrame.depth_m: expected width * height = " + std::to_string(expected) +
          " values, got " + std::to_string(frame.depth_m.size()));
    }
  }

  // Start the frame: the maps follow the robot first, whatever this frame holds.
  if (!s.have_pose) {
    r.obstacle_grid.reset(pose_odom_base);
    r.skirting_grid.reset(pose_odom_base);
    s.have_pose = true;
  } else {
    r.obstacle_grid.moveTo(pose_odom_base);
    r.skirting_grid.moveTo(pose_odom_base);
  }
  r.stamp_s = frame.stamp_s;
  r.counts = PerceptionCounts{};
  r.floor = FloorPlane{};
  r.left = SkirtingLine{};
  r.right = SkirtingLine{};
  r.height_m = nominal.height_m;
  r.pitch_down_rad = nominal.pitch_down_rad;
  r.used_nominal_mount = true;
  r.T_base_camera = groundFromCamera(nominal.height_m, nominal.pitch_down_rad, nominal.forward_m,
                                     nominal.lateral_m);
  r.obstacle_points_base.clear();
  r.boundary_points_base.clear();
  s.floor_indices.clear();
  s.floor_points_base.clear();
  s.voxels->clear();

  // Step 1: sub-sample, back-project, voxel grid.
  if (!empty) s.backProject(frame);
  if (r.counts.sampled_points == 0) {
    r.status = PerceptionStatus::kEmptyFrame;
    return r;
  }
  s.voxel_filter.setInputCloud(s.sampled);
  s.voxel_filter.filter(*s.voxels);
  r.counts.voxel_points = static_cast<int>(s.voxels->size());

  // Step 2: the floor, and from it the camera's actual height and pitch.
  s.findFloor(nominal);
  if (r.floor.found) {
    r.height_m = r.floor.height_m;
    r.pitch_down_rad = r.floor.pitch_down_rad;
    r.used_nominal_mount = false;
    // Step 3: Eq. 2 with the estimated T and theta.
    r.T_base_camera =
        groundFromCamera(r.height_m, r.pitch_down_rad, nominal.forward_m, nominal.lateral_m);
  }
  s.classify();

  // Step 4: skirting lines, only where a floor was seen for the walls to meet.
  if (r.floor.found) {
    s.detector.detect(r.boundary_points_base);
    r.left = s.detector.line(WallSide::kLeft);
    r.right = s.detector.line(WallSide::kRight);
    r.counts.left_inliers = r.left.inliers;
    r.counts.right_inliers = r.right.inliers;
  }

  // Step 5: the two local maps.
  s.updateMaps();

  // Step 6: the status.
  const int walls = (r.left.found ? 1 : 0) + (r.right.found ? 1 : 0);
  if (!r.floor.found) {
    r.status = PerceptionStatus::kNoFloor;
  } else if (walls == 0) {
    r.status = PerceptionStatus::kNoWalls;
  } else if (walls == 1) {
    r.status = PerceptionStatus::kOneWall;
  } else {
    r.status = PerceptionStatus::kOk;
  }
  return r;
}

void silencePclConsole() { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }

}  // namespace corridor::nav
