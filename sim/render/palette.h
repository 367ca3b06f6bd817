#pragma once

#include "sim/experiment/trial_outcome.h"
#include "sim/physics/corridor_solids.h"
#include "sim/render/rgb_image.h"

namespace corridor::sim::render {

/// The colours every snapshot uses, so that a box looks the same in a top view, a chase view and
/// a legend (and tests can look for them).
namespace palette {
inline constexpr Rgb kBackground{34, 38, 46};      ///< outside the world
inline constexpr Rgb kFloor{196, 190, 176};        ///< floor (light grey vinyl)
inline constexpr Rgb kSunlit{255, 226, 120};       ///< sunlit floor patch
inline constexpr Rgb kWall{120, 124, 132};         ///< wall
inline constexpr Rgb kSkirting{92, 52, 28};        ///< skirting board (dark brown)
inline constexpr Rgb kBox{205, 140, 60};           ///< cardboard box
inline constexpr Rgb kPillar{150, 150, 160};       ///< pillar
inline constexpr Rgb kDoor{140, 96, 62};           ///< door leaf in a recess
inline constexpr Rgb kWindow{110, 190, 240};       ///< window opening, seen from above
inline constexpr Rgb kEntrance{40, 160, 80};       ///< entrance line
inline constexpr Rgb kExit{200, 40, 40};           ///< exit line
inline constexpr Rgb kReference{40, 90, 220};      ///< reference line at td from the wall
inline constexpr Rgb kRobot{210, 40, 40};          ///< robot body (chase view)
inline constexpr Rgb kWheel{30, 30, 30};           ///< wheels (chase view)
inline constexpr Rgb kText{245, 245, 245};         ///< labels
inline constexpr Rgb kTextBackground{20, 22, 28};  ///< behind labels
inline constexpr Rgb kSuccess{30, 150, 60};        ///< trajectory of a successful trial
inline constexpr Rgb kCollision{220, 30, 30};      ///< trajectory ending in a collision
inline constexpr Rgb kTimeout{235, 130, 20};       ///< timeout or stuck
inline constexpr Rgb kOtherFailure{20, 20, 20};    ///< tipped, numerical_error, controller_error
inline constexpr Rgb kFailureMark{255, 255, 255};  ///< cross at a failure point (outlined)
}  // namespace palette

/// The colour a kind of solid is drawn in.
[[nodiscard]] Rgb solidColour(physics::SolidKind kind);

/// The colour of a trajectory by its trial's outcome.
[[nodiscard]] Rgb outcomeColour(experiment::TrialOutcome outcome);

}  // namespace corridor::sim::render
