#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "sim/experiment/failed_stops.h"
#include "sim/experiment/study_report.h"
#include "sim/experiment/trial_record.h"
#include "sim/io/line_journal.h"
#include "sim/spec/study_spec.h"

namespace corridor::sim::experiment {

/// What a study folder's study.json records: what merge needs to rebuild the report (the name,
/// the conditions in order, the paper's counts, the sweep axis and each condition's value on it),
/// the study file (absolute) to draw the top views again, and what resume needs (the trial count
/// and shard it ran with, and the build whose arithmetic computed the trials).
struct StudyDescription {
  std::string name;
  std::vector<std::string> conditions;
  std::map<std::string, spec::PaperCount> paper;
  std::string sweep_axis;                        ///< empty when the study is not a sweep
  std::map<std::string, double> sweep_values;    ///< condition -> value, for a sweep
  std::map<std::string, std::string> baselines;  ///< condition -> the condition it is set beside
  std::string study_file;
  int trials = 0;                ///< per condition
  std::string shard = "0/1";     ///< "K/N", or "merged" for a folder merge wrote (not resumable)
  nlohmann::ordered_json build;  ///< buildIdentityJson() of the run; null in older folders
  /// Each corridor's exit line and walls' end by world name; empty in older folders.
  std::map<std::string, CorridorExtent> corridors;
};

/// The description of `study` run from `study_file` as shard `shard` of `shards` by this build.
[[nodiscard]] StudyDescription describeStudy(const spec::StudySpec& study,
                                             const std::string& study_file, int shard, int shards);

/// study.json's text for `description`.
[[nodiscard]] std::string studyJson(const StudyDescription& description);

/// Reads a study.json; throws std::runtime_error naming the file when it is missing or not one,
/// io::IoError when it is there but cannot be read.
[[nodiscard]] StudyDescription readStudyJson(const std::filesystem::path& path);

/// The per-condition summaries of `records` as the description's report gives them.
[[nodiscard]] std::vector<ConditionSummary> summariseStudy(const StudyDescription& description,
                                                           const std::vector<TrialRecord>& records);

/// Writes a study's records into `dir`, each file atomically: trials.jsonl, summary.csv and
/// study.json. Throws io::IoError.
void writeStudyRecords(const std::filesystem::path& dir, const StudyDescription& description,
                       const std::vector<TrialRecord>& records);

/// Writes a study's report.md into `dir` atomically, with `report_lines` after the tables (links
/// to the pictures drawn). Throws io::IoError.
void writeStudyReport(const std::filesystem::path& dir, const StudyDescription& description,
                      const std::vector<TrialRecord>& records,
                      const std::vector<std::string>& report_lines);

/// Writes a study's results: its records, then its report (the pictures, when any, go between).
void writeStudyResults(const std::filesystem::path& dir, const StudyDescription& description,
                       const std::vector<TrialRecord>& records,
                       const std::vector<std::string>& report_lines);

/// A study's output folder while the study runs: study.json written first, then each finished
/// trial appended to a journal, so that a run killed at any moment loses no finished trial and
/// can be resumed; finish() writes the results and removes the journal.
class StudyFolder {
 public:
  /// The journal's file name inside the folder.
  static constexpr const char* kJournal = "trials.journal.jsonl";

  /// Starts a study in `dir`, an existing folder without results: writes study.json and opens an
  /// empty journal. Throws io::IoError when a file cannot be written.
  [[nodiscard]] static StudyFolder create(const std::filesystem::path& dir,
                                          StudyDescription description);

  /// Opens a stopped study's folder to run its missing trials, appending to its journal. Throws
  /// std::runtime_error for a folder merge wrote, or one whose trials were computed in another
  /// arithmetic class than this process's (the rest would not be the same study).
  [[nodiscard]] static StudyFolder resume(const std::filesystem::path& dir);

  /// What study.json says.
  [[nodiscard]] const StudyDescription& description() const { return description_; }
  /// The folder.
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }

  /// The trials the folder already holds (trials.jsonl and the journal, each once), in study
  /// order. Each must belong to `study` (condition, index within the trial count and shard, and
  /// the seed the study derives for it), else std::runtime_error; a journal line cut short by
  /// the stop is dropped and said on `notes`.
  [[nodiscard]] std::vector<TrialRecord> finishedTrials(const spec::StudySpec& study,
                                                        std::ostream& notes) const;

  /// Appends a finished trial to the journal; not thread-safe (one caller at a time). Throws
  /// io::IoError when it cannot, leaving the journal with its earlier trials whole.
  void append(const TrialRecord& record);

  /// Closes the journal and removes it, once trials.jsonl and the report hold every trial of the
  /// folder. Throws io::IoError.
  void finish();

 private:
  StudyFolder(std::filesystem::path dir, StudyDescription description, bool append_to_journal);

  std::filesystem::path dir_;
  StudyDescription description_;
  io::LineJournal journal_;
};

/// Shard folders read for merging: their common description (shard "merged") and every trial
/// of them, merged into study order.
struct MergedShards {
  StudyDescription description;
  std::vector<TrialRecord> trials;
};

/// Reads the shard folders `dirs` of one study. Throws std::runtime_error naming the folder that
/// comes from another study or another arithmetic class than the first, and for repeated trials.
[[nodiscard]] MergedShards readShards(const std::vector<std::filesystem::path>& dirs);

}  // namespace corridor::sim::experiment
