#pragma once

#include <Eigen/Core>
#include <vector>

#include "nav/pose2.h"
#include "sim/spec/robot_spec.h"

namespace corridor::sim::experiment {

/// How far ahead of the robot's front the floor counts for its sun exposure.
inline constexpr double kSunExposureAheadM = 2.0;

/// Whether the sun reaches the robot at `pose` (ground truth, world frame): some sunlit floor
/// patch (casting::sunlitFloorPatches: the windows' light on the floor, bodies' shadows not
/// subtracted) touches its footprint or the floor up to `ahead_m` beyond its front, across the
/// robot's width: where it stands and where it is about to drive.
[[nodiscard]] bool sunReachesRobot(const std::vector<std::vector<Eigen::Vector2d>>& sunlit_patches,
                                   const nav::Pose2& pose, const spec::FootprintSpec& footprint,
                                   double ahead_m = kSunExposureAheadM);

}  // namespace corridor::sim::experiment
