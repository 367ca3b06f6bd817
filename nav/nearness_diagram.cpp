#include "nav/nearness_diagram.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "nav/nd_security_zone.h"
#include "nav/pose2.h"

namespace corridor::nav {
namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

void RobotFootprint::validate() const { checkFields(*this, "RobotFootprint"); }

double RobotFootprint::boundaryDistance(double bearing_rad) const {
  const double c = std::cos(bearing_rad);
  const double s = std::abs(std::sin(bearing_rad));
  const double inf = std::numeric_limits<double>::infinity();
  const double along = c > 1e-12 ? front_m / c : (c < -1e-12 ? rear_m / -c : inf);
  const double across = s > 1e-12 ? half_width_m / s : inf;
  return std::min(along, across);
}

double RobotFootprint::outlineDistance(double bearing_rad, bool front_arc) const {
  if (front_arc && std::abs(wrapAngle(bearing_rad)) <= frontCornerBearing()) {
    return frontCornerRadius();
  }
  return boundaryDistance(bearing_rad);
}

double RobotFootprint::frontCornerBearing() const { return std::atan2(half_width_m, front_m); }

double RobotFootprint::frontCornerRadius() const { return std::hypot(front_m, half_width_m); }

void NdParams::validate() const { checkFields(*this, "NdParams"); }

void NdParams::usePlayerChoices() {
  player_security_zone = true;
  front_arc_outline = true;
  emergency_stop = true;
  front_contact_guard = true;
  rear_swing_guard = true;
  ls2_from_target = true;
  stop_without_region = true;
  obstacles_on_near_face = true;
}

std::string_view name(NdSituation situation) {
  switch (situation) {
    case NdSituation::kLowSafety1:
      return "LS1";
    case NdSituation::kLowSafety2:
      return "LS2";
    case NdSituation::kHighSafetyGoalRegion:
      return "HSGR";
    case NdSituation::kHighSafetyWideRegion:
      return "HSWR";
    case NdSituation::kHighSafetyNarrowRegion:
      return "HSNR";
    case NdSituation::kNoValley:
      return "no_valley";
    case NdSituation::kEmergencyStop:
      return "emergency_stop";
  }
  return "unknown";
}

std::string_view name(NdTarget target) {
  switch (target) {
    case NdTarget::kGoal:
      return "goal";
    case NdTarget::kFirstDiscontinuity:
      return "first_discontinuity";
    case NdTarget::kLastDiscontinuity:
      return "last_discontinuity";
    case NdTarget::kNone:
      break;
  }
  return "none";
}

NearnessDiagram::NearnessDiagram(const NdParams& params)
    : params_(params), security_ahead_m_(securityDistance(params_, 0.0)) {
  params_.validate();
  const auto n = static_cast<std::size_t>(params_.sectors);
  result_.distance_m.assign(n, -1.0);
  result_.obstacle_angle_rad.assign(n, 0.0);
  result_.clearance_m.assign(n, -1.0);
  result_.boundary_m.assign(n, 0.0);
  result_.security_m.assign(n, 0.0);
  result_.pnd.assign(n, 0.0);
  result_.rnd.assign(n, 0.0);
  result_.regions.reserve(n);
  distance_sq_.assign(n, 0.0);
  nearest_point_.assign(n, Eigen::Vector2d::Zero());
  candidates_.reserve(2 * n);
  left_points_.reserve(n);
  right_points_.reserve(n);
  for (int i = 0; i < params_.sectors; ++i) {
    const auto k = static_cast<std::size_t>(i);
    result_.boundary_m[k] =
        params_.footprint.outlineDistance(sectorAngle(i), params_.front_arc_outline);
    result_.security_m[k] = securityDistance(params_, sectorAngle(i));
  }
}

int NearnessDiagram::sectorOf(double bearing_rad) const {
  const double step = 2.0 * kPi / params_.sectors;
  const int s = static_cast<int>(std::floor((wrapAngle(bearing_rad) + kPi) / step));
  return std::clamp(s, 0, params_.sectors - 1);
}

double NearnessDiagram::sectorAngle(int sector) const { return params_.sectorBisector(sector); }

void NearnessDiagram::clearSectors() {
  std::fill(distance_sq_.begin(), distance_sq_.end(), std::numeric_limits<double>::infinity());
}

void NearnessDiagram::addPoint(const Eigen::Vector2d& point_base) {
  const double r_sq = point_base.squaredNorm();
  if (!(r_sq <= params_.max_range_m * params_.max_range_m)) return;
  const auto s = static_cast<std::size_t>(sectorOf(std::atan2(point_base.y(), point_base.x())));
  if (r_sq < distance_sq_[s]) {
    distance_sq_[s] = r_sq;
    nearest_point_[s] = point_base;
  }
}

const NdResult& NearnessDiagram::evaluate(const OccupancyGrid& grid,
                                          const Eigen::Vector2d& goal_base) {
  clearSectors();
  const float threshold = grid.params().occupied_log_odds;
  const int cells = grid.cellsPerSide();
  for (int iy = 0; iy < cells; ++iy) {
    for (int ix = 0; ix < cells; ++ix) {
      if (grid.cellLogOdds(ix, iy) <= threshold) continue;
      addPoint(params_.obstacles_on_near_face ? grid.cellNearestPointBase(ix, iy)
                                              : grid.cellCentreBase(ix, iy));
    }
  }
  solve(goal_base);
  return result_;
}

const NdResult& NearnessDiagram::evaluatePoints(const std::vector<Eigen::Vector2d>& points_base,
                                                const Eigen::Vector2d& goal_base) {
  clearSectors();
  for (const Eigen::Vector2d& p : points_base) addPoint(p);
  solve(goal_base);
  return result_;
}

void NearnessDiagram::findRegions() {
  const int n = params_.sectors;
  const double threshold = params_.discontinuityThreshold();
  auto& d = result_.distance_m;
  // Whether sector a is "higher" (farther, or free) than sector b: the valley side.
  auto farther = [&](int a, int b) {
    const double da = d[static_cast<std::size_t>(a)];
    const double db = d[static_cast<std::size_t>(b)];
    if (da < 0.0) return true;
    if (db < 0.0) return false;
    return da > db;
  };
  auto isDiscontinuity = [&](int s) {
    const double a = d[static_cast<std::size_t>(s)];
    const double b = d[static_cast<std::size_t>(next(s))];
    if (a < 0.0 && b < 0.0) return false;
    if (a < 0.0 || b < 0.0) return true;
    return std::abs(a - b) > threshold;
  };

  result_.regions.clear();
  int first_boundary = -1;
  for (int s = 0; s < n; ++s) {
    if (isDiscontinuity(s)) {
      first_boundary = s;
      break;
    }
  }
  if (first_boundary < 0) {
    result_.regions.push_back({0, n - 1, false, false, false, n});
    return;
  }
  // Walk the circle from one discontinuity to the next; each span between them is a region.
  int boundary = first_boundary;
  do {
    int end = next(boundary);
    while (!isDiscontinuity(end)) end = next(end);
    NdRegion region;
    region.first = next(boundary);
    region.last = end;
    region.first_rising = farther(region.first, boundary);
    region.last_rising = farther(region.last, next(region.last));
    region.width = (region.last - region.first + n) % n + 1;
    result_.regions.push_back(region);
    boundary = end;
  } while (boundary != first_boundary);
}

bool NearnessDiagram::reachable(double angle_rad, double range_m, bool clear_path) {
  // Player's nd test, on values: in a corridor of the robot width along the direction up to the
  // target, the target must not touch an obstacle and no left and right obstacle may be closer
  // together than the robot width.
  const double w = params_.discontinuityThreshold();
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  left_points_.clear();
  right_points_.clear();
  for (int i = 0; i < params_.sectors; ++i) {
    if (result_.distance_m[static_cast<std::size_t>(i)] < 0.0) continue;
    const Eigen::Vector2d& p = nearest_point_[static_cast<std::size_t>(i)];
    const Eigen::Vector2d q(c * p.x() + s * p.y(), -s * p.x() + c * p.y());
    if (q.x() < 0.0 || q.x() >= range_m || std::abs(q.y()) > w) continue;
    if ((q - Eigen::Vector2d(range_m, 0.0)).squaredNorm() < 0.25 * w * w) return false;
    // Driving straight at the goal would bring this obstacle within d_s of the robot's side:
    // the goal is then not reachable in high safety, and a discontinuity must lead around it
    // early, while there is room to pass at d_s (waiting for low safety leaves a fast robot
    // no room to turn its rectangle).
    if (clear_path &&
        std::abs(q.y()) < params_.footprint.half_width_m + params_.security_distance_m)
      return false;
    (q.y() > 0.0 ? left_points_ : right_points_).push_back(q);
  }
  for (const Eigen::Vector2d& l : left_points_) {
    for (const Eigen::Vector2d& r : right_points_) {
      if ((l - r).squaredNorm() < w * w) return false;
    }
  }
  return true;
}

void NearnessDiagram::discontinuityTarget(int inside, int outside, double* angle_rad,
                                          double* range_m) const {
  const auto in = static_cast<std::size_t>(inside);
  const auto out = static_cast<std::size_t>(outside);
  if (result_.distance_m[in] < 0.0) {
    // A free run: aim between the edge obstacle and the free sector, far out.
    const double a_out = result_.obstacle_angle_rad[out];
    *angle_rad = a_out + 0.5 * wrapAngle(sectorAngle(inside) - a_out);
    *range_m = params_.max_range_m + params_.discontinuityThreshold();
    return;
  }
  const Eigen::Vector2d mid = 0.5 * (nearest_point_[in] + nearest_point_[out]);
  *angle_rad = std::atan2(mid.y(), mid.x());
  *range_m = mid.norm();
}

void NearnessDiagram::sectorise() {
  const int n = params_.sectors;
  const double w = params_.discontinuityThreshold();
  NdResult& r = result_;
  // Sectorise: nearest obstacle per sector, its clearance from the rectangle, PND and RND.
  r.nearest_boundary_m = params_.max_range_m;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (std::isfinite(distance_sq_[k])) {
      const Eigen::Vector2d& p = nearest_point_[k];
      r.distance_m[k] = std::sqrt(distance_sq_[k]);
      r.obstacle_angle_rad[k] = std::atan2(p.y(), p.x());
      r.clearance_m[k] =
          std::max(0.0, r.distance_m[k] - params_.footprint.outlineDistance(
                                              r.obstacle_angle_rad[k], params_.front_arc_outline));
      r.pnd[k] = params_.max_range_m + w - r.distance_m[k];
      r.rnd[k] = params_.max_range_m + r.boundary_m[k] - r.distance_m[k];
      r.nearest_boundary_m = std::min(r.nearest_boundary_m, r.clearance_m[k]);
    } else {
      r.distance_m[k] = -1.0;
      r.obstacle_angle_rad[k] = sectorAngle(i);
      r.clearance_m[k] = -1.0;
      r.pnd[k] = 0.0;
      r.rnd[k] = 0.0;
    }
  }
}

