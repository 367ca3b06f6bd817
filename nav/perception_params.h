#pragma once

#include <numbers>

#include "nav/occupancy_grid.h"
#include "nav/param_fields.h"
#include "nav/skirting_line_detector.h"

namespace corridor::nav {

/// Parameters of the perception pipeline of Section III, step by step, with the paper's values
/// where it gives them and measured ones where it does not (see README, "Perception").
struct PerceptionParams {
  // Step 1: back-projection and voxel grid.
  double voxel_leaf_m = 0.04;  ///< pcl::VoxelGrid leaf
  /// Take every n-th pixel of every n-th row before the voxel grid. 0 = automatic: the largest
  /// stride whose pixel footprint at max_depth_m, across the line of sight, stays within one
  /// leaf (5 px at VGA, 2 px at QVGA for 4 cm and 4 m). Surfaces seen at grazing angles (the far
  /// floor, the walls) then fill fewer voxels than the full frame would (3.5 k instead of 8 k
  /// at VGA in the corridor); the floor and lines stay within their tolerances (README).
  int subsample_stride_px = 0;
  double min_depth_m = 0.3;  ///< depths outside [min, max] are ignored
  double max_depth_m = 4.0;

  // Step 2: RANSAC floor plane.
  double ransac_distance_m = 0.02;  ///< inlier distance (above half the far quantisation step)
  int ransac_max_iterations = 200;  ///< cap; RANSAC stops earlier at ransac_probability
  double ransac_probability = 0.99;
  /// The plane model only accepts normals within this angle of the normal the nominal pitch
  /// predicts: the prior. 10 deg admits a mount tilted 4 deg off nominal with margin.
  double floor_normal_tolerance_rad = 10.0 * std::numbers::pi / 180.0;
  /// A horizontal plane is the floor when the camera is above it by the nominal height +- this.
  double floor_height_tolerance_m = 0.15;
  int floor_min_inliers = 40;  ///< voxels
  int max_planes = 3;          ///< horizontal planes tried (box tops are removed in turn)

  // Step 3: ground frame and floor removal.
  double floor_band_m = 0.02;  ///< points within this height of the floor are floor

  // Step 4: skirting lines.
  /// The paper analyses the vertically lower half: points from floor_band_m up to this
  /// fraction of the camera height feed the Hough transform.
  double boundary_height_fraction = 0.5;
  SkirtingLineParams lines;

  // Step 5: local maps.
  double obstacle_max_height_m = 0.5;  ///< robot height: non-floor points up to it are obstacles
  OccupancyGridParams grid;
  /// Without a floor, map the obstacles placed by the nominal mount (NavigationAdditions'
  /// nominal_mount_without_floor, set by the Navigator).
  bool nominal_mount_without_floor = true;

  /// Throws std::invalid_argument naming the field, its rule and the bad value (of any part).
  void validate() const;
  /// The field list (see nav/param_fields.h): keys as a scenario's `perception` mapping.
  template <class Self, class V>
  requires FieldsOf<Self, PerceptionParams>
  static void fields(Self& self, V& v) {
    v.number("voxel_leaf_m", self.voxel_leaf_m, Unit::kMetres, Bounds::openClosed(0.0, 1.0));
    v.number("subsample_stride_px", self.subsample_stride_px, Unit::kPixels, Bounds::closed(0, 64));
    v.number("min_depth_m", self.min_depth_m, Unit::kMetres, Bounds::above(0.0));
    v.number("max_depth_m", self.max_depth_m, Unit::kMetres, Bounds::openClosed(0.0, 100.0));
    v.number("ransac_distance_m", self.ransac_distance_m, Unit::kMetres, Bounds::above(0.0));
    v.number("ransac_max_iterations", self.ransac_max_iterations, Unit::kNone,
             Bounds::closed(1, 1e6));
    v.number("ransac_probability", self.ransac_probability, Unit::kNone, Bounds::open(0.0, 1.0));
    v.number("floor_normal_tolerance_deg", self.floor_normal_tolerance_rad, Unit::kRadians,
             Bounds::open(0.0, std::numbers::pi / 4));
    v.number("floor_height_tolerance_m", self.floor_height_tolerance_m, Unit::kMetres,
             Bounds::above(0.0));
    v.number("floor_min_inliers", self.floor_min_inliers, Unit::kNone, Bounds::closed(3, 1e6));
    v.number("max_planes", self.max_planes, Unit::kNone, Bounds::closed(1, 20));
    v.number("floor_band_m", self.floor_band_m, Unit::kMetres, Bounds::above(0.0));
    v.number("boundary_height_fraction", self.boundary_height_fraction, Unit::kNone,
             Bounds::openClosed(0.0, 1.0));
    v.group("lines", self.lines);
    v.number("obstacle_max_height_m", self.obstacle_max_height_m, Unit::kMetres,
             Bounds::above(0.0));
    v.group("grid", self.grid);
    v.flag("nominal_mount_without_floor", self.nominal_mount_without_floor, Access::kCodeOnly);
    v.check("max_depth_m", self.max_depth_m, self.max_depth_m > self.min_depth_m,
            "must be > min_depth_m");
    // Obstacles are the points above the floor band, up to the robot's height.
    v.check("obstacle_max_height_m", self.obstacle_max_height_m,
            self.obstacle_max_height_m > self.floor_band_m, "must be > floor_band_m");
  }
};

}  // namespace corridor::nav
