#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/experiment/failure_cause_name.h"
#include "sim/experiment/trial_outcome.h"

namespace corridor::sim::experiment {

/// One sample of a trial's trajectory (ground truth, world frame), recorded at 10 Hz.
struct TrajectorySample {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

/// What one trial of a study produced: enough to replay it (its seed) and to judge it. Holds no
/// wall-clock time, so equal seeds give equal records byte for byte.
struct TrialRecord {
  std::string condition;   ///< the study condition's name ("" for a single run)
  int trial = 0;           ///< index within the condition
  std::uint64_t seed = 0;  ///< the trial seed, derived from the study seed, condition and index
  std::string world;       ///< the world's name
  /// How the trial ended (kRunning until it has).
  TrialOutcome outcome = TrialOutcome::kRunning;
  std::string collision_body;  ///< for a collision: the body touched
  /// For controller_error: the first line of what went wrong (the controller's exception, the
  /// non-finite command, the budget exceeded); empty otherwise.
  std::string controller_error;
  /// Why it failed (failureCause, from the trial's last frames); kNone for a success.
  FailureCause cause = FailureCause::kNone;
  double time_s = 0.0;  ///< when the trial ended
  double path_length_m = 0.0;
  double min_clearance_m =
      0.0;  ///< smallest distance from the footprint to any wall, skirting or box
  double rms_reference_error_m = 0.0;  ///< RMS lateral distance from the reference line
  int frames = 0;                      ///< frames the Kinect delivered
  /// Frame slots in which the Kinect delivered nothing (its firmware restarting the projector).
  int frames_stalled = 0;
  int stalls = 0;                ///< runs of stalled slots: one per restart
  double longest_stall_s = 0.0;  ///< the longest run of stalled slots, in seconds
  int frames_no_floor = 0;
  int frames_one_wall = 0;
  int frames_no_walls = 0;
  double mean_dropout_fraction = 0.0;  ///< pixels without depth, averaged over frames
  /// The fraction of frame slots (delivered or not) in which the sun reached the robot
  /// (sunReachesRobot: its footprint or the floor 2 m ahead sunlit).
  double sun_exposure = 0.0;
  std::vector<TrajectorySample> trajectory;
};

}  // namespace corridor::sim::experiment