void NearnessDiagram::chooseTarget(double goal_range) {
  NdResult& r = result_;
  // Choose the region: the goal itself when it is in view and reachable, else the navigable
  // rising discontinuity nearest (in sectors) to the goal sector.
  r.chosen_region = -1;
  r.target = NdTarget::kNone;
  const double d_goal_sector = r.distance_m[static_cast<std::size_t>(r.goal_sector)];
  const bool goal_in_view = d_goal_sector < 0.0 || goal_range <= d_goal_sector;
  if (goal_in_view && reachable(r.goal_angle_rad, goal_range, params_.goal_side_clearance)) {
    for (std::size_t i = 0; i < r.regions.size(); ++i) {
      if (r.regions[i].contains_goal) r.chosen_region = static_cast<int>(i);
    }
    r.target = NdTarget::kGoal;
    r.target_angle_rad = r.goal_angle_rad;
  } else {
    chooseDiscontinuity();
  }
}

void NearnessDiagram::chooseDiscontinuity() {
  const int n = params_.sectors;
  NdResult& r = result_;
  candidates_.clear();
  auto sectorDistance = [&](int s) {
    const int a = std::abs(s - r.goal_sector);
    return std::min(a, n - a);
  };
  for (std::size_t i = 0; i < r.regions.size(); ++i) {
    const NdRegion& region = r.regions[i];
    if (region.first_rising)
      candidates_.push_back({sectorDistance(region.first), static_cast<int>(i), true});
    if (region.last_rising)
      candidates_.push_back({sectorDistance(region.last), static_cast<int>(i), false});
  }
  // Insertion sort: stable like std::stable_sort, without its per-call temporary buffer.
  for (std::size_t i = 1; i < candidates_.size(); ++i) {
    const Candidate moving = candidates_[i];
    std::size_t j = i;
    for (; j > 0 && candidates_[j - 1].distance > moving.distance; --j) {
      candidates_[j] = candidates_[j - 1];
    }
    candidates_[j] = moving;
  }
  for (const Candidate& candidate : candidates_) {
    const NdRegion& region = r.regions[static_cast<std::size_t>(candidate.region)];
    const int inside = candidate.at_first ? region.first : region.last;
    const int outside = candidate.at_first ? prev(region.first) : next(region.last);
    double angle = 0.0;
    double range = 0.0;
    discontinuityTarget(inside, outside, &angle, &range);
    if (reachable(angle, range, /*clear_path=*/false)) {
      r.chosen_region = candidate.region;
      r.target = candidate.at_first ? NdTarget::kFirstDiscontinuity : NdTarget::kLastDiscontinuity;
      r.target_angle_rad = angle;
      break;
    }
  }
}

