#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nav/controller.h"
#include "nav/depth_frame.h"
#include "nav/navigator.h"
#include "sensors/kinect_frame_stats.h"
#include "sim/experiment/failure_cause.h"
#include "sim/experiment/frame_evidence.h"
#include "sim/experiment/trial_record.h"
#include "sim/physics/pioneer.h"
#include "sim/physics/world.h"
#include "sim/spec/scenario_spec.h"

namespace corridor::sim::experiment {

/// Faults injected into a trial's loop, for robustness tests and studies of sensor failure.
struct TrialFaults {
  /// Edits each Kinect frame (its number given) before the navigator sees it.
  std::function<void(nav::DepthFrame&, std::uint64_t)> frame;
  /// Edits the odometry pose the navigator receives at simulated time t.
  std::function<void(nav::Pose2&, double)> odometry;
  /// In-band reflectance by body name, in [0, 1], replacing its material's: 0 makes an
  /// infrared-black body that the Kinect gives no depth for (with its light fault on).
  std::map<std::string, float> reflectance = {};
};

/// One closed-loop traversal: the Bullet world, the Pioneer, the simulated Kinect and the
/// navigation stack, stepped at the physics rate with a frame at the Kinect's rate, until the
/// robot's body crosses the exit line or the trial fails (collision, timeout, stuck, tipped,
/// numerical error, a controller's error). Everything random is drawn from the trial seed.
class Trial {
 public:
  /// Sets up the trial with the randomised start, boxes and sun that drawTrial(scenario,
  /// trial_seed) gives; the Kinect's noise comes from the same seed, frame by frame. The robot
  /// is driven by the paper's stack with the scenario's navigation parameters (a scenario that
  /// names another controller is refused with ControllerSetupError: use the other constructor).
  Trial(const spec::ScenarioSpec& scenario, std::uint64_t trial_seed, std::string condition = "",
        int index = 0);
  /// Same, driven by `controller` (reset here with what the robot is told; not null).
  Trial(const spec::ScenarioSpec& scenario, std::uint64_t trial_seed,
        std::unique_ptr<nav::Controller> controller, std::string condition = "", int index = 0);
  /// A trial only set up, to see what it drew (its world, start, boxes and sun) without running
  /// it, whichever controller its scenario names: its controller never commands anything.
  [[nodiscard]] static std::unique_ptr<Trial> setUpOnly(const spec::ScenarioSpec& scenario,
                                                        std::uint64_t trial_seed,
                                                        std::string condition = "", int index = 0);
  ~Trial();
  Trial(const Trial&) = delete;
  Trial& operator=(const Trial&) = delete;

  /// Injects faults from the next frame on (replacing any given before). Throws
  /// std::invalid_argument for a reflectance of a body the world does not have, or outside [0, 1].
  void setFaults(TrialFaults faults);
  /// Pushes the robot (see Pioneer::applyImpulse) before the next physics step.
  void pushRobot(const Eigen::Vector3d& linear_ns, const Eigen::Vector3d& angular_nms) {
    robot_->applyImpulse(linear_ns, angular_nms);
  }

  /// Calls `observer` at every frame slot from the next on, once the navigator has decided and
  /// before the physics moves on: the robot stands where the frame was taken (for recorders). In
  /// a slot the Kinect delivered nothing, navigation().frame_delivered is false and lastFrame()
  /// is the last frame delivered.
  void setFrameObserver(std::function<void(const Trial&)> observer) {
    frame_observer_ = std::move(observer);
  }

  /// Advances one physics step (sensing and deciding first when a frame is due); returns false
  /// once the trial has ended.
  bool step();
  /// For a driver outside the loop (Python's environment, a learner): steps the physics to the
  /// next frame slot, senses it and returns what a controller would be given there (its depth
  /// valid until the next slot); std::nullopt once the trial has ended. answer() must follow
  /// before the trial steps again; this trial's own controller is not asked.
  std::optional<nav::ControllerFrame> awaitCommand();
  /// The command for the slot awaitCommand() returned (std::nullopt: send none), then one
  /// physics step. A non-finite command ends the trial as controller_error, as a controller's
  /// would. `decided_by`: the paper's stack that chose it, if one did (its perception then
  /// feeds the record's counts and the failure cause, as in a trial it drives itself; it must
  /// live until the next answer()). Throws std::logic_error when no slot awaits one.
  void answer(std::optional<nav::VelocityCommand> command,
              const nav::Navigator* decided_by = nullptr);

  /// Steps until the end and returns the record.
  const TrialRecord& run();
  /// Steps until simulated time reaches `t_s` or the trial ends, whichever is first (for
  /// pictures of a given moment); returns false once the trial has ended.
  bool runUntil(double t_s);

