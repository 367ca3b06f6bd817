#include "sim/experiment/failed_stops.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace corridor::sim::experiment {
namespace {

TrialRecord endedAt(const std::string& condition, const std::string& world, TrialOutcome outcome,
                    double x_m) {
  TrialRecord r;
  r.condition = condition;
  r.world = world;
  r.outcome = outcome;
  r.trajectory = {{0.0, 0.8, -0.6, 0.0}, {10.0, x_m, -0.6, 0.0}};
  return r;
}

TEST(FailedStops, RangePerConditionAndCorridorWithTheDistancesLeft) {
  const std::map<std::string, CorridorExtent> corridors{{"paper_corridor", {14.0, 19.0}}};
  const std::vector<TrialRecord> records{
      endedAt("daylight", "paper_corridor", TrialOutcome::kStuck, 5.5),
      endedAt("daylight", "paper_corridor", TrialOutcome::kCollision, 6.25),
      endedAt("daylight", "paper_corridor", TrialOutcome::kSuccess, 14.5),
      endedAt("night", "other_corridor", TrialOutcome::kTimeout, 3.0),
  };
  const std::string md = failedStopsMarkdown(records, {"night", "daylight"}, corridors);
  // Conditions in the study's order; the last stop 7.75 m before the exit line and 12.75 m
  // before the walls' end; an unknown corridor gets its x range only.
  const std::string expected =
      "| condition | corridor | failed | stopped at x (m) | to the exit line (m, least) | to the "
      "walls' end (m, least) |\n|---|---|---|---|---|---|\n"
      "| night | other_corridor | 1 | 3.00 to 3.00 | — | — |\n"
      "| daylight | paper_corridor | 2 | 5.50 to 6.25 | 7.75 | 12.75 |\n";
  EXPECT_EQ(md, expected);
}

TEST(FailedStops, NothingWithoutFailures) {
  EXPECT_EQ(failedStopsMarkdown({endedAt("daylight", "c", TrialOutcome::kSuccess, 14.5)},
                                {"daylight"}, {}),
            "");
}

}  // namespace
}  // namespace corridor::sim::experiment
