#include "nav/follow_wall.h"

#include <cmath>
#include <numbers>

namespace corridor::nav {
namespace {

// A line of Eq. 4 in the paper's ground frame, written lateral = m * forward + c so that the
// parallel case is m = 0 (the paper's k = 1/m = infinity) instead of a division by zero.
struct PaperLine {
  double m = 0.0;
  double c = 0.0;
  [[nodiscard]] double lateralAt(double forward) const { return m * forward + c; }
};

// The paper's Eqs. 4-8 use a ground frame with x lateral (to the right, as x_goal = x_r - td
// shows) and y forward; the base frame is x forward, y left. Conversion happens only here and in
// toBase(): paper (X, Y) = (-y_base, x_base).
PaperLine toPaper(const SkirtingLine& line) {
  const double t = std::tan(line.direction_rad);
  const double base_intercept = line.foot_m.y() - line.foot_m.x() * t;
  return {-t, -base_intercept};
}

Eigen::Vector2d toBase(double paper_x, double paper_y) { return {paper_y, -paper_x}; }

bool isPerpendicular(const SkirtingLine& line, const FollowWallParams& params) {
  return line.found && std::abs(line.direction_rad) >= params.perpendicular_angle_rad;
}

}  // namespace

void FollowWallParams::validate() const { checkFields(*this, "FollowWallParams"); }

std::string_view name(FollowWallStatus status) {
  switch (status) {
    case FollowWallStatus::kOk:
      return "ok";
    case FollowWallStatus::kOneWall:
      return "one_wall";
    case FollowWallStatus::kNoWallsHolding:
      return "no_walls_holding";
    case FollowWallStatus::kLostWalls:
      return "lost_walls";
  }
  return "unknown";
}

std::string_view name(FollowWallCase which) {
  switch (which) {
    case FollowWallCase::kGeneral:
      return "general";
    case FollowWallCase::kParallel:
      return "parallel";
    case FollowWallCase::kPerpendicular:
      return "perpendicular";
    case FollowWallCase::kHeld:
      return "held";
  }
  return "unknown";
}

FollowWall::FollowWall(const FollowWallParams& params) : params_(params) { params_.validate(); }

void FollowWall::reset() {
  result_ = FollowWallResult{};
  have_goal_ = false;
  have_corridor_yaw_ = false;
  last_seen_s_ = 0.0;
}

void FollowWall::remember(const Pose2& pose_odom_base, double stamp_s) {
  const Pose2 goal = pose_odom_base.compose({result_.goal_base.x(), result_.goal_base.y(), 0.0});
  goal_odom_ = {goal.x_m, goal.y_m};
  have_goal_ = true;
  last_seen_s_ = stamp_s;
  result_.seconds_without_walls = 0.0;
}

void FollowWall::holdGoal(const Pose2& pose_odom_base, double stamp_s) {
  if (!have_goal_) {
    // Nothing seen yet: head down the corridor as if parallel to it, and count from now.
    const Pose2 ahead = pose_odom_base.compose({params_.look_ahead_m, 0.0, 0.0});
    goal_odom_ = {ahead.x_m, ahead.y_m};
    have_goal_ = true;
    last_seen_s_ = stamp_s;
  }
  const Pose2 goal = pose_odom_base.inverse().compose({goal_odom_.x(), goal_odom_.y(), 0.0});
  result_.goal_base = {goal.x_m, goal.y_m};
  result_.which = FollowWallCase::kHeld;
  result_.seconds_without_walls = stamp_s - last_seen_s_;
  // Without the hold, a frame with no line gives no goal: the walls are lost at once.
  const bool lost = !params_.hold_goal_without_walls ||
                    result_.seconds_without_walls > params_.lost_walls_timeout_s;
  result_.status = lost ? FollowWallStatus::kLostWalls : FollowWallStatus::kNoWallsHolding;
}

const FollowWallResult& FollowWall::update(const SkirtingLine& left, const SkirtingLine& right,
                                           const Pose2& pose_odom_base, double stamp_s) {
  result_.reference_valid = false;
  result_.width_estimate_valid = false;

  bool follow_right = params_.side == WallSide::kRight;
  // td_eff: the centre line's distance from the followed wall; far: from the other wall.
  const double td = params_.target_distance_m + params_.robot_half_width_m;
  const double width = params_.corridor_width_m;
  const double far = width - td;
  double y_ref = params_.look_ahead_m;

  const bool left_along = left.found && !isPerpendicular(left, params_);
  const bool right_along = right.found && !isPerpendicular(right, params_);
  const int seen = static_cast<int>(left.found) + static_cast<int>(right.found);

  if (seen == 0) {
    holdGoal(pose_odom_base, stamp_s);
    return result_;
  }
  result_.status = seen == 2 ? FollowWallStatus::kOk : FollowWallStatus::kOneWall;

  if (!left_along && !right_along) {
    // The paper's third situation: the robot faces a wall. The goal goes look-ahead sideways,
    // down the corridor, on the reference line's distance from the wall ahead. The paper writes
    // y_l + TD_o - td for the left wall; the reference line lies between the walls, so it is
    // y_l - (TD_o - td), symmetric to its y_r - td for the right wall.
    const SkirtingLine& ahead =
        !left.found    ? right
        : !right.found ? left
                       : (std::abs(left.offset_m) <= std::abs(right.offset_m) ? left : right);
    const double s = std::sin(ahead.direction_rad);
    const double wall_forward_m =
        ahead.foot_m.x() - ahead.foot_m.y() * std::cos(ahead.direction_rad) / s;
    // Without a remembered corridor direction the corridor is assumed to continue to the left.
    const double corridor_bearing =
        have_corridor_yaw_ ? wrapAngle(corridor_yaw_odom_ - pose_odom_base.yaw_rad) : 1.0;
    const bool corridor_to_right = corridor_bearing < 0.0;
    // Facing the left wall (corridor to the right): the right wall is behind, TD_o away.
    const double from_wall_ahead = corridor_to_right == follow_right ? far : td;
    result_.which = FollowWallCase::kPerpendicular;
    result_.goal_base = {wall_forward_m - from_wall_ahead, corridor_to_right ? -y_ref : y_ref};
    remember(pose_odom_base, stamp_s);
    return result_;
  }

  // Keep the corridor direction continuous (a line's direction is only defined modulo pi).
  {
    const double dir = left_along && right_along
                           ? 0.5 * (left.direction_rad + right.direction_rad)
                           : (left_along ? left.direction_rad : right.direction_rad);
    double yaw = pose_odom_base.yaw_rad + dir;
    if (have_corridor_yaw_ &&
        std::abs(wrapAngle(yaw - corridor_yaw_odom_)) > std::numbers::pi / 2) {
      yaw += std::numbers::pi;
    }
    corridor_yaw_odom_ = wrapAngle(yaw);
    have_corridor_yaw_ = true;
  }
  // Turned more than 90 degrees from the corridor (round an obstacle, say), the robot sees the
  // followed wall on its other side and the corridor continuing behind it. Eqs. 4-8 assume a
  // robot heading down the corridor; taken literally they would lead it back the way it came.
  // So the other side is followed and the goal put look-ahead behind, down the corridor.
  if (params_.turn_back &&
      std::abs(wrapAngle(corridor_yaw_odom_ - pose_odom_base.yaw_rad)) > std::numbers::pi / 2) {
    follow_right = !follow_right;
    y_ref = -y_ref;
  }

  PaperLine reference;
  double parallel_x = 0.0;  // the paper's x_goal in the parallel case
  if (left_along && right_along) {
    const PaperLine l = toPaper(left);
    const PaperLine r = toPaper(right);
    // Eqs. 5-7 with m = 1/k: x_ref = (td x_l + (TD_o - td) x_r) / TD_o following the right
    // wall, which lies td from x_r; mirrored for the left wall.
    const double w_left = follow_right ? td : far;
    const double w_right = follow_right ? far : td;
    reference.m = (w_left * l.m + w_right * r.m) / width;
    reference.c = (w_left * l.c + w_right * r.c) / width;
    parallel_x = follow_right ? r.lateralAt(y_ref) - td : l.lateralAt(y_ref) + td;
    result_.width_estimate_valid = true;
    result_.width_estimate_m = left.offset_m - right.offset_m;
  } else {
    // One usable wall: the reference is that line moved perpendicularly into the corridor by td
    // (followed wall) or TD_o - td (the other one). Paper x grows to the right.
    const bool use_left = left_along;
    const PaperLine line = toPaper(use_left ? left : right);
    const double distance = (use_left == !follow_right) ? td : far;
    const double inward = use_left ? 1.0 : -1.0;
    reference.m = line.m;
    reference.c = line.c + inward * distance * std::sqrt(1.0 + line.m * line.m);
    parallel_x = line.lateralAt(y_ref) + inward * distance;
  }
  result_.reference_valid = true;
  result_.reference_slope = -reference.m;
  result_.reference_intercept_m = -reference.c;
  if (std::abs(reference.m) <= params_.parallel_slope) {
    result_.which = FollowWallCase::kParallel;
    result_.goal_base = toBase(parallel_x, y_ref);
  } else {
    result_.which = FollowWallCase::kGeneral;
    result_.goal_base = toBase(reference.lateralAt(y_ref), y_ref);  // Eq. 8
  }
  remember(pose_odom_base, stamp_s);
  return result_;
}

}  // namespace corridor::nav
