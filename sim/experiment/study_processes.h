#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "sim/experiment/trial_record.h"
#include "sim/spec/study_spec.h"

namespace corridor::sim::experiment {

struct StudyRunOptions;

/// One trial of a study, fixed before any runs.
struct StudyJob {
  const spec::StudyCondition* condition = nullptr;  ///< of the study being run
  int index = 0;                                    ///< the trial's index in its condition
  std::uint64_t seed = 0;                           ///< trialSeed(study seed, condition, index)
};

/// What a program that holds its own process-wide state must do around fork(): Python's
/// interpreter, whose lock must be taken and whose state be mended in the child.
struct ForkHooks {
  std::function<void()> before;           ///< in the parent, just before each fork
  std::function<void()> after_in_parent;  ///< in the parent, just after it
  std::function<void()> after_in_child;   ///< in the child, first thing
  std::function<void()> child_exiting;    ///< in the child, before it ends (flush its output)
};

/// Runs `jobs` in options.threads worker processes (forked from this one, each running one
/// trial at a time), handing out the next trial to whichever is free. records[j] and ran[j] are
/// set for each trial that finished; progress is called in this process, one call at a time.
/// Records cross a pipe as their JSON line, which reads back to the same bytes. Throws the
/// first trial's or callback's error, or that a worker died, once every worker has ended.
void runJobsInProcesses(const spec::StudySpec& study, const std::vector<StudyJob>& jobs,
                        const StudyRunOptions& options, std::vector<TrialRecord>& records,
                        std::vector<char>& ran);

}  // namespace corridor::sim::experiment