  [[nodiscard]] bool finished() const { return finished_; }
  /// The record so far (final once finished()).
  [[nodiscard]] const TrialRecord& record() const { return record_; }
  /// Simulated time.
  [[nodiscard]] double time() const;
  /// The world as this trial randomised it.
  [[nodiscard]] const physics::World& world() const { return *world_; }
  [[nodiscard]] const physics::Pioneer& robot() const { return *robot_; }
  /// The last frame slot's command and status. For the paper's stack its whole output; for
  /// another controller only command, command_sent, stamp, frame_delivered and status (driving,
  /// or no_frame in a slot without a frame) hold.
  [[nodiscard]] const nav::NavigatorOutput& navigation() const {
    return stack_ != nullptr ? stack_->output() : other_output_;
  }
  /// The paper's navigation stack, for its parameters and its perception's last result (grids,
  /// lines, points) beside navigation(); null when another controller drives.
  [[nodiscard]] const nav::Navigator* navigator() const { return stack_; }
  /// What the controller was told at the start.
  [[nodiscard]] const nav::ControllerInfo& controllerInfo() const { return controller_info_; }
  /// The scenario as this trial runs it.
  [[nodiscard]] const spec::ScenarioSpec& scenario() const { return scenario_; }
  /// The wheel-odometry pose of the last frame slot (what the navigator received with a frame).
  [[nodiscard]] const nav::Pose2& lastOdometry() const { return last_odometry_; }
  /// The last depth frame the Kinect delivered.
  [[nodiscard]] const nav::DepthFrame& lastFrame() const { return frame_; }
  /// What the Kinect's faults and light did to the last frame's pixels.
  [[nodiscard]] const sensors::KinectFrameStats& lastKinectStats() const;
  /// The lighting this trial drew.
  [[nodiscard]] const sensors::Lighting& lighting() const { return lighting_; }
  /// The y of the reference line the robot should track (world frame).
  [[nodiscard]] double referenceLineY() const { return reference_y_m_; }
  /// The evidence of the frames of the last FailureCauseRules::window_s, oldest first: what the
  /// record's cause was (or will be) derived from.
  [[nodiscard]] const std::vector<FrameEvidence>& recentFrames() const { return evidence_; }

 private:
  void startController(std::uint64_t trial_seed);
  nav::ControllerFrame senseSlot();
  void senseAndDecide();
  void decideSlot(const std::optional<nav::VelocityCommand>& command, const std::string& error);
  void advancePhysics();
  [[nodiscard]] static std::string commandProblem(const nav::VelocityCommand& command);
  // The controller's command for this slot; the error's first line when it failed, else "".
  [[nodiscard]] std::string askController(const nav::ControllerFrame& input,
                                          std::optional<nav::VelocityCommand>& command);
  void countDeliveredFrame(const nav::NavigatorOutput& out);
  void countStalledSlot();
  void recordEvidence(const nav::NavigatorOutput& out);
  void updateFootprints();
  void judge();
  void finish(TrialOutcome outcome, const std::string& body = "");
  [[nodiscard]] double clearance() const;

  spec::ScenarioSpec scenario_;
  sensors::Lighting lighting_;
  std::unique_ptr<physics::World> world_;
  std::unique_ptr<physics::Pioneer> robot_;
  struct Sensing;
  std::unique_ptr<Sensing> sensing_;
  std::unique_ptr<nav::Controller> controller_;
  // The paper's stack that decided the last slot: controller_'s, or one an outside driver named.
  const nav::Navigator* stack_ = nullptr;
  nav::ControllerInfo controller_info_;
  nav::NavigatorOutput other_output_;  // navigation() for another controller
  nav::OccupancyGrid no_grid_;         // the grid another controller's evidence reads: empty
  std::string reset_error_;            // what the controller's reset() threw, if it did
  nav::DepthFrame frame_;
  TrialRecord record_;
  long steps_ = 0;
  long steps_per_frame_ = 8;
  long steps_per_sample_ = 24;
  std::uint64_t frame_index_ = 0;
  bool finished_ = false;
  bool awaiting_ = false;        // awaitCommand() sensed a slot that answer() has not decided
  bool slot_delivered_ = false;  // the Kinect delivered a frame in the slot last sensed
  double best_progress_x_m_ = 0.0;
  double last_progress_s_ = 0.0;
  double reference_y_m_ = 0.0;
  double dropout_sum_ = 0.0;
  // The floor the sun lights through the windows (fixed for the trial), and the frame slots in
  // which it reached the robot.
  std::vector<std::vector<Eigen::Vector2d>> sunlit_patches_;
  int sunlit_slots_ = 0;
  int stalled_run_ = 0;  // frame slots in a row without a frame, up to now
  double reference_error_sq_sum_ = 0.0;
  int reference_samples_ = 0;
  nav::Pose2 last_pose_;
  nav::Pose2 last_odometry_;
  TrialFaults faults_;
  std::function<void(const Trial&)> frame_observer_;
  // The last frames' evidence and the rules that turn it into the cause at the end.
  FailureCauseRules cause_rules_;
  std::vector<FrameEvidence> evidence_;
  // Every solid's footprint by body id (boxes with a mass moved to where they are now), and the
  // skirting boards along the followed wall (static: they never move).
  std::vector<SolidFootprint> footprints_;
  std::vector<SolidFootprint> followed_skirting_;
};

}  // namespace corridor::sim::experiment
