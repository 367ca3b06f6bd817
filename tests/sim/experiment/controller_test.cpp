// The controller seam: the paper's stack behind it, other controllers through a catalogue, a
// bad controller's trial ending as controller_error, and studies in worker processes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <thread>

#include "nav/paper_controller.h"
#include "sim/experiment/controller_catalogue.h"
#include "sim/experiment/study.h"
#include "sim/experiment/trial.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/spec/spec_error.h"
#include "sim/spec/study_spec.h"

namespace corridor::sim {
namespace {

const std::string kScenarios = std::string(CORRIDOR_SOURCE_DIR) + "/scenarios/";

spec::ScenarioSpec shortScenario(double seconds) {
  spec::ScenarioSpec s = spec::loadScenarioSpec(kScenarios + "paper_trial.yaml");
  s.success.time_limit_s = seconds;
  return s;
}

std::string jsonOf(const std::vector<experiment::TrialRecord>& records) {
  std::string all;
  for (const auto& r : records) all += experiment::toJsonLine(r) + "\n";
  return all;
}

// Drives straight at a fixed speed, or misbehaves in the way it is told to.
class Scripted final : public nav::Controller {
 public:
  enum class Fault { kNone, kThrow, kNaN, kSlow, kDie };
  explicit Scripted(Fault fault, int fault_at = 3) : fault_(fault), fault_at_(fault_at) {}
  void reset(const nav::ControllerInfo& info) override {
    info_ = info;
    calls_ = 0;
  }
  std::optional<nav::VelocityCommand> command(const nav::ControllerFrame& frame) override {
    if (++calls_ == fault_at_) {
      switch (fault_) {
        case Fault::kThrow:
          throw nav::ControllerError("lost my map\nsecond line");
        case Fault::kNaN:
          return nav::VelocityCommand{std::numeric_limits<double>::quiet_NaN(), 0.0};
        case Fault::kSlow:
          std::this_thread::sleep_for(std::chrono::milliseconds(60));
          break;
        case Fault::kDie:
          ::_exit(3);
        case Fault::kNone:
          break;
      }
    }
    // Ground truth never crosses: only the frame, odometry and time.
    if (frame.depth != nullptr) {
      EXPECT_EQ(frame.depth->intrinsics.width, info_.intrinsics.width);
    }
    return nav::VelocityCommand{0.3, 0.0};
  }

