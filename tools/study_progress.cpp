#include "tools/study_progress.h"

#include <cmath>
#include <cstdio>

namespace corridor::tools {

std::string shortDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const long s = std::lround(seconds);
  char text[32];
  if (s < 60) {
    std::snprintf(text, sizeof text, "%lds", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  }
  return text;
}

StudyProgress::StudyProgress(int total, std::ostream& out, bool terminal)
    : total_(total), out_(out), terminal_(terminal) {}

void StudyProgress::trialDone(const sim::experiment::TrialRecord& record, double elapsed_s) {
  ++done_;
  if (record.outcome == sim::experiment::TrialOutcome::kSuccess) ++successes_;
  const double left_s = elapsed_s / done_ * (total_ - done_);
  const std::string counts = "[" + std::to_string(done_) + "/" + std::to_string(total_) + "] ";
  const std::string tally =
      std::to_string(successes_) + " successes, " +
      (done_ < total_ ? "ETA " + shortDuration(left_s) : "done in " + shortDuration(elapsed_s));
  if (terminal_) {
    // \r and "erase to end of line" keep one line that shrinks as well as grows.
    out_ << "\r\033[K" << counts << tally << std::flush;
    return;
  }
  char time[32];
  std::snprintf(time, sizeof time, "%.1f", record.time_s);
  out_ << counts << record.condition << " #" << record.trial << " (" << record.world
       << "): " << record.outcome
       << (record.collision_body.empty() ? "" : " with " + record.collision_body) << " at " << time
       << " s; " << tally << '\n'
       << std::flush;
}

void StudyProgress::finish() {
  if (terminal_ && done_ > 0) out_ << '\n' << std::flush;
}

}  // namespace corridor::tools
