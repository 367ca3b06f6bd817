#pragma once

#include <string_view>

#include "nav/param_fields.h"

namespace corridor::nav {

/// The parts of our stack that the paper does not describe, each added to fix a failure seen in
/// our trials, each a switch (on by default). Off, the stack does what the paper prints or, where
/// it is silent, the plainest reading (README, "The paper's method and our additions").
struct NavigationAdditions {
  /// No floor plane found: Eq. 2 with the nominal mount's height and pitch, obstacles mapped and
  /// driving on. Off: the frame is not transformed, nothing is mapped and the robot stops
  /// (`no_floor`), since the paper's T and theta come from the floor.
  bool nominal_mount_without_floor = true;
  /// No skirting line seen: the last goal, moved by odometry, is kept for the follow-wall
  /// timeout. Off: without a line the paper gives no goal, so the walls are lost at once.
  bool hold_goal_without_walls = true;
  /// Turned more than 90 deg from the corridor: follow the other side, goal behind. Off: Eqs. 4-8
  /// as printed, for a robot heading down the corridor.
  bool turn_back = true;
  /// The goal direction is HSGR only if no obstacle on the straight way lies within d_s of the
  /// robot's sides. Off: Player's nd test (the goal is clear of obstacles and the way is at least
  /// the robot's width).
  bool goal_side_clearance = true;
  /// Eq. 9's heading factor as 1 - 2|theta_v|/pi. Off: Abs(1 - 2 theta_v/pi) as printed, capped
  /// at v_max (the paper's maximum traversing velocity).
  bool symmetric_velocity = true;
  /// Where the paper says only "the ND algorithm is employed", our choices: a uniform security
  /// distance round the rectangle, Eq. 10's w_max the robot's limit, no rectangle guards, LS2 from
  /// the high-safety direction, turning in place without a navigable region, obstacles at cell
  /// centres. Off: Player's nd as it ships (NdParams::usePlayerChoices, NdParams' avoid_dist_m and
  /// max_rot_speed_deg_s), the ND a Pioneer most likely ran in 2011.
  bool own_nd_choices = true;

  /// Every addition off: the paper's method as published.
  [[nodiscard]] static NavigationAdditions none() {
    return {false, false, false, false, false, false};
  }

  /// The field list (see nav/param_fields.h): keys as a scenario's `navigation.additions`.
  template <class Self, class V>
  requires FieldsOf<Self, NavigationAdditions>
  static void fields(Self& self, V& v) {
    v.flag("nominal_mount_without_floor", self.nominal_mount_without_floor);
    v.flag("hold_goal_without_walls", self.hold_goal_without_walls);
    v.flag("turn_back", self.turn_back);
    v.flag("goal_side_clearance", self.goal_side_clearance);
    v.flag("symmetric_velocity", self.symmetric_velocity);
    v.flag("own_nd_choices", self.own_nd_choices);
  }

  /// Equal when every switch is.
  friend bool operator==(const NavigationAdditions&, const NavigationAdditions&) = default;
};

}  // namespace corridor::nav