 private:
  Fault fault_;
  int fault_at_;
  int calls_ = 0;
  nav::ControllerInfo info_;
};

TEST(Controller, ThePapersStackBehindTheSeamGivesTheRecordOfTheDefaultTrial) {
  const spec::ScenarioSpec s = shortScenario(3.0);
  experiment::Trial by_default(s, 11);
  experiment::Trial explicit_paper(s, 11, std::make_unique<nav::PaperController>(s.navigation));
  EXPECT_EQ(experiment::toJsonLine(by_default.run()), experiment::toJsonLine(explicit_paper.run()));
  ASSERT_NE(explicit_paper.navigator(), nullptr);
}

TEST(Controller, ADriverOutsideTheLoopGetsTheSameTrialSlotBySlot) {
  const spec::ScenarioSpec s = shortScenario(3.0);
  experiment::Trial inside(s, 5);
  experiment::Trial outside(s, 5, std::make_unique<Scripted>(Scripted::Fault::kThrow, 1));
  nav::PaperController paper(s.navigation);
  paper.reset(outside.controllerInfo());
  int slots = 0;
  while (const auto input = outside.awaitCommand()) {
    EXPECT_THROW(outside.step(), std::logic_error);  // a slot awaits its answer
    outside.answer(paper.command(*input), &paper.navigator());
    ++slots;
  }
  EXPECT_EQ(slots, 90);
  EXPECT_EQ(experiment::toJsonLine(outside.record()), experiment::toJsonLine(inside.run()));
  EXPECT_THROW(outside.answer(std::nullopt), std::logic_error);
}

TEST(Controller, AnotherControllerDrivesAndIsToldTheTaskButNoTruth) {
  const spec::ScenarioSpec s = shortScenario(3.0);
  experiment::Trial trial(s, 11, std::make_unique<Scripted>(Scripted::Fault::kNone));
  const experiment::TrialRecord& r = trial.run();
  EXPECT_EQ(r.outcome, experiment::TrialOutcome::kTimeout);
  EXPECT_GT(r.path_length_m, 0.5);  // it drove
  EXPECT_EQ(trial.navigator(), nullptr);
  EXPECT_EQ(r.frames_no_floor + r.frames_no_walls + r.frames_one_wall, 0);  // nothing judged
  EXPECT_DOUBLE_EQ(trial.controllerInfo().corridor_width_m,
                   s.navigation.follow_wall.corridor_width_m);
  EXPECT_EQ(trial.controllerInfo().seed, 11u);
  EXPECT_DOUBLE_EQ(trial.navigation().command.linear_mps, 0.3);
}

TEST(Controller, EachBadCommandEndsItsTrialAsControllerErrorWithItsFirstLine) {
  spec::ScenarioSpec s = shortScenario(3.0);
  s.controller.budget_s = 0.03;
  const std::vector<std::pair<Scripted::Fault, std::string>> cases = {
      {Scripted::Fault::kThrow, "lost my map"},
      {Scripted::Fault::kNaN, "the command is not finite: v = nan m/s"},
      {Scripted::Fault::kSlow, "over its budget of 0.030000 s"}};
  for (const auto& [fault, message] : cases) {
    experiment::Trial trial(s, 3, std::make_unique<Scripted>(fault));
    const experiment::TrialRecord& r = trial.run();
    EXPECT_EQ(r.outcome, experiment::TrialOutcome::kControllerError) << message;
    EXPECT_NE(r.controller_error.find(message), std::string::npos) << r.controller_error;
    EXPECT_EQ(r.controller_error.find('\n'), std::string::npos);
    EXPECT_EQ(r.frames, 3);  // ended at the third frame, the one that failed
    // The record reads back with its error, and a record without one keeps its old bytes.
    EXPECT_EQ(experiment::trialRecordFromJson(experiment::toJsonLine(r)).controller_error,
              r.controller_error);
  }
  experiment::Trial fine(s, 3, std::make_unique<Scripted>(Scripted::Fault::kNone));
  EXPECT_EQ(experiment::toJsonLine(fine.run()).find("controller_error"), std::string::npos);
}

// Refuses to start.
class RefusesToStart final : public nav::Controller {
 public:
  void reset(const nav::ControllerInfo&) override { throw std::runtime_error("no model file"); }
  std::optional<nav::VelocityCommand> command(const nav::ControllerFrame&) override {
    ADD_FAILURE() << "a controller that failed to start was asked";
    return std::nullopt;
  }
};

TEST(Controller, AResetThatThrowsEndsTheTrialAtItsFirstSlot) {
  experiment::Trial trial(shortScenario(3.0), 3, std::make_unique<RefusesToStart>());
  const experiment::TrialRecord& r = trial.run();
  EXPECT_EQ(r.outcome, experiment::TrialOutcome::kControllerError);
  EXPECT_EQ(r.controller_error, "reset(): no model file");
  EXPECT_EQ(r.frames + r.frames_stalled, 1);
}

TEST(Controller, ThePapersStackIsNotTimed) {
  // Its results must not depend on the machine: a budget no command could meet changes nothing.
  spec::ScenarioSpec s = shortScenario(2.0);
  experiment::Trial untimed(s, 4);
  s.controller.budget_s = 1e-9;
  experiment::Trial budgeted(s, 4);
  EXPECT_EQ(experiment::toJsonLine(budgeted.run()), experiment::toJsonLine(untimed.run()));
}

TEST(Controller, TheCatalogueMakesWhatAScenarioNamesOrSaysWhereItCannot) {
  spec::ScenarioSpec s = shortScenario(1.0);
  s.controller.kind = spec::ControllerSpec::Kind::kCpp;
  s.controller.class_name = "straight";
  s.controller.where = "s.yaml:9:13: controller";
  experiment::ControllerCatalogue catalogue;
  try {
    (void)catalogue.make(s);
    ADD_FAILURE() << "made an unregistered controller";
  } catch (const experiment::ControllerSetupError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:9:13: controller: no C++ controller named 'straight' is registered in this "
              "program (it has: paper)");
  }
  catalogue.addCpp("straight", [](const spec::ScenarioSpec&) -> std::unique_ptr<nav::Controller> {
    throw std::invalid_argument("speed_mps must be positive");
  });
  try {
    (void)catalogue.make(s);
    ADD_FAILURE() << "a refusing factory made a controller";
  } catch (const experiment::ControllerSetupError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:9:13: controller: cpp:straight: speed_mps must be positive");
  }
  s.controller.kind = spec::ControllerSpec::Kind::kPython;
  EXPECT_THROW((void)catalogue.make(s), experiment::ControllerSetupError);
  // The one-controller constructor takes only the paper's stack.
  EXPECT_THROW(experiment::Trial(s, 1), experiment::ControllerSetupError);
}

spec::StudySpec studyOfTwoControllers(int trials) {
  spec::StudySpec study = spec::parseStudySpec(
      "name: two\nscenario: paper_trial.yaml\ntrials: " + std::to_string(trials) +
          "\nconditions:\n"
          "  - {name: paper}\n"
          "  - {name: straight, controller: {cpp: straight, params: {speed_mps: 0.3}}, "
          "baseline: paper}\n",
      kScenarios + "two_controllers.yaml");
  for (auto& c : study.conditions) c.scenario.success.time_limit_s = 0.5;
  return study;
}

TEST(Controller, AStudySetsAControllerBesideThePapersOnThreadsOrProcessesAlike) {
  const spec::StudySpec study = studyOfTwoControllers(3);
  EXPECT_EQ(study.conditions[1].scenario.controller.params_json, "{\"speed_mps\":0.3}");
  experiment::ControllerCatalogue catalogue;
  catalogue.addCpp("straight", [](const spec::ScenarioSpec&) {
    return std::make_unique<Scripted>(Scripted::Fault::kNone);
  });
  experiment::StudyRunOptions options;
  options.controllers = &catalogue;
  const std::string one_thread = jsonOf(experiment::runStudy(study, options));
  options.threads = 2;
  EXPECT_EQ(jsonOf(experiment::runStudy(study, options)), one_thread);
  options.processes = true;
  int calls = 0;
  options.progress = [&calls](const experiment::TrialRecord&, double seconds) {
    EXPECT_GT(seconds, 0.0);
    ++calls;
  };
  EXPECT_EQ(jsonOf(experiment::runStudy(study, options)), one_thread);
  EXPECT_EQ(calls, 6);
  options.threads = 1;
  EXPECT_EQ(jsonOf(experiment::runStudy(study, options)), one_thread);
}

TEST(Controller, AWorkerProcessThatDiesIsNamedAndTheOthersFinish) {
  const spec::StudySpec study = studyOfTwoControllers(2);
  experiment::ControllerCatalogue catalogue;
  catalogue.addCpp("straight", [](const spec::ScenarioSpec&) {
    return std::make_unique<Scripted>(Scripted::Fault::kDie);
  });
  experiment::StudyRunOptions options;
  options.controllers = &catalogue;
  options.processes = true;
  options.threads = 2;
  int finished = 0;
  options.progress = [&finished](const experiment::TrialRecord&, double) { ++finished; };
  try {
    (void)experiment::runStudy(study, options);
    ADD_FAILURE() << "a dead worker went unnoticed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("of straight ended (exit status 3)"), std::string::npos)
        << e.what();
  }
  EXPECT_GE(finished, 1);  // the paper's trials that ran are reported
}

TEST(ControllerSpec, ParametersReachTheControllerAsJsonByYamlsCoreSchema) {
  const spec::StudySpec study = spec::parseStudySpec(
      "name: t\nscenario: paper_trial.yaml\ntrials: 1\nconditions:\n"
      "  - {name: a, controller: {cpp: b, params: {a: .5, b: 0x10, c: 007, d: True, e: ~, "
      "f: 'yes', g: [1, \"x\\\"y\"], h: {i: 1e3, j: -2.50}, k: text, l: 0o17}}}\n",
      kScenarios + "params.yaml");
  EXPECT_EQ(study.conditions[0].scenario.controller.params_json,
            "{\"a\":0.5,\"b\":16,\"c\":7,\"d\":true,\"e\":null,\"f\":\"yes\",\"g\":[1,"
            "\"x\\\"y\"],\"h\":{\"i\":1000,\"j\":-2.5},\"k\":\"text\",\"l\":15}");
}

TEST(ControllerSpec, EachWrongControllerKeyIsNamedWhereItWasWritten) {
  const std::string head = "name: t\nscenario: paper_trial.yaml\ntrials: 1\nconditions:\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"  - {name: a, controller: nav2}", "expected 'paper' or a mapping"},
      {"  - {name: a, controller: {python: x.txt, class: A}}", "ending in .py"},
      {"  - {name: a, controller: {python: missing.py, class: A}}", "no such file"},
      {"  - {name: a, controller: {cpp: b, python: c.py}}", "give one of"},
      {"  - {name: a, controller: {cpp: 'two words'}}", "expected a name"},
      {"  - {name: a, controller: {cpp: b, params: [1, 2]}}", "expected a mapping of parameters"},
      {"  - {name: a, controller: {cpp: b, budget_s: -1}}", "budget_s"},
      {"  - {name: a, controller: {cpp: b, colour: red}}", "unknown key"},
      {"  - {name: a, controller: {cpp: b, params: {fast: yes}}}", "write true or false"},
      {"  - {name: a, controller: {cpp: b, params: {gain: .inf}}}", "must be finite"},
      {"  - {name: a, controller: {cpp: b, params: {n: 0xFFFFFFFFFFFFFFFFFF}}}", "64 bits"}};
  for (const auto& [line, problem] : cases) {
    try {
      (void)spec::parseStudySpec(head + line + "\n", kScenarios + "bad_study.yaml");
      ADD_FAILURE() << "accepted: " << line;
    } catch (const spec::SpecError& e) {
      EXPECT_EQ(e.where().line, 5) << e.what();
      EXPECT_NE(std::string(e.what()).find(problem), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace corridor::sim
