// A controller of your own beside the paper's stack: `gap_seeker` steers towards the image
// column block with the most room and slows as the room straight ahead shrinks. It is
// registered under the name the study file gives it, and the study runs both conditions.
//   cpp_controller STUDY.yaml [TRIALS] [THREADS]
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "nav/controller.h"
#include "sim/experiment/controller_catalogue.h"
#include "sim/experiment/study.h"
#include "sim/experiment/study_folder.h"
#include "sim/spec/spec_error.h"

namespace {

using corridor::nav::ControllerFrame;
using corridor::nav::ControllerInfo;
using corridor::nav::VelocityCommand;

class GapSeeker final : public corridor::nav::Controller {
 public:
  explicit GapSeeker(double speed_mps) : speed_mps_(speed_mps) {}

  void reset(const ControllerInfo& info) override { info_ = info; }

  std::optional<VelocityCommand> command(const ControllerFrame& frame) override {
    if (frame.depth == nullptr) return std::nullopt;  // the stream hung: send nothing
    constexpr int kBlocks = 8;
    std::vector<double> room(kBlocks, 0.0);
    const auto& k = frame.depth->intrinsics;
    // The room in a block: its 10th-percentile depth over the upper half of the image.
    for (int b = 0; b < kBlocks; ++b) {
      std::vector<float> depths;
      for (int v = 0; v < k.height / 2; v += 2) {
        for (int u = b * k.width / kBlocks; u < (b + 1) * k.width / kBlocks; u += 2) {
          const float z = frame.depth->at(u, v);
          if (std::isfinite(z)) depths.push_back(z);
        }
      }
      if (depths.empty()) continue;
      const auto tenth = depths.begin() + static_cast<long>(depths.size() / 10);
      std::nth_element(depths.begin(), tenth, depths.end());
      room[static_cast<std::size_t>(b)] = *tenth;
    }
    const auto best = std::max_element(room.begin(), room.end()) - room.begin();
    const double ahead = std::min(room[kBlocks / 2 - 1], room[kBlocks / 2]);
    // Column blocks left of the centre are to the robot's left: turn towards the best one.
    const double offset = (kBlocks - 1) / 2.0 - static_cast<double>(best);
    const double w = std::clamp(0.25 * offset, -0.8, 0.8);
    const double v = std::clamp((ahead - 0.8) / 1.5, 0.0, 1.0) * speed_mps_;
    return VelocityCommand{std::min(v, info_.max_linear_mps), w};
  }

 private:
  double speed_mps_;
  ControllerInfo info_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: cpp_controller STUDY.yaml [TRIALS] [THREADS]\n";
    return 2;
  }
  namespace experiment = corridor::sim::experiment;
  corridor::sim::spec::StudySpec study;
  try {
    study = corridor::sim::spec::loadStudySpec(argv[1]);
  } catch (const corridor::sim::spec::SpecError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  if (argc > 2) study.trials = std::atoi(argv[2]);
  experiment::ControllerCatalogue controllers;
  controllers.addCpp("gap_seeker", [](const corridor::sim::spec::ScenarioSpec& scenario) {
    const auto params = nlohmann::json::parse(scenario.controller.params_json);
    return std::make_unique<GapSeeker>(params.value("speed_mps", 0.4));
  });
  experiment::StudyRunOptions options;
  options.threads = argc > 3 ? std::atoi(argv[3]) : 2;
  options.controllers = &controllers;
  try {
    controllers.check(study);
  } catch (const experiment::ControllerSetupError& e) {
    std::cerr << e.what() << '\n';
    return 2;
  }
  // The summaries report.md is made of: counts, and Fisher's p against each baseline.
  const auto summaries = experiment::summariseStudy(experiment::describeStudy(study, argv[1], 0, 1),
                                                    experiment::runStudy(study, options));
  for (const experiment::ConditionSummary& s : summaries) {
    std::cout << s.name << ": " << s.successes << "/" << s.trials << "\n";
    if (!s.baseline.empty())
      std::cout << "Fisher p against " << s.baseline << ": " << s.baseline_fisher_p << "\n";
  }
  return 0;
}