void NearnessDiagram::findClosestObstacles(double& left_ratio, double& right_ratio) {
  const int n = params_.sectors;
  NdResult& r = result_;
  // Closest obstacles within their sector's d_s on either side of the target direction, by
  // clearance over d_s (Player's dr/ds): a left one limits turning left.
  r.closest_left_sector = -1;
  r.closest_right_sector = -1;
  left_ratio = std::numeric_limits<double>::infinity();
  right_ratio = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double clearance = r.clearance_m[k];
    if (clearance < 0.0 || clearance > r.security_m[k]) continue;
    const double ratio = clearance / r.security_m[k];
    const double relative = wrapAngle(r.obstacle_angle_rad[k] - r.target_angle_rad);
    if (relative >= 0.0) {
      if (ratio < left_ratio) {
        left_ratio = ratio;
        r.closest_left_sector = i;
      }
    } else if (ratio < right_ratio) {
      right_ratio = ratio;
      r.closest_right_sector = i;
    }
  }
  r.low_safety = r.closest_left_sector >= 0 || r.closest_right_sector >= 0;
  r.safety_ratio = r.low_safety ? std::min(left_ratio, right_ratio) : 1.0;
}

double NearnessDiagram::highSafetyDirection(NdSituation& high) const {
  const int n = params_.sectors;
  const double w = params_.discontinuityThreshold();
  // Player passes the discontinuity at the security distance straight ahead (solHSWR, nd.cc).
  const double ds = security_ahead_m_;
  const NdResult& r = result_;
  // The high-safety direction of the chosen region (also the starting point of the LS laws).
  // Angles stay unwrapped (offsets from a bearing in (-pi, pi]) until the very end.
  const NdRegion* region =
      r.chosen_region >= 0 ? &r.regions[static_cast<std::size_t>(r.chosen_region)] : nullptr;
  const bool wide = region != nullptr && region->width > params_.wide_valley_fraction * n;
  double partial = r.target_angle_rad;
  high = NdSituation::kHighSafetyGoalRegion;
  if (r.target != NdTarget::kGoal) {
    if (wide) {
      // HSWR: pass the rising discontinuity's obstacle at d_s from the robot's side.
      const bool at_first = r.target == NdTarget::kFirstDiscontinuity;
      const auto o = static_cast<std::size_t>(at_first ? prev(region->first) : next(region->last));
      const double margin = std::atan2(0.5 * w + ds, r.distance_m[o]);
      partial = r.obstacle_angle_rad[o] + (at_first ? margin : -margin);
      high = NdSituation::kHighSafetyWideRegion;
    } else {
      // HSNR: the bisector of the region's two discontinuities.
      const double step = 2.0 * kPi / n;
      partial = wrapAngle(sectorAngle(region->first) + 0.5 * (region->width - 1) * step);
      high = NdSituation::kHighSafetyNarrowRegion;
    }
  }
  return partial;
}

