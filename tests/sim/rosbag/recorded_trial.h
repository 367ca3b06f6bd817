// A short trial recorded into a bag, with what the trial itself saw and decided at each frame,
// for the bag tests to compare the bag with.
#pragma once

#include <unistd.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "nav/navigator.h"
#include "sim/experiment/trial.h"
#include "sim/rosbag/trial_bag.h"
#include "sim/spec/scenario_spec.h"

namespace corridor::sim::rosbag::testing {

/// A scratch folder of this test process, created empty.
inline std::string scratchFolder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("corridor_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

struct RecordedTrial {
  struct Frame {
    double stamp_s = 0.0;
    nav::DepthFrame depth;
    nav::Pose2 odometry;
    Eigen::Isometry3d ground_truth = Eigen::Isometry3d::Identity();
    nav::VelocityCommand command;
    std::string status;     ///< the navigator's status
    std::string situation;  ///< the ND situation
  };
  spec::ScenarioSpec scenario;
  std::string dir;  ///< the scratch folder, removed when the process ends
  std::string bag;
  std::vector<Frame> frames;
  std::optional<nav::OccupancyGrid> last_grid;  ///< the obstacle grid of the last frame

  RecordedTrial() = default;
  RecordedTrial(const RecordedTrial&) = delete;
  RecordedTrial& operator=(const RecordedTrial&) = delete;
  ~RecordedTrial() {
    if (!dir.empty()) std::filesystem::remove_all(dir);
  }
};

/// The paper trial's first `seconds` at QVGA, recorded into `name`.bag in a scratch folder.
inline RecordedTrial& recordTrial(RecordedTrial& r, const std::string& name,
                                  const TrialBagOptions& options, double seconds = 3.0) {
  r.scenario =
      spec::loadScenarioSpec(std::string(CORRIDOR_SOURCE_DIR) + "/scenarios/paper_trial.yaml");
  r.scenario.kinect.resolution = sensors::KinectResolution::kQvga;
  r.scenario.success.time_limit_s = seconds;
  r.dir = scratchFolder(name);
  r.bag = r.dir + "/" + name + ".bag";
  experiment::Trial trial(r.scenario, 1);
  TrialBagRecorder recorder(r.bag, options);
  trial.setFrameObserver([&](const experiment::Trial& t) {
    recorder.addFrame(t);
    const nav::NavigatorOutput& out = t.navigation();
    r.frames.push_back({t.lastFrame().stamp_s, t.lastFrame(), t.lastOdometry(),
                        t.robot().baseTransform(), out.command, std::string(nav::name(out.status)),
                        std::string(out.situationName())});
    r.last_grid = t.navigator()->perception().result().obstacle_grid;
  });
  trial.run();
  recorder.finish();
  return r;
}

}  // namespace corridor::sim::rosbag::testing
