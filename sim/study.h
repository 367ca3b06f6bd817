#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/scenario_spec.h"
#include "sim/study_report.h"
#include "sim/study_spec.h"
#include "sim/trial_record.h"

namespace corridor::sim {

/// The seed of trial `index` of `condition`: derived from the study seed alone, so any trial
/// replays by itself.
std::uint64_t trialSeed(std::uint64_t study_seed, const std::string& condition, int index);

/// The scenario trial `index` of a condition runs: its world chosen from the study's worlds, with
/// the start kept at the same distance from the followed wall and TD_o set to that corridor's
/// width.
ScenarioSpec trialScenario(const StudySpec& study, const StudyCondition& condition, int index);

/// Runs the trials of the study that shard `shard` of `shards` owns (index % shards == shard) on
/// `threads` threads and returns their records in canonical order (conditions as listed, then
/// trial index): the same bytes for any thread count. `progress` (may be empty) is called after
/// each trial from the thread that ran it, with the record and that trial's wall time.
std::vector<TrialRecord> runStudy(
    const StudySpec& study, int threads, int shard, int shards,
    const std::function<void(const TrialRecord&, double)>& progress = {});

}  // namespace corridor::sim
