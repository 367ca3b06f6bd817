// The failure-cause rules on constructed records: each rule gives its cause, just past its
// threshold and not just short of it, only within its window, and in its place in the order.
#include "sim/experiment/failure_cause.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace corridor::sim {
namespace {

using experiment::BodyEvidence;
using experiment::FailureCause;
using experiment::FrameEvidence;
using experiment::TrialOutcome;

constexpr double kEnd = 20.0;
constexpr double kFrameS = 1.0 / 30.0;
const std::string kBox = "box_on_path";

// A failed trial that ended at kEnd, advancing 0.75 m/s all along its 10 Hz trajectory.
experiment::TrialRecord failedTrial(TrialOutcome outcome, const std::string& body = "") {
  experiment::TrialRecord r;
  r.outcome = outcome;
  r.collision_body = body;
  r.time_s = kEnd;
  for (int i = 0; i <= 200; ++i) r.trajectory.push_back({0.1 * i, 0.075 * i, -0.7, 0.0});
  return r;
}

// 30 Hz frames over the last `seconds` before kEnd, all well: floor, the followed line 2 cm from
// the skirting, driving down the corridor, nothing in view. `edit` gets each frame and its time
// before the end.
std::vector<FrameEvidence> frames(const std::function<void(FrameEvidence&, double)>& edit = {},
                                  double seconds = 4.0) {
  std::vector<FrameEvidence> out;
  const int n = static_cast<int>(std::lround(seconds / kFrameS));
  for (int i = n - 1; i >= 0; --i) {
    FrameEvidence f;
    f.t_s = kEnd - i * kFrameS;
    f.followed_line_found = true;
    f.followed_line_error_m = 0.02;
    if (edit) edit(f, kEnd - f.t_s);
    out.push_back(f);
  }
  return out;
}

// Every `share`-th frame (by index from the end) of the last 2 s edited: the share of the rules'
// window for which it holds.
std::function<void(FrameEvidence&, double)> inShare(double share,
                                                    std::function<void(FrameEvidence&)> edit) {
  return [share, edit](FrameEvidence& f, double before_end_s) {
    if (before_end_s >= 2.0 - 1e-9) return;
    const int index = static_cast<int>(std::lround(before_end_s / kFrameS));
    // Frames 0..59 of the window; the first share * 60 of them get the edit.
    if (index < std::lround(share * 60.0)) edit(f);
  };
}

FailureCause causeOf(const experiment::TrialRecord& r, const std::vector<FrameEvidence>& f) {
  return experiment::failureCause(r, f);
}

TEST(FailureCause, NamesParseBackAndNoneIsEmpty) {
  EXPECT_EQ(experiment::name(FailureCause::kNone), "");
  EXPECT_EQ(experiment::parseFailureCause(""), FailureCause::kNone);
  std::set<std::string_view> names;
  for (const FailureCause c : experiment::kFailureCauses) {
    EXPECT_EQ(experiment::parseFailureCause(experiment::name(c)), c) << experiment::name(c);
    names.insert(experiment::name(c));
  }
  EXPECT_EQ(names.size(), experiment::kFailureCauses.size());
  EXPECT_EQ(experiment::parseFailureCause("Floor_lost"), std::nullopt);
  EXPECT_EQ(experiment::name(FailureCause::kObstacleUnseen), "obstacle_unseen");
  EXPECT_EQ(experiment::name(FailureCause::kWrongLine), "wrong_line");
}

TEST(FailureCause, TheListIsTheDeclarationOrderAfterNone) {
  // FailureCauseLess orders by declaration, which must be the precedence of kFailureCauses.
  for (std::size_t i = 0; i < experiment::kFailureCauses.size(); ++i) {
    EXPECT_EQ(experiment::kFailureCauses[i], static_cast<FailureCause>(i + 1));
  }
  EXPECT_TRUE(experiment::FailureCauseLess{}(FailureCause::kNone, FailureCause::kObstacleUnseen));
}

TEST(FailureCause, ASuccessHasNoCauseWhateverItsFrames) {
  const auto lost =
      frames([](FrameEvidence& f, double) { f.perception = nav::PerceptionStatus::kNoFloor; });
  EXPECT_EQ(causeOf(failedTrial(TrialOutcome::kSuccess), lost), FailureCause::kNone);
  EXPECT_EQ(causeOf(failedTrial(TrialOutcome::kRunning), lost), FailureCause::kNone);
}

TEST(FailureCause, ABodyInViewButNeverInTheGridIsObstacleUnseen) {
  const auto r = failedTrial(TrialOutcome::kCollision, kBox);
  const auto seen_not_mapped = frames([](FrameEvidence& f, double before) {
    if (before < 0.5) f.bodies.push_back({kBox, 0.04, false});
  });
  EXPECT_EQ(causeOf(r, seen_not_mapped), FailureCause::kObstacleUnseen);
  // Another body in the grid does not count for the one hit.
  auto other = seen_not_mapped;
  for (auto& f : other) f.bodies.push_back({"wall_right_1", 0.3, true});
  EXPECT_EQ(causeOf(r, other), FailureCause::kObstacleUnseen);
}

TEST(FailureCause, AnotherControllersTrialIsJudgedOnlyByWhatTheTrialCanSee) {
  // No perception, status, lines or grid: only the stream, the heading, the view and progress.
  const auto blind_stack = [](FrameEvidence& f, double) {
    f.stack_seen = false;
    f.followed_line_found = false;
    f.perception = nav::PerceptionStatus::kEmptyFrame;
  };
  const auto in_view = frames([&](FrameEvidence& f, double before) {
    blind_stack(f, before);
    if (before < 0.5) f.bodies.push_back({kBox, 0.04, false});
  });
  EXPECT_EQ(causeOf(failedTrial(TrialOutcome::kCollision, kBox), in_view), FailureCause::kUnknown);
  EXPECT_EQ(causeOf(failedTrial(TrialOutcome::kCollision, kBox), frames(blind_stack)),
            FailureCause::kObstacleOutOfView);
  const auto back = frames([&](FrameEvidence& f, double before) {
    blind_stack(f, before);
    f.heading_rad = 3.0;
  });
  EXPECT_EQ(causeOf(failedTrial(TrialOutcome::kTimeout), back), FailureCause::kTurnedBack);
  EXPECT_EQ(causeOf(failedTrial(TrialOutcome::kTimeout), frames(blind_stack)),
            FailureCause::kUnknown);
  EXPECT_EQ(causeOf(failedTrial(TrialOutcome::kControllerError), frames()), FailureCause::kNone);
}

TEST(FailureCause, ABodyInTheGridInTheLastSecondIsCollisionSeen) {
  const auto r = failedTrial(TrialOutcome::kCollision, kBox);
  const auto mapped_once = frames([](FrameEvidence& f, double before) {
    if (before < 1.0) f.bodies.push_back({kBox, 0.04, std::abs(before - 0.8) < 1e-6});
  });
  EXPECT_EQ(causeOf(r, mapped_once), FailureCause::kCollisionSeen);
  // In the grid only 1.5 s before the contact: outside the second the rule looks at.
  const auto mapped_earlier = frames([](FrameEvidence& f, double before) {
    if (before < 2.0) f.bodies.push_back({kBox, 0.04, std::abs(before - 1.5) < 1e-6});
  });
  EXPECT_EQ(causeOf(r, mapped_earlier), FailureCause::kObstacleUnseen);
}

TEST(FailureCause, ABodyTooSmallInViewOrNeverThereIsOutOfView) {
  const auto r = failedTrial(TrialOutcome::kCollision, kBox);
  EXPECT_EQ(causeOf(r, frames()), FailureCause::kObstacleOutOfView);
  // A few stray pixels (0.05 % of the image) are not "in view".
  const auto stray = frames([](FrameEvidence& f, double) {
    f.bodies.push_back({kBox, 0.0005, false});
  });
  EXPECT_EQ(causeOf(r, stray), FailureCause::kObstacleOutOfView);
}

TEST(FailureCause, NoFloorInMoreThanHalfOfTheLastTwoSecondsIsFloorLost) {
  const auto r = failedTrial(TrialOutcome::kTimeout);
  for (const auto status : {nav::PerceptionStatus::kNoFloor, nav::PerceptionStatus::kEmptyFrame}) {
    const auto no_floor = [status](FrameEvidence& f) {
      f.perception = status;
      f.followed_line_found = false;
    };
    EXPECT_EQ(causeOf(r, frames(inShare(0.55, no_floor))), FailureCause::kFloorLost);
    EXPECT_NE(causeOf(r, frames(inShare(0.45, no_floor))), FailureCause::kFloorLost);
  }
  // Lost 2.1 to 4 s before the end, found since: not the cause.
  const auto earlier = frames([](FrameEvidence& f, double before) {
    if (before > 2.1) f.perception = nav::PerceptionStatus::kNoFloor;
  });
  EXPECT_EQ(causeOf(r, earlier), FailureCause::kUnknown);
}

TEST(FailureCause, FramesWithoutOdometryCountForNoPerceptionRule) {
  // After bad odometry the navigator reports an empty frame and no lines without looking.
  const auto bad = frames([](FrameEvidence& f, double) {
    f.status = nav::NavStatus::kBadOdometry;
    f.perception = nav::PerceptionStatus::kEmptyFrame;
    f.followed_line_found = false;
  });
  auto stalled = failedTrial(TrialOutcome::kTimeout);
  for (auto& s : stalled.trajectory) s.x_m = 1.0;
  EXPECT_EQ(causeOf(stalled, bad), FailureCause::kProgressStalled);
}

TEST(FailureCause, TheFollowedLineMissingInMostFramesIsFollowedLineLost) {
  const auto r = failedTrial(TrialOutcome::kTimeout);
  const auto missing = [](FrameEvidence& f) { f.followed_line_found = false; };
  EXPECT_EQ(causeOf(r, frames(inShare(0.55, missing))), FailureCause::kFollowedLineLost);
  EXPECT_EQ(causeOf(r, frames(inShare(0.45, missing))), FailureCause::kUnknown);
}

TEST(FailureCause, AFollowedLineFarFromTheSkirtingIsWrongLine) {
  const auto r = failedTrial(TrialOutcome::kCollision, "skirting_right_0");
  const auto off = [](double error_m) {
    return frames([error_m](FrameEvidence& f, double) { f.followed_line_error_m = error_m; });
  };
  EXPECT_EQ(causeOf(r, off(0.2)), FailureCause::kWrongLine);
  EXPECT_EQ(causeOf(r, off(0.1)), FailureCause::kObstacleOutOfView);
  // The share counts the frames that found the line: wrong in all 45 % that did is wrong_line.
  const auto found_wrong = frames(inShare(0.55, [](FrameEvidence& f) {
    f.followed_line_found = false;
    f.followed_line_error_m = std::nan("");
  }));
  auto mostly_found = found_wrong;
  for (auto& f : mostly_found) {
    if (f.followed_line_found) f.followed_line_error_m = 0.3;
  }
  EXPECT_EQ(causeOf(r, mostly_found), FailureCause::kFollowedLineLost);
  auto half_found = frames(inShare(0.45, [](FrameEvidence& f) { f.followed_line_found = false; }));
  for (auto& f : half_found) {
    if (f.followed_line_found) f.followed_line_error_m = 0.3;
  }
  EXPECT_EQ(causeOf(r, half_found), FailureCause::kWrongLine);
}

TEST(FailureCause, NoValleyInMostFramesIsNoValley) {
  const auto r = failedTrial(TrialOutcome::kStuck);
  // (Stuck with no other rule holding is progress_stalled.)
  const auto blocked = [](FrameEvidence& f) { f.status = nav::NavStatus::kNoValley; };
  EXPECT_EQ(causeOf(r, frames(inShare(0.55, blocked))), FailureCause::kNoValley);
  EXPECT_NE(causeOf(r, frames(inShare(0.45, blocked))), FailureCause::kNoValley);
}

TEST(FailureCause, HeadingBackUpTheCorridorIsTurnedBack) {
  const auto r = failedTrial(TrialOutcome::kTimeout);
  const auto heading = [](double yaw_rad) {
    return inShare(0.55, [yaw_rad](FrameEvidence& f) { f.heading_rad = yaw_rad; });
  };
  const double deg = std::numbers::pi / 180.0;
  EXPECT_EQ(causeOf(r, frames(heading(100.0 * deg))), FailureCause::kTurnedBack);
  EXPECT_EQ(causeOf(r, frames(heading(-170.0 * deg))), FailureCause::kTurnedBack);
  EXPECT_EQ(causeOf(r, frames(heading(80.0 * deg))), FailureCause::kUnknown);
  // A full turn and a bit is heading down the corridor again.
  EXPECT_EQ(causeOf(r, frames(heading(2.0 * std::numbers::pi + 0.1))), FailureCause::kUnknown);
}

TEST(FailureCause, StuckOrATimeoutThatHardlyAdvancedIsProgressStalled) {
  EXPECT_EQ(causeOf(failedTrial(TrialOutcome::kStuck), frames()), FailureCause::kProgressStalled);
  auto r = failedTrial(TrialOutcome::kTimeout);
  EXPECT_EQ(causeOf(r, frames()), FailureCause::kUnknown) << "0.75 m/s is progress";
  // 0.3 m in the last 10 s, after 7.5 m before them.
  for (auto& s : r.trajectory)
    s.x_m = std::min(s.t_s, 10.0) * 0.75 + std::max(0.0, s.t_s - 10.0) * 0.03;
  EXPECT_EQ(causeOf(r, frames()), FailureCause::kProgressStalled);
  r.outcome = TrialOutcome::kTipped;
  EXPECT_EQ(causeOf(r, frames()), FailureCause::kUnknown) << "only timeouts and stuck trials";
}

TEST(FailureCause, NoFrameInMostSlotsIsStreamStalledAndComesFirst) {
  const auto stalled = [](FrameEvidence& f) {
    f.delivered = false;
    f.status = nav::NavStatus::kNoFrame;
    f.followed_line_found = false;  // a slot without a frame keeps the last frame's fields
  };
  const auto stuck = failedTrial(TrialOutcome::kStuck);
  EXPECT_EQ(causeOf(stuck, frames(inShare(31.0 / 60.0, stalled))), FailureCause::kStreamStalled);
  // Half of the slots is not most; the rest delivered frames that found the line.
  EXPECT_EQ(causeOf(stuck, frames(inShare(0.5, stalled))), FailureCause::kProgressStalled);
  // A collision blind for most of its last second, though not of its last two.
  const auto hit = failedTrial(TrialOutcome::kCollision, kBox);
  const auto blind_at_the_end = frames([&](FrameEvidence& f, double before) {
    f.bodies.push_back({kBox, 0.04, true});
    if (before < 0.7) {
      f.bodies.clear();
      stalled(f);
    }
  });
  EXPECT_EQ(causeOf(hit, blind_at_the_end), FailureCause::kStreamStalled);
  EXPECT_EQ(causeOf(stuck, blind_at_the_end), FailureCause::kProgressStalled);
}

TEST(FailureCause, SlotsWithoutAFrameCountForNoPerceptionRule) {
  // Two slots in five without a frame (their line fields stale, found); of the frames, two in
  // three lost the line: 40 % of all slots, but most frames.
  const auto r = failedTrial(TrialOutcome::kStuck);
  const auto mixed = frames([](FrameEvidence& f, double before) {
    const int index = static_cast<int>(std::lround(before / kFrameS)) % 5;
    f.delivered = index >= 2;
    f.followed_line_found = index < 2 || index == 4;
  });
  EXPECT_EQ(causeOf(r, mixed), FailureCause::kFollowedLineLost);
}

TEST(FailureCause, TheFirstRuleThatHoldsWins) {
  // Every rule holds at first; taking them away one at a time in order reveals the next.
  auto r = failedTrial(TrialOutcome::kCollision, kBox);
  auto f = frames([](FrameEvidence& e, double before) {
    e.bodies.push_back({kBox, 0.05, false});
    if (before >= 2.0) return;
    e.perception = nav::PerceptionStatus::kNoFloor;
    e.followed_line_found = false;
    e.followed_line_error_m = 0.5;
    e.status = nav::NavStatus::kNoValley;
    e.heading_rad = std::numbers::pi;
  });
  const auto each = [&](const std::function<void(FrameEvidence&)>& edit) {
    for (auto& e : f) edit(e);
  };
  EXPECT_EQ(causeOf(r, f), FailureCause::kObstacleUnseen);
  each([](FrameEvidence& e) { e.bodies[0].in_grid = true; });
  EXPECT_EQ(causeOf(r, f), FailureCause::kFloorLost);
  each([](FrameEvidence& e) { e.perception = nav::PerceptionStatus::kOk; });
  EXPECT_EQ(causeOf(r, f), FailureCause::kCollisionSeen);
  each([](FrameEvidence& e) { e.bodies.clear(); });
  EXPECT_EQ(causeOf(r, f), FailureCause::kNoValley);
  each([](FrameEvidence& e) { e.status = nav::NavStatus::kDriving; });
  EXPECT_EQ(causeOf(r, f), FailureCause::kTurnedBack);
  each([](FrameEvidence& e) { e.heading_rad = 0.0; });
  EXPECT_EQ(causeOf(r, f), FailureCause::kFollowedLineLost);
  each([](FrameEvidence& e) { e.followed_line_found = true; });
  EXPECT_EQ(causeOf(r, f), FailureCause::kWrongLine);
  each([](FrameEvidence& e) { e.followed_line_error_m = 0.02; });
  EXPECT_EQ(causeOf(r, f), FailureCause::kObstacleOutOfView);
  r.outcome = TrialOutcome::kTimeout;
  for (auto& s : r.trajectory) s.x_m = 3.0;
  EXPECT_EQ(causeOf(r, f), FailureCause::kProgressStalled);
  r.outcome = TrialOutcome::kNumericalError;
  EXPECT_EQ(causeOf(r, f), FailureCause::kUnknown);
}

TEST(FailureCause, ASeenBodyHitWhileItHidesTheLineIsCollisionSeen) {
  // Passing a box on the reference line hides the skirting behind it: the line rules must not
  // take a collision with a body the grid held.
  const auto r = failedTrial(TrialOutcome::kCollision, kBox);
  const auto passing = frames([](FrameEvidence& f, double before) {
    f.followed_line_found = before > 1.5;
    f.bodies.push_back({kBox, before > 0.6 ? 0.1 : 0.0, true});
  });
  EXPECT_EQ(causeOf(r, passing), FailureCause::kCollisionSeen);
}

TEST(FailureCause, ATurnedBackRobotFollowsTheOtherWallButIsTurnedBack) {
  // Heading back up the corridor, the line on its right is the far wall's: 2.5 m "wrong".
  const auto r = failedTrial(TrialOutcome::kStuck);
  const auto back = frames([](FrameEvidence& f, double) {
    f.heading_rad = 3.0;
    f.followed_line_error_m = 2.5;
  });
  EXPECT_EQ(causeOf(r, back), FailureCause::kTurnedBack);
}

TEST(FailureCause, RulesAreValidated) {
  experiment::FailureCauseRules rules;
  rules.share = 1.0;
  EXPECT_THROW((void)experiment::failureCause(failedTrial(TrialOutcome::kStuck), {}, rules),
               std::invalid_argument);
  rules = {};
  rules.wrong_line_m = -0.1;
  try {
    rules.validate();
    FAIL() << "a negative distance was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wrong_line_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace corridor::sim
