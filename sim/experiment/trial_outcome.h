#pragma once

#include <array>
#include <iosfwd>
#include <map>
#include <optional>
#include <string_view>

namespace corridor::sim::experiment {

/// How a trial ended, or that it has not yet. Each has a fixed name (name()): the text that
/// trials.jsonl, report.md, the pictures' legends and the CLI show. The order of declaration means
/// nothing; whatever lists outcomes lists them by name (TrialOutcomeCounts).
enum class TrialOutcome {
  kRunning,         ///< "running": not ended yet (a record before its trial finishes)
  kSuccess,         ///< "success": every corner of the footprint past the exit line
  kCollision,       ///< "collision": touched a wall, skirting, box or pillar (collision_body)
  kTimeout,         ///< "timeout": not past the exit by the time limit
  kStuck,           ///< "stuck": no progress along the corridor for stuck_time_s
  kTipped,          ///< "tipped": the chassis' up axis leaned past the scenario's limit
  kNumericalError,  ///< "numerical_error": a non-finite pose or odometry
  /// "controller_error": the controller threw, returned a non-finite command or took longer
  /// than its budget (the record's controller_error says which)
  kControllerError,
};

/// Every outcome, in the order of declaration (for tests and for error messages naming them).
inline constexpr std::array<TrialOutcome, 8> kTrialOutcomes = {
    TrialOutcome::kRunning,        TrialOutcome::kSuccess, TrialOutcome::kCollision,
    TrialOutcome::kTimeout,        TrialOutcome::kStuck,   TrialOutcome::kTipped,
    TrialOutcome::kNumericalError, TrialOutcome::kControllerError};

/// The outcome's name: "running", "success", "collision", "timeout", "stuck", "tipped",
/// "numerical_error", "controller_error".
[[nodiscard]] std::string_view name(TrialOutcome outcome);

/// The outcome whose name() is `text` exactly (case and all), or std::nullopt for any other text.
/// Returns rather than throws, because only the caller knows what its error should name (a file
/// and line, a JSON key, a flag).
[[nodiscard]] std::optional<TrialOutcome> parseTrialOutcome(std::string_view text);

/// Writes name(outcome), so that an outcome prints as it always did as a string.
std::ostream& operator<<(std::ostream& out, TrialOutcome outcome);

/// Orders outcomes alphabetically by name: the order in which reports and legends have always
/// listed them (they were strings in a std::map), which a new enumerator must not change.
struct TrialOutcomeNameLess {
  /// True when a's name sorts before b's.
  bool operator()(TrialOutcome a, TrialOutcome b) const;
};

/// A count per outcome, iterated by name (see TrialOutcomeNameLess).
using TrialOutcomeCounts = std::map<TrialOutcome, int, TrialOutcomeNameLess>;

}  // namespace corridor::sim::experiment
