#include "sim/experiment/frame_evidence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace corridor::sim::experiment {

namespace {

Eigen::Vector2d toWorld(const nav::Pose2& pose_world_base, const Eigen::Vector2d& point_base) {
  const nav::Pose2 p = pose_world_base.compose({point_base.x(), point_base.y(), 0.0});
  return {p.x_m, p.y_m};
}

// The centres of the grid's occupied cells, in the world frame.
std::vector<Eigen::Vector2d> occupiedCellsWorld(const nav::OccupancyGrid& grid,
                                                const nav::Pose2& pose_world_base) {
  std::vector<Eigen::Vector2d> cells;
  const float threshold = grid.params().occupied_log_odds;
  const int n = grid.cellsPerSide();
  // The pose's rotation once, not per cell: a frame has hundreds of occupied cells.
  const Eigen::Rotation2Dd rotation(pose_world_base.yaw_rad);
  const Eigen::Vector2d origin(pose_world_base.x_m, pose_world_base.y_m);
  for (int iy = 0; iy < n; ++iy) {
    for (int ix = 0; ix < n; ++ix) {
      if (grid.cellLogOdds(ix, iy) > threshold) {
        cells.push_back(origin + rotation * grid.cellCentreBase(ix, iy));
      }
    }
  }
  return cells;
}

// distanceToFootprint with the footprint's rotation worked out once, for many points.
struct FootprintFrame {
  explicit FootprintFrame(const SolidFootprint& f)
      : centre(f.centre_m), half(f.half_m), c(std::cos(f.yaw_rad)), s(std::sin(f.yaw_rad)) {}
  [[nodiscard]] double distance(const Eigen::Vector2d& point_m) const {
    // Into the footprint's own axes, where it is the box |x| <= half.x, |y| <= half.y.
    const Eigen::Vector2d d = point_m - centre;
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
  }
  Eigen::Vector2d centre;
  Eigen::Vector2d half;
  double c;
  double s;
};

bool anyWithin(const std::vector<Eigen::Vector2d>& points, const FootprintFrame& footprint,
               double margin_m) {
  return std::any_of(points.begin(), points.end(),
                     [&](const Eigen::Vector2d& p) { return footprint.distance(p) <= margin_m; });
}

}  // namespace

double distanceToFootprint(const Eigen::Vector2d& point_m, const SolidFootprint& footprint) {
  return FootprintFrame(footprint).distance(point_m);
}

double skirtingLineError(const nav::SkirtingLine& line, const nav::Pose2& pose_world_base,
                         const std::vector<SolidFootprint>& skirting) {
  if (!line.found || skirting.empty()) return std::numeric_limits<double>::quiet_NaN();
  constexpr int kSamples = 9;
  std::array<double, kSamples> distances{};
  for (int i = 0; i < kSamples; ++i) {
    const double t = static_cast<double>(i) / (kSamples - 1);
    const Eigen::Vector2d p =
        toWorld(pose_world_base, line.start_m + t * (line.end_m - line.start_m));
    double nearest = std::numeric_limits<double>::infinity();
    for (const SolidFootprint& s : skirting) nearest = std::min(nearest, distanceToFootprint(p, s));
    distances[static_cast<std::size_t>(i)] = nearest;
  }
  std::nth_element(distances.begin(), distances.begin() + kSamples / 2, distances.end());
  return distances[kSamples / 2];
}

std::vector<BodyEvidence> bodyEvidence(const std::vector<std::int32_t>& surface_ids,
                                       const nav::OccupancyGrid& grid,
                                       const nav::Pose2& pose_world_base,
                                       const std::vector<SolidFootprint>& solids, double margin_m) {
  std::vector<int> pixels(solids.size(), 0);
  for (const std::int32_t id : surface_ids) {
    if (id >= 0 && static_cast<std::size_t>(id) < solids.size()) ++pixels[id];
  }
  const std::vector<Eigen::Vector2d> occupied = occupiedCellsWorld(grid, pose_world_base);
  // Only solids that reach into the grid's window can hold one of its cells.
  const Eigen::Vector2d robot(pose_world_base.x_m, pose_world_base.y_m);
  const double window_reach = std::sqrt(0.5) * grid.params().size_m + margin_m;
  std::vector<BodyEvidence> bodies;
  for (std::size_t id = 0; id < solids.size(); ++id) {
    const SolidFootprint& s = solids[id];
    if (s.floor) continue;
    const FootprintFrame frame(s);
    const bool in_grid =
        frame.distance(robot) <= window_reach && anyWithin(occupied, frame, margin_m);
    if (pixels[id] == 0 && !in_grid) continue;
    const double fraction =
        surface_ids.empty() ? 0.0 : static_cast<double>(pixels[id]) / surface_ids.size();
    bodies.push_back({s.name, fraction, in_grid});
  }
  return bodies;
}

}  // namespace corridor::sim::experiment
