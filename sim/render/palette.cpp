#include "sim/render/palette.h"

namespace corridor::sim::render {

Rgb solidColour(SolidKind kind) {
  switch (kind) {
    case SolidKind::kFloor:
      return palette::kFloor;
    case SolidKind::kWall:
      return palette::kWall;
    case SolidKind::kSkirting:
      return palette::kSkirting;
    case SolidKind::kBox:
      return palette::kBox;
    case SolidKind::kPillar:
      return palette::kPillar;
    case SolidKind::kDoor:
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
