#include "nav/nd_security_zone.h"

#include <cmath>
#include <numbers>

#include <Eigen/Core>

namespace corridor::nav {
namespace {

// Where a ray from the origin along unit `u` leaves the circle about `centre` of `radius`
// (the origin lies inside it).
double rayLeavesCircle(const Eigen::Vector2d& u, const Eigen::Vector2d& centre, double radius) {
  const double along = u.dot(centre);
  return along + std::sqrt(along * along - (centre.squaredNorm() - radius * radius));
}

// Distance from the origin to the edge of Player's zone along a bearing in [0, pi] (the zone is
// symmetric about the heading).
double zoneEdge(const RobotFootprint& f, double ahead_m, double behind_m, double bearing_rad) {
  const Eigen::Vector2d rear_corner(-f.rear_m, f.half_width_m);
  const Eigen::Vector2d front_corner(f.front_m, f.half_width_m);
  // The side line touches the rear corner's circle (radius behind_m) and the front corner's
  // (radius ahead_m); its outward normal leans back by the angle whose sine is their difference
  // over the robot's length.
  const double length = front_corner.x() - rear_corner.x();
  const double lean_sin = (ahead_m - behind_m) / length;
  const Eigen::Vector2d normal(-lean_sin, std::sqrt(1.0 - lean_sin * lean_sin));
  const Eigen::Vector2d rear_touch = rear_corner + behind_m * normal;
  const Eigen::Vector2d front_touch = front_corner + ahead_m * normal;
  const Eigen::Vector2d behind_corner(rear_corner.x() - behind_m, rear_corner.y());
  const Eigen::Vector2d u(std::cos(bearing_rad), std::sin(bearing_rad));
  if (bearing_rad >= std::atan2(behind_corner.y(), behind_corner.x())) {
    return behind_corner.x() / u.x();  // the line behind the rear
  }
  if (bearing_rad >= std::atan2(rear_touch.y(), rear_touch.x())) {
    return rayLeavesCircle(u, rear_corner, behind_m);
  }
  if (bearing_rad >= std::atan2(front_touch.y(), front_touch.x())) {
    return normal.dot(rear_touch) / normal.dot(u);  // the side line
  }
  if (bearing_rad >= f.frontCornerBearing()) return rayLeavesCircle(u, front_corner, ahead_m);
  return f.frontCornerRadius() + ahead_m;  // the arc ahead
}

}  // namespace

double securityDistance(const NdParams& params, double bearing_rad) {
  if (!params.player_security_zone) return params.security_distance_m;
  const double bearing = std::abs(std::remainder(bearing_rad, 2.0 * std::numbers::pi));
  const double edge =
      zoneEdge(params.footprint, params.avoid_dist_m, 0.25 * params.avoid_dist_m, bearing);
  return edge - params.footprint.outlineDistance(bearing, params.front_arc_outline);
}

}  // namespace corridor::nav