double NearnessDiagram::lowSafetyDirection(double partial, double left_ratio, double right_ratio) {
  NdResult& r = result_;
  double theta = partial;
  if (r.closest_left_sector >= 0 && r.closest_right_sector >= 0) {
    // LS2: centre between the closest obstacles on both sides, turning away from the nearer one
    // in proportion to the imbalance of their clearances. It starts from the high-safety
    // direction, or as Player's solLS2 from the target's.
    r.situation = NdSituation::kLowSafety2;
    const double base = wrapAngle(params_.ls2_from_target ? r.target_angle_rad : partial);
    if (left_ratio + right_ratio > 1e-9) {
      const double imbalance = (left_ratio - right_ratio) / (left_ratio + right_ratio);
      theta = base + imbalance * (imbalance < 0.0 ? base + kPi / 2 : kPi / 2 - base);
    } else {
      theta = base;
    }
  } else {
    // LS1: bend the direction away from the one close obstacle, the more the closer it is. The
    // away direction is taken as an offset from `partial` in (-pi, pi], never re-normalised
    // before blending, so it cannot flip to the obstacle's side (Player's -(pi + 0.01) clamp).
    r.situation = NdSituation::kLowSafety1;
    const bool left = r.closest_left_sector >= 0;
    const int o = left ? r.closest_left_sector : r.closest_right_sector;
    const double c = left ? left_ratio : right_ratio;
    const double away =
        wrapAngle(r.obstacle_angle_rad[static_cast<std::size_t>(o)] + kPi - partial);
    theta = partial + (1.0 - c) * away;
  }
  return theta;
}

