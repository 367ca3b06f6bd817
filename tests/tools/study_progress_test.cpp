#include "tools/study_progress.h"

#include <gtest/gtest.h>

#include <sstream>

namespace corridor::tools {
namespace {

using sim::experiment::TrialOutcome;

sim::experiment::TrialRecord record(TrialOutcome outcome, int trial) {
  sim::experiment::TrialRecord r;
  r.condition = "night";
  r.trial = trial;
  r.world = "paper_corridor";
  r.outcome = outcome;
  r.time_s = 21.3;
  if (outcome == TrialOutcome::kCollision) r.collision_body = "box_on_path";
  return r;
}

TEST(ShortDuration, ReadsAtAGlance) {
  EXPECT_EQ(shortDuration(0.4), "0s");
  EXPECT_EQ(shortDuration(59.4), "59s");
  EXPECT_EQ(shortDuration(200), "3m20s");
  EXPECT_EQ(shortDuration(3900), "1h05m");
  EXPECT_EQ(shortDuration(-1), "?");
}

TEST(StudyProgress, OneLinePerTrialOffATerminalWithCountsAndEta) {
  std::ostringstream out;
  StudyProgress progress(4, out, false);
  progress.trialDone(record(TrialOutcome::kSuccess, 0), 10.0);
  progress.trialDone(record(TrialOutcome::kCollision, 1), 20.0);
  EXPECT_EQ(out.str(),
            "[1/4] night #0 (paper_corridor): success at 21.3 s; 1 successes, ETA 30s\n"
            "[2/4] night #1 (paper_corridor): collision with box_on_path at 21.3 s; "
            "1 successes, ETA 20s\n");
  progress.trialDone(record(TrialOutcome::kSuccess, 2), 30.0);
  progress.trialDone(record(TrialOutcome::kStuck, 3), 125.0);
  EXPECT_NE(out.str().find("[4/4] night #3 (paper_corridor): stuck at 21.3 s; 2 successes, "
                           "done in 2m05s\n"),
            std::string::npos)
      << out.str();
  EXPECT_EQ(progress.done(), 4);
  EXPECT_EQ(progress.successes(), 2);
  progress.finish();
  EXPECT_EQ(out.str().back(), '\n');
}

TEST(StudyProgress, OnATerminalOneLineIsRewrittenAndEndedOnce) {
  std::ostringstream out;
  StudyProgress progress(3, out, true);
  progress.trialDone(record(TrialOutcome::kSuccess, 0), 5.0);
  progress.trialDone(record(TrialOutcome::kTimeout, 1), 10.0);
  progress.finish();
  EXPECT_EQ(out.str(), "\r\033[K[1/3] 1 successes, ETA 10s\r\033[K[2/3] 1 successes, ETA 5s\n");
}

}  // namespace
}  // namespace corridor::tools
