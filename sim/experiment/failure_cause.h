#pragma once

#include <string>
#include <vector>

#include "nav/navigator.h"
#include "nav/perception_status.h"
#include "sim/experiment/failure_cause_name.h"
#include "sim/experiment/trial_record.h"

namespace corridor::sim::experiment {

/// One body (a solid of the world, never the floor) as one navigator frame had it.
struct BodyEvidence {
  std::string body;            ///< its name, as TrialRecord::collision_body names it
  double view_fraction = 0.0;  ///< share of the frame's pixels whose nominal ray met it first
  bool in_grid = false;        ///< an occupied cell of the obstacle grid lay on its footprint
};

/// What one navigator frame knew, beside the ground truth at that moment: what the rules of
/// failureCause() read. The trial keeps the last FailureCauseRules::window_s of them.
struct FrameEvidence {
  double t_s = 0.0;  ///< the frame's time
  /// False for a frame slot in which the Kinect delivered nothing: only t_s, status and
  /// heading_rad hold then, and the rules below but stream_stalled and turned_back skip it.
  bool delivered = true;
  nav::PerceptionStatus perception = nav::PerceptionStatus::kOk;  ///< perception's status
  nav::NavStatus status = nav::NavStatus::kDriving;  ///< why the navigator commanded what it did
  bool followed_line_found = false;  ///< the line of the side follow-wall follows was found
  /// When found: median distance of its inlier extent from the nearest true skirting board of
  /// that side (world frame, placed by the true pose); NaN otherwise.
  double followed_line_error_m = 0.0;
  double heading_rad = 0.0;  ///< true yaw in the world frame (0: down the corridor, +x)
  /// Every body in view or in the grid this frame (a body not listed was neither).
  std::vector<BodyEvidence> bodies;
  /// False when a controller other than the paper's stack drove: perception, status, the
  /// followed line and the bodies' in_grid then say nothing, and only the rules that read the
  /// stream, the view and the progress apply.
  bool stack_seen = true;
};

/// The thresholds of the rules (see failureCause). Defaults as docs/studies.md states them.
struct FailureCauseRules {
  double contact_window_s = 1.0;     ///< obstacle rules: frames this long before a collision
  double window_s = 2.0;             ///< share rules: frames this long before the end
  double share = 0.5;                ///< a share rule holds in more than this share of those frames
  double min_view_fraction = 0.001;  ///< a body is in view on at least this share of the pixels
  double wrong_line_m = 0.15;        ///< a followed line farther than this is the wrong line
  double turned_back_rad = 1.5707963267948966;  ///< |heading| beyond this is turned back (90 deg)
  double stall_window_s = 10.0;   ///< progress_stalled: a timeout's last this many seconds
  double stall_progress_m = 0.5;  ///< in which it advanced less than this along x

  /// Throws std::invalid_argument naming the field and the bad value.
  void validate() const;
};

/// The cause of the trial `record` describes, from its outcome, collision body, end time and
/// trajectory and the `frames` before its end (in time order; frames older than the rules'
/// windows are ignored). kNone for a success or a trial still running. Rules, first match wins
/// ("most": more than `share` of the frames of the last window_s):
///  0. stream_stalled: the Kinect delivered nothing in most frame slots of the last window_s (or,
///     for a collision, of the last contact_window_s): the robot was blind;
///  1. obstacle_unseen: a collision whose body was in view in a frame of the last
///     contact_window_s and in the grid in none of them;
///  2. floor_lost: perception no_floor or empty_frame in most frames;
///  3. collision_seen: a collision whose body was in the grid in the last contact_window_s;
///  4. no_valley: navigator status no_valley in most frames;
///  5. turned_back: |heading| > turned_back_rad in most frames;
///  6. followed_line_lost: the followed line missing in most frames;
///  7. wrong_line: of the frames that found it, most had it more than wrong_line_m off;
///  8. obstacle_out_of_view: any other collision;
///  9. progress_stalled: a stuck trial, or a timeout whose x grew by less than
///     stall_progress_m over its last stall_window_s;
/// 10. unknown.
/// Frames with status bad_odometry ran no perception and count for none of rules 2, 6 and 7;
/// slots without a frame count for rule 0 and 5 only.
/// Throws std::invalid_argument for invalid rules.
[[nodiscard]] FailureCause failureCause(const TrialRecord& record,
                                        const std::vector<FrameEvidence>& frames,
                                        const FailureCauseRules& rules = {});

}  // namespace corridor::sim::experiment