bool NearnessDiagram::insideFrontArc() const {
  const double corner_bearing = params_.footprint.frontCornerBearing();
  const double corner_radius = params_.footprint.frontCornerRadius();
  for (std::size_t k = 0; k < result_.distance_m.size(); ++k) {
    const double d = result_.distance_m[k];
    if (d >= 0.0 && d <= corner_radius && std::abs(result_.obstacle_angle_rad[k]) <= corner_bearing)
      return true;
  }
  return false;
}

void NearnessDiagram::stopWith(NdSituation situation) {
  NdResult& r = result_;
  r.situation = situation;
  r.low_safety = r.nearest_boundary_m <= security_ahead_m_;
  r.safety_ratio = 1.0;
  r.closest_left_sector = -1;
  r.closest_right_sector = -1;
  r.theta_unclipped_rad = r.goal_angle_rad;
  r.theta_v_rad = std::clamp(r.goal_angle_rad, -kPi / 2, kPi / 2);
}

void NearnessDiagram::solve(const Eigen::Vector2d& goal_base) {
  const int n = params_.sectors;
  NdResult& r = result_;

  sectorise();
  r.goal_angle_rad = std::atan2(goal_base.y(), goal_base.x());
  r.goal_sector = sectorOf(r.goal_angle_rad);
  findRegions();
  for (NdRegion& region : r.regions) {
    const int from_first = (r.goal_sector - region.first + n) % n;
    region.contains_goal = from_first < region.width;
  }
  r.chosen_region = -1;
  r.target = NdTarget::kNone;
  // Player checks for an emergency before it looks for a region (IterarND, nd.cc).
  if (params_.emergency_stop && insideFrontArc()) {
    stopWith(NdSituation::kEmergencyStop);
    return;
  }
  chooseTarget(goal_base.norm());
  if (r.target == NdTarget::kNone) {
    stopWith(NdSituation::kNoValley);
    return;
  }
  double left_ratio = 0.0, right_ratio = 0.0;
  findClosestObstacles(left_ratio, right_ratio);
  NdSituation high = NdSituation::kHighSafetyGoalRegion;
  const double partial = highSafetyDirection(high);
  const double theta =
      r.low_safety ? lowSafetyDirection(partial, left_ratio, right_ratio) : partial;
  if (!r.low_safety) r.situation = high;
  // Clip the unwrapped angle: a blend that went clockwise past -pi stays a right turn (wrapping
  // first would make it +pi - epsilon, a left turn: Player's LS clamp bug).
  r.theta_unclipped_rad = theta;
  r.theta_v_rad = std::clamp(theta, -kPi / 2, kPi / 2);
}

}  // namespace corridor::nav
