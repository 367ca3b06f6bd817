#pragma once

#include <ostream>
#include <string>

#include "sim/experiment/trial_record.h"

namespace corridor::tools {

/// "45s", "3m20s", "1h05m": a duration short enough for a progress line.
[[nodiscard]] std::string shortDuration(double seconds);

/// Tells a person watching a study how far it is: trials done of the total, successes so far and
/// the time left, estimated from the mean wall time per finished trial. On a terminal it keeps one
/// line up to date; elsewhere (a log file, a Slurm job's output) it writes one line per trial,
/// since carriage returns would only clutter the file.
class StudyProgress {
 public:
  /// `total` trials are to run; lines go to `out`; `terminal` says whether `out` is a tty.
  StudyProgress(int total, std::ostream& out, bool terminal);

  /// Reports that the trial `record` ended when the study had run for `elapsed_s` seconds.
  void trialDone(const sim::experiment::TrialRecord& record, double elapsed_s);

  /// Ends the terminal's progress line, so that what follows starts on a line of its own.
  void finish();

  /// Trials reported so far.
  [[nodiscard]] int done() const { return done_; }

  /// Successful trials reported so far.
  [[nodiscard]] int successes() const { return successes_; }

 private:
  int total_;
  std::ostream& out_;
  bool terminal_;
  int done_ = 0;
  int successes_ = 0;
};

}  // namespace corridor::tools
