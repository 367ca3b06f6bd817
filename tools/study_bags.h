#pragma once

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "sim/experiment/trial_record.h"
#include "sim/spec/study_spec.h"

namespace corridor::tools {

/// Which trials of a study `study --bags` records: "none", "failed" or "all".
enum class StudyBags { kNone, kFailed, kAll };

/// Replays the chosen trials of a finished study, each exactly as the study ran it (its condition,
/// index and seed), into `dir`/bag_CONDITION_INDEX.bag. Each replay's record must equal the
/// study's, byte for byte, or the bag is refused (it would not show the trial the study judged).
/// Writes one line per bag to `out`; returns false after one line on `errors`.
bool writeStudyBags(const sim::spec::StudySpec& study,
                    const std::vector<sim::experiment::TrialRecord>& records, StudyBags which,
                    int points_every, const std::filesystem::path& dir, std::ostream& out,
                    std::ostream& errors);

}  // namespace corridor::tools
