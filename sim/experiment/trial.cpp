#include "sim/experiment/trial.h"

#include "sim/geometry/footprint_geometry.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "nav/paper_controller.h"
#include "sensors/kinect.h"
#include "sim/casting/kinect_environment.h"
#include "sim/casting/raster_ray_caster.h"
#include "sim/casting/sun_patches.h"
#include "sim/experiment/controller_catalogue.h"
#include "sim/experiment/first_line.h"
#include "sim/experiment/sun_exposure.h"
#include "sim/experiment/trial_draws.h"
#include "sim/physics/solid_mesh.h"

namespace corridor::sim::experiment {

namespace {

constexpr double kTrajectoryPeriodS = 0.1;

}  // namespace

struct Trial::Sensing {
  Sensing(const physics::World& world, const sensors::KinectParams& params,
          const nav::CameraMount& mount, std::uint64_t seed, const sensors::Lighting& lighting)
      : caster(world), kinect(params, mount, seed) {
    kinect.setEnvironment(casting::makeKinectEnvironment(world, lighting));
    // Which body each pixel saw: the failure cause asks whether the body hit was in view.
    kinect.recordGroundTruth(true);
  }
  casting::RasterRayCaster caster;
  sensors::Kinect kinect;
};

Trial::Trial(const spec::ScenarioSpec& scenario, std::uint64_t trial_seed, std::string condition,
             int index)
    : Trial(scenario, trial_seed, ControllerCatalogue().make(scenario), std::move(condition),
            index) {}

Trial::Trial(const spec::ScenarioSpec& scenario, std::uint64_t trial_seed,
             std::unique_ptr<nav::Controller> controller, std::string condition, int index)
    : scenario_(scenario), lighting_(scenario.lighting), controller_(std::move(controller)) {
  if (!controller_) throw std::invalid_argument("Trial: the controller is null");
  // Everything random about the set-up is drawn in one place; here it is only applied.
  const TrialDraws draws = drawTrial(scenario_, trial_seed);
  spec::WorldSpec world_spec = scenario_.world;
  for (std::size_t i = 0; i < world_spec.boxes.size(); ++i) {
    world_spec.boxes[i].x_m = draws.boxes[i].x_m;
    world_spec.boxes[i].y_m = draws.boxes[i].y_m;
  }
  const nav::Pose2& start = draws.start;
  lighting_ = trialLighting(scenario_, draws);

  physics::PhysicsParams physics;
  physics.dt_s = scenario_.physics_dt_s;
  world_ = std::make_unique<physics::World>(world_spec, physics);
  robot_ = std::make_unique<physics::Pioneer>(*world_, scenario_.robot, start);
  sensing_ = std::make_unique<Sensing>(*world_, scenario_.kinect, scenario_.robot.kinect,
                                       trial_seed, lighting_);
  sunlit_patches_ = casting::sunlitFloorPatches(world_spec, lighting_);
  startController(trial_seed);

  steps_per_frame_ = std::max(1L, std::lround(1.0 / (scenario_.kinect.rate_hz * physics.dt_s)));
  steps_per_sample_ = std::max(1L, std::lround(kTrajectoryPeriodS / physics.dt_s));
  const auto& fw = scenario_.navigation.follow_wall;
  const double offset = fw.target_distance_m + fw.robot_half_width_m;
  const double half_width = 0.5 * world_spec.corridor.width_m;
  reference_y_m_ = fw.side == nav::WallSide::kRight ? -half_width + offset : half_width - offset;
  // The followed wall's skirting boards: the truth a detected line is judged against.
  updateFootprints();
  for (std::size_t id = 0; id < footprints_.size(); ++id) {
    const bool right = footprints_[id].centre_m.y() < 0.0;
    if (world_->solids()[id].kind == physics::SolidKind::kSkirting &&
        right == (fw.side == nav::WallSide::kRight)) {
      followed_skirting_.push_back(footprints_[id]);
    }
  }

  record_.condition = std::move(condition);
  record_.trial = index;
  record_.seed = trial_seed;
  record_.world = world_spec.name;
  record_.min_clearance_m = std::numeric_limits<double>::infinity();
  best_progress_x_m_ = start.x_m;
  last_pose_ = robot_->groundTruthPose();
  record_.trajectory.push_back({0.0, last_pose_.x_m, last_pose_.y_m, last_pose_.yaw_rad});
}

namespace {

// The controller of a trial that is only looked at, never stepped.
class SendsNothing final : public nav::Controller {
 public:
  void reset(const nav::ControllerInfo&) override {}
  std::optional<nav::VelocityCommand> command(const nav::ControllerFrame&) override {
    return std::nullopt;
  }
};

}  // namespace

std::unique_ptr<Trial> Trial::setUpOnly(const spec::ScenarioSpec& scenario,
                                        std::uint64_t trial_seed, std::string condition,
                                        int index) {
  return std::make_unique<Trial>(scenario, trial_seed, std::make_unique<SendsNothing>(),
                                 std::move(condition), index);
}

Trial::~Trial() = default;

void Trial::startController(std::uint64_t trial_seed) {
  nav::ControllerInfo& info = controller_info_;
  info.intrinsics = sensing_->kinect.intrinsics();
  info.nominal_mount = scenario_.robot.kinect;
  info.frame_rate_hz = scenario_.kinect.rate_hz;
  info.corridor_width_m = scenario_.navigation.follow_wall.corridor_width_m;
  info.follow_side = scenario_.navigation.follow_wall.side;
  info.max_linear_mps = scenario_.robot.limits.max_speed_mps;
  info.max_angular_radps = scenario_.robot.limits.max_turn_rate_radps;
  info.seed = trial_seed;
  try {
    controller_->reset(info);
  } catch (const nav::ControllerAbort&) {
    throw;
  } catch (const std::exception& e) {
    // Recorded at the first slot, so that the record says what happened when.
    reset_error_ = "reset(): " + firstLine(e.what());
  }
  // After reset(): the paper's controller builds its stack afresh there.
  const auto* paper = dynamic_cast<const nav::PaperController*>(controller_.get());
  stack_ = paper != nullptr ? &paper->navigator() : nullptr;
}

double Trial::time() const { return world_->time(); }

const sensors::KinectFrameStats& Trial::lastKinectStats() const {
  return sensing_->kinect.lastStats();
}

void Trial::setFaults(TrialFaults faults) {
  sensors::KinectEnvironment environment = casting::makeKinectEnvironment(*world_, lighting_);
  for (const auto& [body, value] : faults.reflectance) {
    const int id = world_->findBody(body);
    if (id < 0 || static_cast<std::size_t>(id) >= environment.reflectance.size()) {
      throw std::invalid_argument("TrialFaults.reflectance: the world has no solid named '" + body +
                                  "'");
    }
    if (!(value >= 0.0f && value <= 1.0f)) {
      throw std::invalid_argument("TrialFaults.reflectance: " + body + " must be in [0, 1], got " +
                                  std::to_string(value));
    }
    environment.reflectance[static_cast<std::size_t>(id)] = value;
  }
  // Always set, so that faults without reflectances restore the materials'.
  sensing_->kinect.setEnvironment(environment);
  faults_ = std::move(faults);
}

nav::ControllerFrame Trial::senseSlot() {
  const std::uint64_t slot = frame_index_++;
  const bool delivered =
      sensing_->kinect.stream(sensing_->caster, robot_->baseTransform(), slot, time(), frame_);
  if (delivered && faults_.frame) faults_.frame(frame_, slot);
  nav::Pose2 odometry = robot_->odometry().pose();
  if (faults_.odometry) faults_.odometry(odometry, time());
  last_odometry_ = odometry;
  slot_delivered_ = delivered;
  return {delivered ? &frame_ : nullptr, odometry, time()};
}

void Trial::senseAndDecide() {
  const nav::ControllerFrame input = senseSlot();
  std::optional<nav::VelocityCommand> command;
  const std::string error = reset_error_.empty() ? askController(input, command) : reset_error_;
  decideSlot(command, error);
}

std::optional<nav::ControllerFrame> Trial::awaitCommand() {
  if (awaiting_) throw std::logic_error("Trial::awaitCommand: the last slot has no answer yet");
  while (!finished_ && steps_ % steps_per_frame_ != 0) advancePhysics();
  if (finished_) return std::nullopt;
  awaiting_ = true;
  return senseSlot();
}

void Trial::answer(std::optional<nav::VelocityCommand> command, const nav::Navigator* decided_by) {
  if (!awaiting_) throw std::logic_error("Trial::answer: no slot awaits a command");
  awaiting_ = false;
  stack_ = decided_by;
  decideSlot(command, command ? commandProblem(*command) : "");
  if (!finished_) advancePhysics();
}

void Trial::decideSlot(const std::optional<nav::VelocityCommand>& command,
                       const std::string& error) {
  const bool delivered = slot_delivered_;
  if (!error.empty()) {
    // The slot it failed in counts, as every slot before it did.
    if (delivered) {
      countDeliveredFrame(navigation());
    } else {
      countStalledSlot();
    }
    record_.controller_error = error;
    finish(TrialOutcome::kControllerError);
    return;
  }
  if (command) robot_->command(*command);
  if (stack_ == nullptr) {
    other_output_.command = command.value_or(other_output_.command);
    other_output_.command_sent = command.has_value();
    other_output_.status = delivered ? nav::NavStatus::kDriving : nav::NavStatus::kNoFrame;
    other_output_.stamp_s = time();
    other_output_.frame_delivered = delivered;
  }
  const nav::NavigatorOutput& out = navigation();
  if (sunReachesRobot(sunlit_patches_, robot_->groundTruthPose(), scenario_.robot.footprint)) {
    ++sunlit_slots_;
  }
  if (delivered) {
    countDeliveredFrame(out);
  } else {
    countStalledSlot();
  }
  record_.sun_exposure =
      static_cast<double>(sunlit_slots_) / (record_.frames + record_.frames_stalled);
  record_.min_clearance_m = std::min(record_.min_clearance_m, clearance());
  recordEvidence(out);
  if (frame_observer_) frame_observer_(*this);
}

std::string Trial::commandProblem(const nav::VelocityCommand& command) {
  if (std::isfinite(command.linear_mps) && std::isfinite(command.angular_radps)) return "";
  return "the command is not finite: v = " + std::to_string(command.linear_mps) +
         " m/s, w = " + std::to_string(command.angular_radps) + " rad/s";
}

std::string Trial::askController(const nav::ControllerFrame& input,
                                 std::optional<nav::VelocityCommand>& command) {
  std::string error;
  const auto start = std::chrono::steady_clock::now();
  try {
    command = controller_->command(input);
  } catch (const nav::ControllerAbort&) {
    throw;
  } catch (const std::exception& e) {
    error = firstLine(e.what());
    if (error.empty()) error = "the controller threw an exception without a message";
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double budget_s = scenario_.controller.budget_s;
  if (error.empty() && command) error = commandProblem(*command);
  // The paper's stack is not timed: its results must not depend on the machine.
  if (error.empty() && stack_ == nullptr && budget_s > 0.0 && seconds > budget_s) {
    error = "a command took " + std::to_string(seconds) + " s, over its budget of " +
            std::to_string(budget_s) + " s";
  }
  return error;
}

void Trial::countStalledSlot() {
  ++record_.frames_stalled;
  if (stalled_run_ == 0) ++record_.stalls;
  ++stalled_run_;
  record_.longest_stall_s =
      std::max(record_.longest_stall_s, stalled_run_ / scenario_.kinect.rate_hz);
}

void Trial::countDeliveredFrame(const nav::NavigatorOutput& out) {
  stalled_run_ = 0;
  ++record_.frames;
  dropout_sum_ += sensing_->kinect.lastStats().dropoutFraction();
  // What perception made of the frame is known only of the paper's stack.
  if (stack_ == nullptr) return;
  switch (out.perception_status) {
    case nav::PerceptionStatus::kNoFloor:
    case nav::PerceptionStatus::kEmptyFrame:
      ++record_.frames_no_floor;
      break;
    case nav::PerceptionStatus::kOneWall:
      ++record_.frames_one_wall;
      break;
    case nav::PerceptionStatus::kNoWalls:
      ++record_.frames_no_walls;
      break;
    case nav::PerceptionStatus::kOk:
      break;
  }
}

void Trial::recordEvidence(const nav::NavigatorOutput& out) {
  const nav::Pose2 pose = robot_->groundTruthPose();
  const nav::SkirtingLine& followed =
      scenario_.navigation.follow_wall.side == nav::WallSide::kRight ? out.right : out.left;
  const nav::OccupancyGrid& grid =
      stack_ != nullptr ? stack_->perception().result().obstacle_grid : no_grid_;
  FrameEvidence e;
  e.t_s = time();
  e.delivered = out.frame_delivered;
  e.perception = out.perception_status;
  e.status = out.status;
  e.followed_line_found = followed.found;
  e.followed_line_error_m = skirtingLineError(followed, pose, followed_skirting_);
  e.heading_rad = pose.yaw_rad;
  e.stack_seen = stack_ != nullptr;
  updateFootprints();
  // One cell of margin: a cell's centre lies up to half its diagonal from the point that marked
  // it, and the Kinect's noise adds a centimetre or two. A slot without a frame saw nothing.
  if (e.delivered) {
    e.bodies = bodyEvidence(sensing_->kinect.lastSurfaceIds(), grid, pose, footprints_,
                            grid.params().cell_m);
  }
  evidence_.push_back(std::move(e));
  // Keep only the frames the rules read.
  const double keep_s = std::max(cause_rules_.window_s, cause_rules_.contact_window_s);
  const auto first_kept = std::find_if(evidence_.begin(), evidence_.end(),
                                       [&](const auto& f) { return f.t_s > time() - keep_s; });
  evidence_.erase(evidence_.begin(), first_kept);
}

void Trial::updateFootprints() {
  const auto& solids = world_->solids();
  const bool first = footprints_.empty();
  if (first) footprints_.resize(solids.size());
  for (std::size_t id = 0; id < solids.size(); ++id) {
    // Static solids stay where they were built; only boxes with a mass can be pushed.
    if (!first && solids[id].mass_kg <= 0.0) continue;
    const Eigen::Isometry3d pose = world_->bodyPose(static_cast<int>(id));
    SolidFootprint& f = footprints_[id];
    if (first) {
      f.name = world_->bodyName(static_cast<int>(id));
      f.half_m = solids[id].half_extents_m.head<2>();
      f.floor = solids[id].kind == physics::SolidKind::kFloor;
    }
    f.centre_m = pose.translation().head<2>();
    f.yaw_rad = std::atan2(pose.linear()(1, 0), pose.linear()(0, 0));
  }
}

double Trial::clearance() const {
  const nav::Pose2 pose = robot_->groundTruthPose();
  const auto& f = scenario_.robot.footprint;
  const Eigen::Vector2d center =
      Eigen::Vector2d(pose.x_m, pose.y_m) +
      Eigen::Rotation2Dd(pose.yaw_rad) * Eigen::Vector2d(0.5 * (f.front_m - f.rear_m), 0.0);
  const geometry::Polygon robot =
      geometry::rectangle(center, pose.yaw_rad, 0.5 * (f.front_m + f.rear_m), 0.5 * f.width_m);
  double nearest = std::numeric_limits<double>::infinity();
  const auto& solids = world_->solids();
  for (std::size_t id = 0; id < solids.size(); ++id) {
    const physics::Solid& s = solids[id];
    if (s.kind == physics::SolidKind::kFloor) continue;
    const Eigen::Isometry3d pose3 = world_->bodyPose(static_cast<int>(id));
    const double yaw = std::atan2(pose3.linear()(1, 0), pose3.linear()(0, 0));
    const geometry::Polygon solid = geometry::rectangle(pose3.translation().head<2>(), yaw,
                                                        s.half_extents_m.x(), s.half_extents_m.y());
    nearest = std::min(nearest, geometry::polygonDistance(robot, solid));
  }
  return nearest;
}

void Trial::finish(TrialOutcome outcome, const std::string& body) {
  finished_ = true;
  record_.outcome = outcome;
  record_.collision_body = body;
  record_.time_s = time();
  record_.mean_dropout_fraction = record_.frames > 0 ? dropout_sum_ / record_.frames : 0.0;
  record_.rms_reference_error_m =
      reference_samples_ > 0 ? std::sqrt(reference_error_sq_sum_ / reference_samples_) : 0.0;
  if (!std::isfinite(record_.min_clearance_m)) record_.min_clearance_m = 0.0;
  const nav::Pose2 pose = robot_->groundTruthPose();
  if (record_.trajectory.empty() || record_.trajectory.back().t_s != time()) {
    record_.trajectory.push_back({time(), pose.x_m, pose.y_m, pose.yaw_rad});
  }
  // Last: the rules read the end time and the whole trajectory.
  record_.cause = failureCause(record_, evidence_, cause_rules_);
}

void Trial::judge() {
  const nav::Pose2 pose = robot_->groundTruthPose();
  const nav::Pose2& odometry = robot_->odometry().pose();
  // Numbers first: nothing else can be judged on NaN.
  if (!std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) || !std::isfinite(pose.yaw_rad) ||
      !std::isfinite(odometry.x_m) || !std::isfinite(odometry.y_m) ||
      !std::isfinite(odometry.yaw_rad)) {
    finish(TrialOutcome::kNumericalError);
    return;
  }
  record_.path_length_m += std::hypot(pose.x_m - last_pose_.x_m, pose.y_m - last_pose_.y_m);
  last_pose_ = pose;
  if (robot_->touchingObstacle()) {
    std::string body;
    for (auto it = robot_->contacts().rbegin(); it != robot_->contacts().rend(); ++it) {
      if (it->other_body != "floor" && it->end_s >= time() - 1e-9) {
        body = it->other_body;
        break;
      }
    }
    finish(TrialOutcome::kCollision, body);
    return;
  }
  if (robot_->uprightness() < scenario_.success.tipped_uprightness) {
    finish(TrialOutcome::kTipped);
    return;
  }
  // Success: every corner of the footprint past the exit line.
  const auto& f = scenario_.robot.footprint;
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  double rearmost = std::numeric_limits<double>::infinity();
  for (const double along : {f.front_m, -f.rear_m}) {
    for (const double across : {0.5 * f.width_m, -0.5 * f.width_m}) {
      rearmost = std::min(rearmost, pose.x_m + c * along - s * across);
    }
  }
  if (rearmost > world_->spec().exit_x_m) {
    finish(TrialOutcome::kSuccess);
    return;
  }
  if (pose.x_m > best_progress_x_m_ + scenario_.success.stuck_progress_m) {
    best_progress_x_m_ = pose.x_m;
    last_progress_s_ = time();
  }
  if (time() - last_progress_s_ > scenario_.success.stuck_time_s) {
    finish(TrialOutcome::kStuck);
    return;
  }
  // Half a step of slack: the clock is a sum of steps and lands a hair short of round times.
  if (time() >= scenario_.success.time_limit_s - 0.5 * world_->physics().dt_s)
    finish(TrialOutcome::kTimeout);
}

bool Trial::step() {
  if (finished_) return false;
  if (awaiting_) throw std::logic_error("Trial::step: a slot awaits its answer()");
  // 1. Sense and decide, at the Kinect's rate.
  if (steps_ % steps_per_frame_ == 0) {
    senseAndDecide();
    if (finished_) return false;  // the controller failed
  }
  advancePhysics();
  return !finished_;
}

void Trial::advancePhysics() {
  // 2. Act: the firmware's profile drives the wheel motors through one physics step.
  robot_->beforePhysicsStep();
  world_->step();
  robot_->afterPhysicsStep();
  ++steps_;
  // 3. Judge the new state.
  judge();
  // 4. Record, at 10 Hz.
  if (!finished_ && steps_ % steps_per_sample_ == 0) {
    const nav::Pose2 pose = robot_->groundTruthPose();
    record_.trajectory.push_back({time(), pose.x_m, pose.y_m, pose.yaw_rad});
    const double error = pose.y_m - reference_y_m_;
    reference_error_sq_sum_ += error * error;
    ++reference_samples_;
  }
}

const TrialRecord& Trial::run() {
  while (step()) {
  }
  return record_;
}

bool Trial::runUntil(double t_s) {
  // Half a step of slack: time() accumulates dt, and a picture "at 5 s" means that step.
  const double half_step = 0.5 * world_->physics().dt_s;
  while (!finished_ && time() + half_step < t_s) step();
  return !finished_;
}

}  // namespace corridor::sim::experiment
