#include "sim/render/palette.h"

namespace corridor::sim::render {

Rgb solidColour(physics::SolidKind kind) {
  switch (kind) {
    case physics::SolidKind::kFloor:
      return palette::kFloor;
    case physics::SolidKind::kWall:
      return palette::kWall;
    case physics::SolidKind::kSkirting:
      return palette::kSkirting;
    case physics::SolidKind::kBox:
      return palette::kBox;
    case physics::SolidKind::kPillar:
      return palette::kPillar;
    case physics::SolidKind::kDoor:
      return palette::kDoor;
  }
  return palette::kWall;
}

Rgb outcomeColour(std::string_view outcome) {
  if (outcome == "success") return palette::kSuccess;
  if (outcome == "collision") return palette::kCollision;
  if (outcome == "timeout" || outcome == "stuck") return palette::kTimeout;
  if (outcome == "lost_walls") return palette::kLostWalls;
  return palette::kOtherFailure;
}

}  // namespace corridor::sim::render
