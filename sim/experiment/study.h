#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sim/experiment/controller_catalogue.h"
#include "sim/experiment/study_processes.h"
#include "sim/experiment/study_report.h"
#include "sim/experiment/trial_record.h"
#include "sim/spec/scenario_spec.h"
#include "sim/spec/study_spec.h"

namespace corridor::sim::experiment {

/// The seed of trial `index` of `condition`: derived from the study seed alone, so any trial
/// replays by itself.
std::uint64_t trialSeed(std::uint64_t study_seed, const std::string& condition, int index);

/// The scenario trial `index` of a condition runs: its world chosen from the study's worlds, with
/// the start kept at the same distance from the followed wall, TD_o set to that corridor's
/// width and a sun placed by place and time turned by that world's bearing.
spec::ScenarioSpec trialScenario(const spec::StudySpec& study,
                                 const spec::StudyCondition& condition, int index);

/// How runStudy runs: threads (or processes), the shard, trials to leave out (already done, when
/// resuming), a stop flag (set from a signal handler), a progress callback and the controllers.
struct StudyRunOptions {
  /// Trials run at once: threads of this process, or worker processes with `processes`.
  int threads = 1;
  int shard = 0;
  int shards = 1;
  /// Trials for which this returns true are not run (may be empty: run every trial).
  std::function<bool(const std::string& condition, int index)> skip;
  /// Once this is true no further trial starts; the ones running finish (may be null).
  const std::atomic<bool>* stop = nullptr;
  /// Called after each trial, one call at a time, with the record and the trial's wall time.
  std::function<void(const TrialRecord&, double)> progress;
  /// Makes each trial's controller (null: the paper's stack, refusing any other). Its factories
  /// are called from the threads that run the trials.
  const ControllerCatalogue* controllers = nullptr;
  /// Run the trials in `threads` forked worker processes rather than threads: for controllers
  /// that hold a process-wide lock (Python's). The records are the same bytes either way.
  bool processes = false;
  /// What to do around each fork when `processes` (see ForkHooks).
  ForkHooks fork_hooks;
};

/// Runs the trial of `job` as runStudy does, driven by the controller the options' catalogue
/// makes for its scenario (the paper's stack without one).
[[nodiscard]] TrialRecord runStudyJob(const spec::StudySpec& study, const StudyJob& job,
                                      const StudyRunOptions& options);

/// Runs the study's trials that `options` selects and returns the records of those that ran to
/// their end, in canonical order (conditions as listed, then trial index): the same bytes for
/// any thread count. If a trial or the progress callback throws, no further trial starts, the
/// running ones finish and the first exception is thrown.
std::vector<TrialRecord> runStudy(const spec::StudySpec& study, const StudyRunOptions& options);

/// Runs the trials of the study that shard `shard` of `shards` owns (index % shards == shard) on
/// `threads` threads and returns their records in canonical order (conditions as listed, then
/// trial index): the same bytes for any thread count. `progress` (may be empty) is called after
/// each trial from the thread that ran it, with the record and that trial's wall time.
std::vector<TrialRecord> runStudy(
    const spec::StudySpec& study, int threads, int shard, int shards,
    const std::function<void(const TrialRecord&, double)>& progress = {});

}  // namespace corridor::sim::experiment
