#pragma once

#include <numbers>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "nav/occupancy_grid.h"
#include "nav/param_fields.h"

namespace corridor::nav {

/// The robot's rectangular footprint around the base origin (the axle centre). Defaults: the
/// Pioneer 2-AT, 626 x 505 mm (ARIA's p2at.p).
struct RobotFootprint {
  double front_m = 0.313;        ///< from the origin to the front bumper
  double rear_m = 0.313;         ///< from the origin to the rear
  double half_width_m = 0.2525;  ///< from the origin to either side

  /// Throws std::invalid_argument naming the field, its rule and the bad value.
  void validate() const;
  /// The field list (see nav/param_fields.h). Scenarios take the footprint from the robot file.
  template <class Self, class V>
  requires FieldsOf<Self, RobotFootprint>
  static void fields(Self& self, V& v) {
    v.number("front_m", self.front_m, Unit::kMetres, Bounds::above(0.0));
    v.number("rear_m", self.rear_m, Unit::kMetres, Bounds::above(0.0));
    v.number("half_width_m", self.half_width_m, Unit::kMetres, Bounds::above(0.0));
  }
  /// Distance from the origin to the rectangle's perimeter along `bearing_rad`.
  [[nodiscard]] double boundaryDistance(double bearing_rad) const;
  /// The same for ND's outline: with `front_arc`, the front is the arc through the front corners
  /// about the origin (Player's nd, `InicializarE` in nd.cc), else the rectangle.
  [[nodiscard]] double outlineDistance(double bearing_rad, bool front_arc) const;
  /// Bearing of the front-left corner, atan2(half_width_m, front_m).
  [[nodiscard]] double frontCornerBearing() const;
  /// Distance from the origin to a front corner.
  [[nodiscard]] double frontCornerRadius() const;
  /// Robot width, 2 * half_width_m.
  [[nodiscard]] double width() const { return 2.0 * half_width_m; }
};

/// Parameters of the Nearness Diagram (Minguez & Montano, IEEE T-RA 2004; Section IV.B).
struct NdParams {
  int sectors = 180;         ///< over 360 deg (2 deg each, as Player's nd)
  double max_range_m = 3.0;  ///< obstacles farther than this from the centre are ignored
  /// d_s: an obstacle closer than this to the robot's boundary is a low-safety situation.
  /// 0.25 m, below the 0.3 m gap the follow-wall behaviour keeps to its wall, so that plain
  /// wall following stays in high safety.
  double security_distance_m = 0.25;
  /// A valley wider than this fraction of all sectors is "wide" (Player's nd: a quarter).
  double wide_valley_fraction = 0.25;
  /// Neighbouring sectors whose distances differ by more than this are a discontinuity; 0 means
  /// the robot width.
  double discontinuity_m = 0.0;
  RobotFootprint footprint;
  /// NavigationAdditions' goal_side_clearance (set by the Navigator).
  bool goal_side_clearance = true;

  // Where the paper is silent, Player's nd driver (playerproject/player,
  // server/drivers/position/nd/nd.cc and nd_plugin.cc) or our choice. The defaults are ours; the
  // Navigator sets Player's (usePlayerChoices) when NavigationAdditions' own_nd_choices is off.
  /// Player's `avoid_dist` (nd_plugin.cc, default 0.5 m): the security distance ahead of the
  /// outline in Player's zone; a quarter of it behind (`dsmin = dsmax / 4`, ND::Main).
  double avoid_dist_m = 0.5;
  /// Player's `max_speed` turn rate (nd_plugin.cc, default 45 deg/s): Eq. 10's w_max when
  /// Player's choices are in force (ours: the robot's own limit, VelocityParams).
  double max_rot_speed_radps = 45.0 * std::numbers::pi / 180.0;
  /// Per-sector security distances from avoid_dist_m along tangents to the outline
  /// (`InicializarDS`, nd.cc). Player: on. Ours: security_distance_m all round the rectangle.
  bool player_security_zone = false;
  /// The outline ahead is the arc through the front corners (`InicializarE`). Player: on.
  bool front_arc_outline = false;
  /// Stop when an obstacle is inside the front arc (`ParadaEmergencia`, nd.cc). Player: on.
  bool emergency_stop = false;
  /// `GiroBrusco` (nd.cc): a closest obstacle within the guard margin of the front arc stops
  /// forward motion; one on each side stops rotation. Player: on.
  bool front_contact_guard = false;
  /// `Cutting` (nd.cc): no rotation that swings the rear into an obstacle within half the guard
  /// margin beside or behind it. Player: on.
  bool rear_swing_guard = false;
  /// LS2 starts from the target direction (`solLS2`, nd.cc). Player: on. Ours: from the
  /// high-safety direction.
  bool ls2_from_target = false;
  /// With no navigable region, stop (Player's driver stops and drops the goal, nd_plugin.cc).
  /// Player: on. Ours: turn in place (NavigatorParams::no_valley_turn_fraction).
  bool stop_without_region = false;
  /// An occupied cell is an obstacle at its point nearest the robot (Player's points lie on the
  /// surface a laser hit). Player: on. Ours: at the cell centre.
  bool obstacles_on_near_face = false;

