#pragma once

#include <map>
#include <string>
#include <vector>

#include "sim/experiment/trial_record.h"

namespace corridor::sim::experiment {

/// Where a corridor judges its trials and where its walls end, along the world's x (m).
struct CorridorExtent {
  double exit_x_m = 0.0;       ///< the exit line
  double walls_end_x_m = 0.0;  ///< the corridor's open far end
};

/// report.md's "Where the failed trials stopped": per condition and corridor, how many trials
/// failed, the x range where they ended (the robot's centre), and the least distance from there
/// to the exit line and to the walls' end, so that a reader sees whether any stopped because the
/// corridor ended in view. Corridors missing from `corridors` (a folder written before study.json
/// recorded them) get their x range only. Empty text when no trial failed.
[[nodiscard]] std::string failedStopsMarkdown(
    const std::vector<TrialRecord>& records, const std::vector<std::string>& condition_order,
    const std::map<std::string, CorridorExtent>& corridors);

}  // namespace corridor::sim::experiment
