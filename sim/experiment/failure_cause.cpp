#include "sim/experiment/failure_cause.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>

#include "nav/pose2.h"

namespace corridor::sim::experiment {

std::string_view name(FailureCause cause) {
  switch (cause) {
    case FailureCause::kNone:
      return "";
    case FailureCause::kStreamStalled:
      return "stream_stalled";
    case FailureCause::kObstacleUnseen:
      return "obstacle_unseen";
    case FailureCause::kFloorLost:
      return "floor_lost";
    case FailureCause::kFollowedLineLost:
      return "followed_line_lost";
    case FailureCause::kWrongLine:
      return "wrong_line";
    case FailureCause::kNoValley:
      return "no_valley";
    case FailureCause::kTurnedBack:
      return "turned_back";
    case FailureCause::kCollisionSeen:
      return "collision_seen";
    case FailureCause::kObstacleOutOfView:
      return "obstacle_out_of_view";
    case FailureCause::kProgressStalled:
      return "progress_stalled";
    case FailureCause::kUnknown:
      return "unknown";
  }
  // Only a value cast from outside the enumerators gets here; name it rather than crash.
  return "invalid";
}

std::optional<FailureCause> parseFailureCause(std::string_view text) {
  if (text.empty()) return FailureCause::kNone;
  // The inverse of name() by search, so that the names are written once.
  for (const FailureCause cause : kFailureCauses) {
    if (name(cause) == text) return cause;
  }
  return std::nullopt;
}

bool FailureCauseLess::operator()(FailureCause a, FailureCause b) const {
  // The enumerators are declared in precedence order, kNone first (the tests hold them to it).
  return static_cast<int>(a) < static_cast<int>(b);
}

void FailureCauseRules::validate() const {
  const auto check = [](bool ok, const char* field, double value, const char* rule) {
    if (!ok) {
      throw std::invalid_argument(std::string("FailureCauseRules.") + field + " must be " + rule +
                                  ", got " + std::to_string(value));
    }
  };
  check(std::isfinite(contact_window_s) && contact_window_s > 0.0, "contact_window_s",
        contact_window_s, "finite and > 0");
  check(std::isfinite(window_s) && window_s > 0.0, "window_s", window_s, "finite and > 0");
  check(share >= 0.0 && share < 1.0, "share", share, "in [0, 1)");
  check(min_view_fraction > 0.0 && min_view_fraction <= 1.0, "min_view_fraction", min_view_fraction,
        "in (0, 1]");
  check(std::isfinite(wrong_line_m) && wrong_line_m > 0.0, "wrong_line_m", wrong_line_m,
        "finite and > 0");
  check(turned_back_rad > 0.0 && turned_back_rad < std::numbers::pi, "turned_back_rad",
        turned_back_rad, "in (0, pi)");
  check(std::isfinite(stall_window_s) && stall_window_s > 0.0, "stall_window_s", stall_window_s,
        "finite and > 0");
  check(std::isfinite(stall_progress_m), "stall_progress_m", stall_progress_m, "finite");
}

namespace {

using Frames = std::span<const FrameEvidence>;

// The frames of the `window_s` before `end_s` (the window's start excluded): frames are in time
// order, so they are a tail of the list.
Frames lastFrames(const std::vector<FrameEvidence>& frames, double end_s, double window_s) {
  std::size_t begin = frames.size();
  while (begin > 0 && frames[begin - 1].t_s > end_s - window_s) --begin;
  std::size_t end = frames.size();
  // A frame stamped after the end cannot have led to it (half a microsecond of clock slack).
  while (end > begin && frames[end - 1].t_s > end_s + 5e-7) --end;
  return Frames(frames).subspan(begin, end - begin);
}

// Without trustworthy odometry the navigator runs no perception (bad_odometry), and without a
// frame there is nothing to perceive: such slots say nothing about the floor or the lines.
bool perceived(const FrameEvidence& f) {
  return f.delivered && f.status != nav::NavStatus::kBadOdometry;
}

bool delivered(const FrameEvidence& f) { return f.delivered; }

// True when more than `share` of the frames that `counted` admits satisfy `holds`; false when it
// admits none.
template <class Counted, class Holds>
bool moreThanShare(Frames frames, double share, Counted counted, Holds holds) {
  int total = 0;
  int holding = 0;
  for (const FrameEvidence& f : frames) {
    if (!counted(f)) continue;
    ++total;
    if (holds(f)) ++holding;
  }
  return total > 0 && holding > share * total;
}

// Rule 0: no frame in most slots of the window (of the contact window too, for a collision): the
// robot drove blind on its last command, or stood halted, whatever it had seen before.
bool streamStalled(const std::vector<FrameEvidence>& frames, const TrialRecord& record,
                   bool collision, const FailureCauseRules& rules) {
  const auto any = [](const FrameEvidence&) { return true; };
  const auto stalled = [](const FrameEvidence& f) { return !f.delivered; };
  const auto share = [&](double window_s) {
    return moreThanShare(lastFrames(frames, record.time_s, window_s), rules.share, any, stalled);
  };
  return share(rules.window_s) || (collision && share(rules.contact_window_s));
}

// How the body a collision hit stood in the frames before the contact.
struct ContactEvidence {
  bool in_view = false;  // in view in at least one frame
  bool in_grid = false;  // in the grid in at least one frame
};

ContactEvidence contactEvidence(Frames frames, const std::string& body,
                                const FailureCauseRules& rules) {
  ContactEvidence e;
  for (const FrameEvidence& f : frames) {
    for (const BodyEvidence& b : f.bodies) {
      if (b.body != body) continue;
      e.in_view = e.in_view || b.view_fraction >= rules.min_view_fraction;
      e.in_grid = e.in_grid || b.in_grid;
    }
  }
  return e;
}

// A stuck trial made no progress by definition; a timeout is judged by the x it gained over its
// trajectory's last stall_window_s (the 10 Hz trajectory reaches further back than the frames).
bool progressStalled(const TrialRecord& record, const FailureCauseRules& rules) {
  if (record.outcome == TrialOutcome::kStuck) return true;
  if (record.outcome != TrialOutcome::kTimeout || record.trajectory.empty()) return false;
  const auto& samples = record.trajectory;
  const double start_s = record.time_s - rules.stall_window_s;
  std::size_t first = samples.size() - 1;
  while (first > 0 && samples[first - 1].t_s >= start_s) --first;
  return samples.back().x_m - samples[first].x_m < rules.stall_progress_m;
}

// Rule 2: no floor in most of the window's frames that ran perception.
bool floorLost(Frames window, const FailureCauseRules& rules) {
  return moreThanShare(window, rules.share, perceived, [](const FrameEvidence& f) {
    return f.perception == nav::PerceptionStatus::kNoFloor ||
           f.perception == nav::PerceptionStatus::kEmptyFrame;
  });
}

// Rule 5: the true heading pointed back up the corridor in most of the window's frames.
bool turnedBack(Frames window, const FailureCauseRules& rules) {
  const auto any = [](const FrameEvidence&) { return true; };
  return moreThanShare(window, rules.share, any, [&](const FrameEvidence& f) {
    return std::abs(nav::wrapAngle(f.heading_rad)) > rules.turned_back_rad;
  });
}

// Rules 4-7 of failureCause over the window's frames, in their order; kNone when none holds.
// What the robot did (ND blocked, heading back) before what it saw: a robot that has turned
// back follows the other wall, whose line is then "wrong" as a consequence.
FailureCause navigationCause(Frames window, const FailureCauseRules& rules) {
  const double share = rules.share;
  if (moreThanShare(window, share, delivered,
                    [](const FrameEvidence& f) { return f.status == nav::NavStatus::kNoValley; })) {
    return FailureCause::kNoValley;
  }
  if (turnedBack(window, rules)) return FailureCause::kTurnedBack;
  if (moreThanShare(window, share, perceived,
                    [](const FrameEvidence& f) { return !f.followed_line_found; })) {
    return FailureCause::kFollowedLineLost;
  }
  const auto found = [](const FrameEvidence& f) { return perceived(f) && f.followed_line_found; };
  if (moreThanShare(window, share, found, [&](const FrameEvidence& f) {
        return f.followed_line_error_m > rules.wrong_line_m;
      })) {
    return FailureCause::kWrongLine;
  }
  return FailureCause::kNone;
}

}  // namespace

FailureCause failureCause(const TrialRecord& record, const std::vector<FrameEvidence>& frames,
                          const FailureCauseRules& rules) {
  rules.validate();
  // A controller's error is its own cause, written in the record's controller_error.
  if (record.outcome == TrialOutcome::kSuccess || record.outcome == TrialOutcome::kRunning ||
      record.outcome == TrialOutcome::kControllerError) {
    return FailureCause::kNone;
  }
  const bool collision =
      record.outcome == TrialOutcome::kCollision && !record.collision_body.empty();
  if (streamStalled(frames, record, collision, rules)) return FailureCause::kStreamStalled;
  const ContactEvidence contact =
      collision ? contactEvidence(lastFrames(frames, record.time_s, rules.contact_window_s),
                                  record.collision_body, rules)
                : ContactEvidence{};
  const bool stack_seen = std::all_of(frames.begin(), frames.end(),
                                      [](const FrameEvidence& f) { return f.stack_seen; });
  // Without the paper's stack nothing tells what the controller mapped or perceived.
  if (!stack_seen) {
    if (turnedBack(lastFrames(frames, record.time_s, rules.window_s), rules)) {
      return FailureCause::kTurnedBack;
    }
    if (collision && !contact.in_view) return FailureCause::kObstacleOutOfView;
    if (progressStalled(record, rules)) return FailureCause::kProgressStalled;
    return FailureCause::kUnknown;
  }
  if (collision && contact.in_view && !contact.in_grid) return FailureCause::kObstacleUnseen;
  const Frames window = lastFrames(frames, record.time_s, rules.window_s);
  if (floorLost(window, rules)) return FailureCause::kFloorLost;
  // A body the grid held and the robot hit anyway: whatever the lines did while it passed the
  // body (which hides the skirting behind it), the control failed to keep off a mapped obstacle.
  if (collision && contact.in_grid) return FailureCause::kCollisionSeen;
  const FailureCause navigation = navigationCause(window, rules);
  if (navigation != FailureCause::kNone) return navigation;
  if (collision) return FailureCause::kObstacleOutOfView;
  if (progressStalled(record, rules)) return FailureCause::kProgressStalled;
  return FailureCause::kUnknown;
}

}  // namespace corridor::sim::experiment
