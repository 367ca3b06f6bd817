#include "nav/nd_guards.h"

#include <cmath>
#include <cstddef>
#include <numbers>

namespace corridor::nav {
namespace {

// The closest obstacle of one side touches the front arc: within the margin of it, ahead of the
// front corners.
bool touchesFront(const NdParams& params, const NdResult& nd, int sector) {
  if (sector < 0) return false;
  const auto k = static_cast<std::size_t>(sector);
  return std::abs(nd.obstacle_angle_rad[k]) <= params.footprint.frontCornerBearing() &&
         nd.distance_m[k] <= params.footprint.frontCornerRadius() + params.guardMargin();
}

struct RearContacts {
  bool left = false;   ///< beside the rear on the left: turning right swings into it
  bool right = false;  ///< on the right: turning left swings into it
};

RearContacts rearContacts(const NdParams& params, const NdResult& nd) {
  RearContacts contacts;
  const RobotFootprint& f = params.footprint;
  for (std::size_t k = 0; k < nd.distance_m.size(); ++k) {
    const double a = nd.obstacle_angle_rad[k];
    if (nd.distance_m[k] < 0.0 || std::abs(a) <= std::numbers::pi / 2) continue;
    if (nd.clearance_m[k] > 0.5 * params.guardMargin()) continue;
    const double x = nd.distance_m[k] * std::cos(a);
    const double y = nd.distance_m[k] * std::sin(a);
    if (y >= f.half_width_m) {
      contacts.left = true;
    } else if (y <= -f.half_width_m) {
      contacts.right = true;
    } else if (x <= -f.rear_m) {
      contacts.left = contacts.right = true;  // behind: any rotation swings into it
    }
  }
  return contacts;
}

}  // namespace

VelocityCommand applyRectangleGuards(const NdParams& params, const NdResult& nd,
                                     VelocityCommand command) {
  if (params.front_contact_guard) {
    const bool left = touchesFront(params, nd, nd.closest_left_sector);
    const bool right = touchesFront(params, nd, nd.closest_right_sector);
    if (left && right) {
      command.angular_radps = 0.0;
    } else if (left || right) {
      command.linear_mps = 0.0;
    }
  }
  if (params.rear_swing_guard) {
    const RearContacts rear = rearContacts(params, nd);
    // A left turn swings the rear to the right, a right turn to the left.
    const bool into =
        (command.angular_radps > 0.0 && rear.right) || (command.angular_radps < 0.0 && rear.left);
    if (into) command.angular_radps = 0.0;
  }
  return command;
}

}  // namespace corridor::nav