  /// Throws std::invalid_argument naming the field, its rule and the bad value.
  void validate() const;
  /// The field list (see nav/param_fields.h): keys as a scenario's `nd` mapping.
  template <class Self, class V>
  requires FieldsOf<Self, NdParams>
  static void fields(Self& self, V& v) {
    v.number("sectors", self.sectors, Unit::kNone, Bounds::closed(8, 3600));
    v.number("max_range_m", self.max_range_m, Unit::kMetres, Bounds::above(0.0));
    v.number("security_distance_m", self.security_distance_m, Unit::kMetres, Bounds::above(0.0));
    v.number("wide_valley_fraction", self.wide_valley_fraction, Unit::kNone,
             Bounds::open(0.0, 1.0));
    v.number("discontinuity_m", self.discontinuity_m, Unit::kMetres, Bounds::atLeast(0.0));
    v.group("footprint", self.footprint, Access::kCodeOnly);  // the robot's
    v.flag("goal_side_clearance", self.goal_side_clearance, Access::kCodeOnly);
    v.number("avoid_dist_m", self.avoid_dist_m, Unit::kMetres, Bounds::above(0.0));
    v.number("max_rot_speed_deg_s", self.max_rot_speed_radps, Unit::kRadiansPerSecond,
             Bounds::above(0.0));
    // Set by the Navigator from NavigationAdditions' own_nd_choices.
    v.flag("player_security_zone", self.player_security_zone, Access::kCodeOnly);
    v.flag("front_arc_outline", self.front_arc_outline, Access::kCodeOnly);
    v.flag("emergency_stop", self.emergency_stop, Access::kCodeOnly);
    v.flag("front_contact_guard", self.front_contact_guard, Access::kCodeOnly);
    v.flag("rear_swing_guard", self.rear_swing_guard, Access::kCodeOnly);
    v.flag("ls2_from_target", self.ls2_from_target, Access::kCodeOnly);
    v.flag("stop_without_region", self.stop_without_region, Access::kCodeOnly);
    v.flag("obstacles_on_near_face", self.obstacles_on_near_face, Access::kCodeOnly);
    // An even count, so that the heading splits the sectors into equal left and right halves.
    v.check("sectors", self.sectors, self.sectors % 2 == 0, "must be even");
    v.check("security_distance_m", self.security_distance_m,
            self.security_distance_m < self.max_range_m, "must be < max_range_m");
    // Player's side line must fit between the corner arcs: 3/4 avoid_dist below the length.
    v.check("avoid_dist_m", self.avoid_dist_m,
            0.75 * self.avoid_dist_m < self.footprint.front_m + self.footprint.rear_m,
            "must be below 4/3 of the robot's length");
  }
  /// Every choice above as Player's nd makes it (the numbers are left as they are).
  void usePlayerChoices();
  /// Player's guard margin, `enlarge` = dsmin / 5 = avoid_dist / 20 (ND::Main, nd_plugin.cc).
  [[nodiscard]] double guardMargin() const { return 0.05 * avoid_dist_m; }
  /// The discontinuity threshold actually used.
  [[nodiscard]] double discontinuityThreshold() const {
    return discontinuity_m > 0.0 ? discontinuity_m : footprint.width();
  }
  /// Bearing of sector i's bisector: sector i is centred on -pi + (i + 1/2) * 2 pi / sectors.
  [[nodiscard]] double sectorBisector(int sector) const {
    return -std::numbers::pi + (sector + 0.5) * (2.0 * std::numbers::pi / sectors);
  }
};

/// The ND's situations (its decision tree), plus the case where no region is navigable.
enum class NdSituation {
  kLowSafety1,              ///< LS1: obstacles within d_s on one side of the chosen direction
  kLowSafety2,              ///< LS2: on both sides
  kHighSafetyGoalRegion,    ///< HSGR: the goal is reachable inside the chosen region
  kHighSafetyWideRegion,    ///< HSWR: a wide region, passing its rising discontinuity at d_s
  kHighSafetyNarrowRegion,  ///< HSNR: a narrow region, along its bisector
  kNoValley,                ///< no navigable region: stop and turn towards the goal
  kEmergencyStop,           ///< an obstacle inside the outline's front arc (emergency_stop)
};

/// "LS1", "LS2", "HSGR", "HSWR", "HSNR", "no_valley", "emergency_stop".
[[nodiscard]] std::string_view name(NdSituation situation);

/// One region (valley candidate) of the diagram: sectors first..last counter-clockwise, each end
/// bounded by a discontinuity.
struct NdRegion {
  int first = 0;               ///< first sector (clockwise end, on the robot's right of the region)
  int last = 0;                ///< last sector (counter-clockwise end)
  bool first_rising = false;   ///< the discontinuity before `first` rises into the region
  bool last_rising = false;    ///< the discontinuity after `last` rises into the region
  bool contains_goal = false;  ///< the goal sector lies within first..last
  /// Sector count; the whole circle when there is no discontinuity.
  int width = 0;
};

/// Where the chosen direction of motion comes from.
enum class NdTarget { kGoal, kFirstDiscontinuity, kLastDiscontinuity, kNone };

/// The target's name as the navigator's debug record writes it ("goal", "first_discontinuity",
/// "last_discontinuity", "none").
[[nodiscard]] std::string_view name(NdTarget target);

/// Everything one ND evaluation computed, for the controller and for drawing.
struct NdResult {
  NdSituation situation = NdSituation::kNoValley;  ///< the decision tree's outcome
  double theta_v_rad = 0.0;  ///< direction of motion, clipped to [-pi/2, pi/2]
  /// The same before clipping, not wrapped (within (-2 pi, 2 pi)): its sign is the turn's side.
  double theta_unclipped_rad = 0.0;
  double goal_angle_rad = 0.0;  ///< bearing of the goal
  int goal_sector = 0;          ///< sector holding the goal bearing
  /// d_b: nearest obstacle distance to the robot's boundary (max_range_m when none).
  double nearest_boundary_m = 0.0;
  bool low_safety = false;  ///< an obstacle within d_s of the boundary (LS1, LS2)
  /// Eq. 9's d_b / d_s: the least clearance / security distance over the obstacles within their
  /// sector's d_s (Player's min(ci, cd)); 1 when there is none.
  double safety_ratio = 1.0;
  // Per-sector diagrams, `sectors` long.
  std::vector<double> distance_m;          ///< nearest obstacle from the centre; < 0: none in range
  std::vector<double> obstacle_angle_rad;  ///< bearing of that obstacle point
  std::vector<double> clearance_m;  ///< that obstacle's distance to the robot's boundary; < 0: none
  std::vector<double> boundary_m;   ///< robot centre to its outline along the sector bisector
  std::vector<double> security_m;   ///< d_s of the sector: the security zone past the outline
  std::vector<double> pnd;          ///< PND: max_range + width - distance (0: none)
  std::vector<double> rnd;          ///< RND: max_range + boundary - distance (0: none)
  std::vector<NdRegion> regions;    ///< all regions, counter-clockwise from the first discontinuity
  int chosen_region = -1;           ///< index into regions, -1: none
  NdTarget target = NdTarget::kNone;  ///< what the chosen direction aims at
  double target_angle_rad = 0.0;      ///< direction to the chosen target (goal or discontinuity)
  int closest_left_sector = -1;       ///< nearest obstacle within d_s left of the target direction
  int closest_right_sector = -1;      ///< and right of it
};

/// The Nearness Diagram obstacle avoidance over a robot-centred occupancy grid. Occupied cells
/// are obstacle points; unknown cells count as free (the paper avoids only what it saw). All
/// buffers are sized at construction: evaluation does not allocate.
class NearnessDiagram {
 public:
  /// Throws std::invalid_argument when `params` is invalid.
  explicit NearnessDiagram(const NdParams& params = {});

