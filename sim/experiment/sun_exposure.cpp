#include "sim/experiment/sun_exposure.h"

#include <Eigen/Geometry>

#include "sim/geometry/footprint_geometry.h"

namespace corridor::sim::experiment {

bool sunReachesRobot(const std::vector<std::vector<Eigen::Vector2d>>& sunlit_patches,
                     const nav::Pose2& pose, const spec::FootprintSpec& footprint,
                     double ahead_m) {
  // The strip from the footprint's rear edge to ahead_m past its front edge.
  const double rear = -footprint.rear_m;
  const double front = footprint.front_m + ahead_m;
  const Eigen::Vector2d centre =
      Eigen::Vector2d(pose.x_m, pose.y_m) +
      Eigen::Rotation2Dd(pose.yaw_rad) * Eigen::Vector2d(0.5 * (front + rear), 0.0);
  const geometry::Polygon strip =
      geometry::rectangle(centre, pose.yaw_rad, 0.5 * (front - rear), 0.5 * footprint.width_m);
  for (const auto& patch : sunlit_patches) {
    if (geometry::convexOverlap(patch, strip)) return true;
  }
  return false;
}

}  // namespace corridor::sim::experiment
