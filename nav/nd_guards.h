#pragma once

#include "nav/nearness_diagram.h"
#include "nav/velocity_command.h"

namespace corridor::nav {

/// Player's corrections of a command for a rectangular robot, after the motion law (IterarND,
/// nd.cc), each applied when its NdParams switch is on:
/// - front_contact_guard (`GiroBrusco`): a closest obstacle (ND's left or right one) ahead of the
///   front corners within the guard margin of the front arc stops forward motion, so the robot
///   turns in place; one on each side stops the rotation instead.
/// - rear_swing_guard (`Cutting`): an obstacle beside the rear half within half the guard margin
///   of the outline forbids the rotation that swings the rear towards it (both sides, or one
///   behind the rear, forbid any). Player then winds the rotation down at its assumed 0.75
///   rad/s^2; here it stops at once and the drive's own acceleration limits wind it down.
[[nodiscard]] VelocityCommand applyRectangleGuards(const NdParams& params, const NdResult& nd,
                                                   VelocityCommand command);

}  // namespace corridor::nav
