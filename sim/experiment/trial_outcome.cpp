#include "sim/experiment/trial_outcome.h"

#include <ostream>

namespace corridor::sim::experiment {

std::string_view name(TrialOutcome outcome) {
  switch (outcome) {
    case TrialOutcome::kRunning:
      return "running";
    case TrialOutcome::kSuccess:
      return "success";
    case TrialOutcome::kCollision:
      return "collision";
    case TrialOutcome::kTimeout:
      return "timeout";
    case TrialOutcome::kStuck:
      return "stuck";
    case TrialOutcome::kTipped:
      return "tipped";
    case TrialOutcome::kNumericalError:
      return "numerical_error";
    case TrialOutcome::kControllerError:
      return "controller_error";
  }
  // Only a value cast from outside the enumerators gets here; name it rather than crash.
  return "invalid";
}

std::optional<TrialOutcome> parseTrialOutcome(std::string_view text) {
  // The inverse of name() by search, so that the names are written once.
  for (const TrialOutcome outcome : kTrialOutcomes) {
    if (name(outcome) == text) return outcome;
  }
  return std::nullopt;
}

bool TrialOutcomeNameLess::operator()(TrialOutcome a, TrialOutcome b) const {
  return name(a) < name(b);
}

std::ostream& operator<<(std::ostream& out, TrialOutcome outcome) { return out << name(outcome); }

}  // namespace corridor::sim::experiment
