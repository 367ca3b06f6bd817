#pragma once

#include <numbers>
#include <string_view>

#include <Eigen/Core>

#include "nav/param_fields.h"
#include "nav/pose2.h"
#include "nav/skirting_line.h"

namespace corridor::nav {

/// The names files give the walls.
inline constexpr Choice<WallSide> kWallSideChoices[] = {{"left", WallSide::kLeft},
                                                        {"right", WallSide::kRight}};

/// Parameters of the follow-wall behaviour of Section IV.A, with the paper's values.
struct FollowWallParams {
  WallSide side = WallSide::kRight;  ///< the wall followed (the paper follows the right one)
  /// td: the gap kept between the robot and the followed wall (the paper's experiment keeps
  /// 0.3 m to the right wall).
  double target_distance_m = 0.3;
  /// Eqs. 5-8 give the line the robot centre tracks, so they use td + this: the paper's 0.3 m
  /// is read as the gap from the robot's side to the wall (a robot centre 0.3 m from the wall
  /// would leave a Pioneer 2-AT 5 cm of room). 0 measures td to the robot centre.
  double robot_half_width_m = 0.2525;
  double corridor_width_m = 2.5;  ///< TD_o, used by Eqs. 5-7 and for the unseen wall
  double look_ahead_m = 1.6;      ///< y_ref of the paper: the goal's distance ahead
  /// A reference line steeper than this (|m| in lateral = m * forward + c) is "parallel" (the
  /// paper's k = infinity case): the goal is then put at td from the followed line, straight.
  double parallel_slope = 0.02;
  /// A skirting line within this angle of the robot's lateral axis means the robot heads
  /// perpendicular to that wall (the paper's k = 0 turn cases).
  double perpendicular_angle_rad = 1.3089969389957472;  // 75 deg
  /// With no wall seen, the last goal (moved by odometry) is kept this long, then lost_walls.
  double lost_walls_timeout_s = 2.0;
  /// NavigationAdditions' switches of the same names (set by the Navigator).
  bool hold_goal_without_walls = true;
  bool turn_back = true;  ///< (see hold_goal_without_walls)

  /// Throws std::invalid_argument naming the field, its rule and the bad value.
  void validate() const;

  /// The field list (see nav/param_fields.h): keys as a scenario's `follow_wall` mapping.
  template <class Self, class V>
  requires FieldsOf<Self, FollowWallParams>
  static void fields(Self& self, V& v) {
    v.choice("side", self.side, kWallSideChoices);
    v.number("target_distance_m", self.target_distance_m, Unit::kMetres, Bounds::atLeast(0.0));
    v.number("robot_half_width_m", self.robot_half_width_m, Unit::kMetres, Bounds::atLeast(0.0),
             Access::kCodeOnly);  // the robot's, from its footprint
    v.number("corridor_width_m", self.corridor_width_m, Unit::kMetres, Bounds::above(0.0));
    v.number("look_ahead_m", self.look_ahead_m, Unit::kMetres, Bounds::above(0.0));
    v.number("parallel_slope", self.parallel_slope, Unit::kNone, Bounds::open(0.0, 1.0));
    v.number("perpendicular_angle_deg", self.perpendicular_angle_rad, Unit::kRadians,
             Bounds::openClosed(std::numbers::pi / 4, std::numbers::pi / 2));
    v.number("lost_walls_timeout_s", self.lost_walls_timeout_s, Unit::kSeconds, Bounds::above(0.0));
    v.flag("hold_goal_without_walls", self.hold_goal_without_walls, Access::kCodeOnly);
    v.flag("turn_back", self.turn_back, Access::kCodeOnly);
    v.check("target_distance_m", self.target_distance_m,
            self.target_distance_m + self.robot_half_width_m < self.corridor_width_m,
            "plus the robot's half width must be < corridor_width_m");
  }
};

/// How the follow-wall behaviour found its goal this frame (an expected outcome, not an error).
enum class FollowWallStatus {
  kOk,              ///< both skirting lines seen
  kOneWall,         ///< one line seen: the other wall is assumed TD_o away
  kNoWallsHolding,  ///< none seen: the last goal, moved by odometry, is kept
  kLostWalls,       ///< none seen for longer than lost_walls_timeout_s
};

/// Which of the paper's three situations (or none) gave the goal.
enum class FollowWallCase {
  kGeneral,        ///< reference line not parallel to the heading: Eq. 8 at y_ref
  kParallel,       ///< heading along the reference line: x_goal = x_r - td at y_ref
  kPerpendicular,  ///< heading perpendicular to a wall: the goal is 1.6 m sideways
  kHeld,           ///< no wall seen: the last goal
};

/// "ok", "one_wall", "no_walls_holding", "lost_walls".
[[nodiscard]] std::string_view name(FollowWallStatus status);
/// "general", "parallel", "perpendicular", "held".
[[nodiscard]] std::string_view name(FollowWallCase which);

/// What one follow-wall update produced. Points and lines in the robot base frame.
struct FollowWallResult {
  FollowWallStatus status = FollowWallStatus::kNoWallsHolding;  ///< which walls were seen
  FollowWallCase which = FollowWallCase::kHeld;         ///< the situation that gave the goal
  Eigen::Vector2d goal_base = Eigen::Vector2d::Zero();  ///< (x_goal, y_goal) in base x/y
  /// The reference tracking line as base lateral = slope * forward + intercept (valid unless
  /// perpendicular or held).
  bool reference_valid = false;
  double reference_slope = 0.0;
  double reference_intercept_m = 0.0;
  /// Corridor width measured between the two lines (valid only when both are seen and not
  /// perpendicular to the heading).
  bool width_estimate_valid = false;
  double width_estimate_m = 0.0;
  double seconds_without_walls = 0.0;  ///< since the last frame that saw a wall
};

/// The follow-wall behaviour (Section IV.A): from the skirting lines, the reference tracking line
/// at td from the followed wall and the local goal on it y_ref ahead (Eqs. 4-8), in the paper's
/// three situations; with one wall the other is assumed TD_o away; with none the last goal is
/// held, moved by odometry, for a bounded time. Allocation-free.
class FollowWall {
 public:
  /// Throws std::invalid_argument when `params` is invalid.
  explicit FollowWall(const FollowWallParams& params = {});

  /// One frame: the skirting lines (base frame) seen at the odometry pose at time `stamp_s`.
  /// The reference stays valid until the next call.
  const FollowWallResult& update(const SkirtingLine& left, const SkirtingLine& right,
                                 const Pose2& pose_odom_base, double stamp_s);

  /// Forgets the held goal and the corridor direction.
  void reset();

  /// The result of the last update().
  [[nodiscard]] const FollowWallResult& result() const { return result_; }
  /// The parameters.
  [[nodiscard]] const FollowWallParams& params() const { return params_; }

 private:
  void holdGoal(const Pose2& pose_odom_base, double stamp_s);
  void remember(const Pose2& pose_odom_base, double stamp_s);

  FollowWallParams params_;
  FollowWallResult result_;
  bool have_goal_ = false;
  Eigen::Vector2d goal_odom_ = Eigen::Vector2d::Zero();
  double last_seen_s_ = 0.0;
  // Direction of the corridor (down the corridor) in the odometry frame, from the last frame with
  // a wall not perpendicular to the heading; decides which way the perpendicular case turns.
  bool have_corridor_yaw_ = false;
  double corridor_yaw_odom_ = 0.0;
};

}  // namespace corridor::nav
