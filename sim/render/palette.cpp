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

Rgb outcomeColour(experiment::TrialOutcome outcome) {
  switch (outcome) {
    case experiment::TrialOutcome::kSuccess:
      return palette::kSuccess;
    case experiment::TrialOutcome::kCollision:
      return palette::kCollision;
    // Neither reached the exit in time (stuck: without moving on for a while): one colour.
    case experiment::TrialOutcome::kTimeout:
    case experiment::TrialOutcome::kStuck:
      return palette::kTimeout;
    case experiment::TrialOutcome::kRunning:
    case experiment::TrialOutcome::kTipped:
    case experiment::TrialOutcome::kNumericalError:
    case experiment::TrialOutcome::kControllerError:
      return palette::kOtherFailure;
  }
  return palette::kOtherFailure;
}

}  // namespace corridor::sim::render
