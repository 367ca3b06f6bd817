#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "sim/experiment/trial.h"
#include "sim/experiment/trial_record.h"
#include "sim/spec/study_spec.h"

namespace corridor::tools {

/// Which trials of a study `study --bags` or `--videos` replays: "none", "failed" or "all".
enum class ReplayChoice { kNone, kFailed, kAll };

/// "none", "failed" or "all" as a choice (anything else is none; the flags check the names).
[[nodiscard]] ReplayChoice replayChoice(const std::string& name);

/// Runs one trial to its end into the file at `path` (a bag, a video) and returns its record.
using TrialRecorder =
    std::function<const sim::experiment::TrialRecord&(sim::experiment::Trial&, const std::string&)>;

/// Replays the chosen trials of a finished study, each exactly as the study ran it (its condition,
/// index and seed), through `recorder` into `dir`/PREFIX_CONDITION_INDEX.EXTENSION. Each replay's
/// record must equal the study's, byte for byte, or its file is removed and refused (it would not
/// show the trial the study judged). Writes one line per file to `out`; returns 0, or the exit
/// status after one line on `errors` naming `flag` (kIoFailure when a file cannot be written).
[[nodiscard]] int replayStudyTrials(const sim::spec::StudySpec& study,
                       const std::vector<sim::experiment::TrialRecord>& records, ReplayChoice which,
                       const std::filesystem::path& dir, const std::string& prefix,
                       const std::string& extension, const std::string& flag,
                       const TrialRecorder& recorder, std::ostream& out, std::ostream& errors);

}  // namespace corridor::tools
