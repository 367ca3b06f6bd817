#pragma once

#include <ostream>
#include <string>
#include <vector>
#include "tools/cli_flags.h"

namespace corridor::tools {

/// What `corridor-sim study` is asked to do.
struct StudyOptions {
  std::string study_file;
  int threads = 0;            ///< 0: every core
  std::string shard = "0/1";  ///< K/N: run the trials whose index % N == K
  int trials = 0;             ///< 0: as the study says; otherwise this many per condition
  std::string out_dir;
  bool overwrite = false;  ///< replace the results already in out_dir (else refused)
  /// A stopped study's output folder: run only its missing trials (study, trials and shard come
  /// from its study.json; study_file, out_dir, trials and shard are then ignored).
  std::string resume_dir;
  /// Which trials to replay into ROS bags afterwards: "none", "failed" or "all".
  std::string bags = "none";
  int bag_points_every = 10;  ///< each bag's point cloud every n-th frame; 0: none
  /// Which trials to replay into MP4 videos (the panel view at 10 fps): "none", "failed", "all".
  std::string videos = "none";
  /// Whether `errors` is a terminal: one progress line kept up to date, else one line per trial.
  bool progress_on_terminal = false;
};

/// Runs the study (or resumes one), reporting progress on `errors`; SIGINT and SIGTERM stop it
/// after the running trials, keeping every finished one (exit 128 + the signal). Writes
/// trials.jsonl, summary.csv, report.md, study.json (what merge and resume need), timing.json
/// (wall-clock times, kept apart so that equal seeds give equal bytes elsewhere) and
/// top_<condition>.png, one top view per condition linked from report.md, and with `bags` the
/// chosen trials replayed into bag_<condition>_<index>.bag, with `videos` into
/// video_<condition>_<index>.mp4 (see replayStudyTrials). Returns 0, or 2
/// for a bad input or when the top views cannot be drawn (one line on `errors`; the results are
/// still written, the report without pictures).
int runStudyCommand(const StudyOptions& options, std::ostream& out, std::ostream& errors);

/// `corridor-sim merge DIR... --out DIR`: joins shard folders into one, as if run unsharded,
/// drawing the top views again over all trials when the study file recorded in study.json can
/// still be read (otherwise one line says so and the report has no pictures). An out_dir that
/// already holds results is refused unless `overwrite` (the shards are read before it is
/// cleared, so it may be one of them).
int runMergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                    bool overwrite, std::ostream& out, std::ostream& errors);

/// Adds `study STUDY --out DIR [--threads --shard --trials --overwrite --bags --videos]` and its
/// `study --resume DIR` to `app`.
Subcommand addStudyCommand(CLI::App& app);

/// Adds `merge DIR... --out DIR [--overwrite]` to `app`.
Subcommand addMergeCommand(CLI::App& app);

}  // namespace corridor::tools
