#include "sim/experiment/failed_stops.h"

#include <algorithm>
#include <cstdio>
#include <limits>

namespace corridor::sim::experiment {
namespace {

// Metres to two decimals under the "C" locale, which the simulator never changes.
std::string metres(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}

struct Stops {
  int failed = 0;
  double lowest_x = std::numeric_limits<double>::infinity();
  double highest_x = -std::numeric_limits<double>::infinity();
};

}  // namespace

std::string failedStopsMarkdown(const std::vector<TrialRecord>& records,
                                const std::vector<std::string>& condition_order,
                                const std::map<std::string, CorridorExtent>& corridors) {
  // condition -> corridor -> where its failed trials ended.
  std::map<std::string, std::map<std::string, Stops>> by_condition;
  for (const TrialRecord& r : records) {
    if (r.outcome == TrialOutcome::kSuccess || r.trajectory.empty()) continue;
    Stops& s = by_condition[r.condition][r.world];
    ++s.failed;
    s.lowest_x = std::min(s.lowest_x, r.trajectory.back().x_m);
    s.highest_x = std::max(s.highest_x, r.trajectory.back().x_m);
  }
  if (by_condition.empty()) return "";
  std::string md =
      "| condition | corridor | failed | stopped at x (m) | to the exit line (m, least) | to the "
      "walls' end (m, least) |\n|---|---|---|---|---|---|\n";
  for (const std::string& condition : condition_order) {
    const auto found = by_condition.find(condition);
    if (found == by_condition.end()) continue;
    for (const auto& [corridor, s] : found->second) {
      const auto extent = corridors.find(corridor);
      const bool known = extent != corridors.end();
      md += "| " + condition + " | " + corridor + " | " + std::to_string(s.failed) + " | " +
            metres(s.lowest_x) + " to " + metres(s.highest_x) + " | " +
            (known ? metres(extent->second.exit_x_m - s.highest_x) : "—") + " | " +
            (known ? metres(extent->second.walls_end_x_m - s.highest_x) : "—") + " |\n";
    }
  }
  return md;
}

}  // namespace corridor::sim::experiment
