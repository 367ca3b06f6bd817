#pragma once

#include <string>
#include <vector>

#include "sim/experiment/trial_record.h"

namespace corridor::sim::experiment {

/// One trial as one line of JSON (no trailing newline), keys in a fixed order: condition, trial,
/// seed, world, outcome, collision_body, cause ("" for a success), time_s, path_length_m,
/// min_clearance_m, rms_reference_error_m, frames, frames_stalled, stalls, longest_stall_s,
/// frames_no_floor, frames_one_wall, frames_no_walls, mean_dropout_fraction, sun_exposure,
/// trajectory (as [[t_s, x_m, y_m, yaw_rad], ...]). Doubles
/// are written so they read back bit for bit; the ones JSON cannot hold are the strings "nan",
/// "inf", "-inf" (a NaN's payload is not kept). Equal records give equal bytes, so two runs'
/// results can be compared with cmp. Throws std::runtime_error if a string field is not valid
/// UTF-8.
[[nodiscard]] std::string toJsonLine(const TrialRecord& record);

/// Reads what toJsonLine wrote. Every key must be present, none unknown, each of its type (ints
/// in range, the seed a non-negative integer, the outcome one of the names of TrialOutcome, the
/// cause "" or one of the names of FailureCause).
/// Throws std::runtime_error saying what is wrong.
[[nodiscard]] TrialRecord trialRecordFromJson(const std::string& line);

/// Reads a JSON-lines file of trial records. An empty file gives none; a missing final newline is
/// fine if the last line parses. Throws std::runtime_error as `PATH:LINE: problem` on a bad line
/// (a truncated last line, as an interrupted run leaves, is named as such), and io::IoError if
/// the file cannot be read.
[[nodiscard]] std::vector<TrialRecord> readTrialsJsonl(const std::string& path);

/// Reads a study's journal (StudyFolder::append), as readTrialsJsonl does, except that a truncated
/// last line (the one being written when the run was killed) is dropped and reported through
/// `dropped_truncated_line` instead of failing.
[[nodiscard]] std::vector<TrialRecord> readTrialsJournal(const std::string& path,
                                                         bool& dropped_truncated_line);

}  // namespace corridor::sim::experiment