  /// Evaluates the diagram for a goal in the base frame. The reference stays valid until the
  /// next call.
  const NdResult& evaluate(const OccupancyGrid& grid, const Eigen::Vector2d& goal_base);
  /// The same from obstacle points in the base frame (tests, other sensors).
  const NdResult& evaluatePoints(const std::vector<Eigen::Vector2d>& points_base,
                                 const Eigen::Vector2d& goal_base);

  /// The result of the last evaluation.
  [[nodiscard]] const NdResult& result() const { return result_; }
  /// The parameters.
  [[nodiscard]] const NdParams& params() const { return params_; }
  /// Sector holding a bearing; sector i is centred on -pi + (i + 1/2) * 2 pi / sectors.
  [[nodiscard]] int sectorOf(double bearing_rad) const;
  /// Bearing of sector i's bisector.
  [[nodiscard]] double sectorAngle(int sector) const;

 private:
  void clearSectors();
  void addPoint(const Eigen::Vector2d& point_base);
  void solve(const Eigen::Vector2d& goal_base);
  // The stages of solve(), in order. Sectorise: nearest obstacle per sector, its clearance, PND
  // and RND.
  void sectorise();
  void findRegions();
  // The goal when it is in view and reachable, else the navigable rising discontinuity nearest
  // the goal sector (chooseDiscontinuity).
  void chooseTarget(double goal_range);
  void chooseDiscontinuity();
  // The closest obstacles within d_s either side of the target direction (their clearance over
  // d_s), low safety and the safety ratio.
  void findClosestObstacles(double& left_ratio, double& right_ratio);
  // The chosen region's high-safety direction (HSGR, HSWR or HSNR), unwrapped.
  [[nodiscard]] double highSafetyDirection(NdSituation& high) const;
  // LS1 or LS2 from the high-safety direction; sets the situation.
  double lowSafetyDirection(double partial, double left_ratio, double right_ratio);
  // An obstacle within the arc through the front corners, ahead of them.
  [[nodiscard]] bool insideFrontArc() const;
  // Ends the evaluation without a direction of motion: theta towards the goal, for drawing.
  void stopWith(NdSituation situation);
  /// Player's navigability test towards a target; with `clear_path`, also no obstacle within the
  /// security distance of the robot's sides along the way (the test for heading straight at the
  /// goal).
  [[nodiscard]] bool reachable(double angle_rad, double range_m, bool clear_path);
  void discontinuityTarget(int inside, int outside, double* angle_rad, double* range_m) const;
  [[nodiscard]] int next(int s) const { return s + 1 == params_.sectors ? 0 : s + 1; }
  [[nodiscard]] int prev(int s) const { return s == 0 ? params_.sectors - 1 : s - 1; }

  NdParams params_;
  // d_s straight ahead, where HSWR passes a discontinuity (fixed with the parameters).
  double security_ahead_m_ = 0.0;
  NdResult result_;
  std::vector<double> distance_sq_;
  std::vector<Eigen::Vector2d> nearest_point_;
  // Candidates (rising discontinuities) in order of sector distance from the goal.
  struct Candidate {
    int distance;
    int region;
    bool at_first;
  };
  std::vector<Candidate> candidates_;
  std::vector<Eigen::Vector2d> left_points_;
  std::vector<Eigen::Vector2d> right_points_;
};

}  // namespace corridor::nav
