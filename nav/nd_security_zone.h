#pragma once

#include "nav/nearness_diagram.h"

namespace corridor::nav {

/// ND's security distance d_s along a bearing, measured from the robot's outline outward: the
/// distance within which an obstacle makes a low-safety situation. Uniform (our choice: every
/// bearing security_distance_m), or Player's zone (`InicializarDS`, nd.cc): avoid_dist_m ahead
/// of the front arc, a quarter of it behind the rear, joined by arcs about the corners and by
/// the line tangent to both corners' arcs along each side.
[[nodiscard]] double securityDistance(const NdParams& params, double bearing_rad);

}  // namespace corridor::nav
