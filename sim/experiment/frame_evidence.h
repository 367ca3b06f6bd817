#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "nav/occupancy_grid.h"
#include "nav/pose2.h"
#include "nav/skirting_line.h"
#include "sim/experiment/failure_cause.h"

namespace corridor::sim::experiment {

/// A solid's rectangle on the floor, in the world frame, as it stands now.
struct SolidFootprint {
  std::string name;                                    ///< the body's name
  Eigen::Vector2d centre_m = Eigen::Vector2d::Zero();  ///< its centre (world x, y)
  double yaw_rad = 0.0;                                ///< its turn about world z
  Eigen::Vector2d half_m = Eigen::Vector2d::Zero();    ///< half extents along its own x and y
  bool floor = false;  ///< the floor, which is never an obstacle and never listed
};

/// Distance from a world point to the footprint (0 inside or on it).
[[nodiscard]] double distanceToFootprint(const Eigen::Vector2d& point_m,
                                         const SolidFootprint& footprint);

/// How far a detected skirting line (robot base frame) lies from the true skirting: its inlier
/// extent, placed in the world by the true pose `pose_world_base`, sampled at nine evenly spaced
/// points, each point's distance to the nearest of `skirting`, and the median of those (so that
/// a line running past a door recess or a pillar's end is judged by most of its length). NaN
/// when the line was not found or `skirting` is empty.
[[nodiscard]] double skirtingLineError(const nav::SkirtingLine& line,
                                       const nav::Pose2& pose_world_base,
                                       const std::vector<SolidFootprint>& skirting);

/// The bodies one frame had in view or in its obstacle grid. `solids` are indexed by body id (as
/// the world's solids); `surface_ids` is the Kinect's per-pixel ground truth (the body each
/// nominal ray met first, -1 for none), giving each body's view fraction; an occupied cell of
/// `grid` (base frame at the odometry pose), placed in the world by the true pose
/// `pose_world_base`, lies on a body when its centre is within `margin_m` of the body's footprint.
/// In body-id order; the floor and bodies neither in view nor in the grid are left out.
[[nodiscard]] std::vector<BodyEvidence> bodyEvidence(const std::vector<std::int32_t>& surface_ids,
                                                     const nav::OccupancyGrid& grid,
                                                     const nav::Pose2& pose_world_base,
                                                     const std::vector<SolidFootprint>& solids,
                                                     double margin_m);

}  // namespace corridor::sim::experiment
