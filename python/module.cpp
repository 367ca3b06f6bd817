// The Python module corridor_sim._core: scenarios and studies, a trial stepped from Python, the
// paper's stack as a Python controller, and trials and studies driven by Python controllers.
// corridor_sim/__init__.py wraps it (records as dicts and DataFrames, the environment).
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nav/paper_controller.h"
#include "python/python_controller.h"
#include "python/python_fork_hooks.h"
#include "sim/experiment/controller_catalogue.h"
#include "sim/experiment/study.h"
#include "sim/experiment/trial.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/spec/spec_error.h"
#include "sim/spec/study_spec.h"

namespace corridor::python {
namespace {

namespace py = pybind11;
using sim::experiment::ControllerCatalogue;
using sim::experiment::Trial;
using sim::spec::ScenarioSpec;
using sim::spec::StudySpec;

// The catalogue of this process: the paper's stack and Python classes named by file.
ControllerCatalogue moduleCatalogue() {
  ControllerCatalogue catalogue;
  catalogue.setPython(makePythonController);
  return catalogue;
}

// A trial stepped from Python: reset() gives the first observation, step() the next.
class SteppedTrial {
 public:
  SteppedTrial(ScenarioSpec scenario, std::uint64_t seed, std::string condition, int index)
      : scenario_(std::move(scenario)),
        seed_(seed),
        condition_(std::move(condition)),
        index_(index) {}

  py::object reset(std::optional<std::uint64_t> seed) {
    if (seed) seed_ = *seed;
    trial_ = Trial::setUpOnly(scenario_, seed_, condition_, index_);
    return next();
  }

  py::object step(std::optional<std::pair<double, double>> command, py::object decided_by) {
    Trial& t = trial();
    std::optional<nav::VelocityCommand> sent;
    if (command) sent = nav::VelocityCommand{command->first, command->second};
    const nav::Navigator* stack = nullptr;
    if (!decided_by.is_none()) stack = &decided_by.cast<const nav::PaperController&>().navigator();
    t.answer(sent, stack);
    return next();
  }

  Trial& trial() const {
    if (!trial_) throw std::logic_error("call reset() first");
    return *trial_;
  }

 private:
  py::object next() {
    const auto input = trial_->awaitCommand();
    return input ? frameObject(*input) : py::none();
  }

  ScenarioSpec scenario_;
  std::uint64_t seed_;
  std::string condition_;
  int index_;
  std::unique_ptr<Trial> trial_;
};

std::string runTrialJson(const ScenarioSpec& scenario, std::uint64_t seed, py::object controller,
                         const std::string& condition, int index) {
  std::unique_ptr<nav::Controller> made =
      controller.is_none() ? moduleCatalogue().make(scenario) : pythonController(controller);
  const py::gil_scoped_release unlocked;
  Trial trial(scenario, seed, std::move(made), condition, index);
  return sim::experiment::toJsonLine(trial.run());
}

// Conditions named in `controllers` are driven by the objects their factories make.
std::vector<std::string> runStudyJson(const StudySpec& study, int threads, int shard, int shards,
                                      const std::map<std::string, py::object>& controllers,
                                      const py::object& progress) {
  ControllerCatalogue catalogue = moduleCatalogue();
  StudySpec run = study;
  for (const auto& [name, factory] : controllers) {
    const bool known = std::any_of(study.conditions.begin(), study.conditions.end(),
                                   [&](const auto& c) { return c.name == name; });
    if (!known) throw py::key_error("controllers: the study has no condition '" + name + "'");
  }
  for (auto& condition : run.conditions) {
    const auto found = controllers.find(condition.name);
    if (found == controllers.end()) continue;
    const std::string name = "python_object_" + condition.name;
    condition.scenario.controller.kind = sim::spec::ControllerSpec::Kind::kCpp;
    condition.scenario.controller.class_name = name;
    const py::object factory = found->second;
    catalogue.addCpp(name, [factory](const ScenarioSpec&) -> std::unique_ptr<nav::Controller> {
      const py::gil_scoped_acquire gil;
      return pythonController(factory());
    });
  }
  catalogue.check(run);
  sim::experiment::StudyRunOptions options;
  options.threads = threads;
  options.shard = shard;
  options.shards = shards;
  options.controllers = &catalogue;
  options.processes = threads > 1;
  options.fork_hooks = pythonForkHooks();
  if (!progress.is_none()) {
    options.progress = [progress](const sim::experiment::TrialRecord& r, double seconds) {
      const py::gil_scoped_acquire gil;
      progress(sim::experiment::toJsonLine(r), seconds);
    };
  }
  std::vector<sim::experiment::TrialRecord> records;
  {
    const py::gil_scoped_release unlocked;
    records = sim::experiment::runStudy(run, options);
  }
  std::vector<std::string> lines;
  for (const auto& r : records) lines.push_back(sim::experiment::toJsonLine(r));
  return lines;
}

void bindSpecs(py::module_& m) {
  py::class_<ScenarioSpec>(m, "Scenario", "A scenario file, loaded and checked.")
      .def_readonly("name", &ScenarioSpec::name)
      .def_readonly("seed", &ScenarioSpec::seed)
      .def_readonly("source_file", &ScenarioSpec::source_file)
      .def_property_readonly("controller",
                             [](const ScenarioSpec& s) { return s.controller.label(); })
      .def_property_readonly("time_limit_s",
                             [](const ScenarioSpec& s) { return s.success.time_limit_s; })
      .def_property_readonly("exit_x_m", [](const ScenarioSpec& s) { return s.world.exit_x_m; });
  py::class_<StudySpec>(m, "Study", "A study file, loaded and checked.")
      .def_readonly("name", &StudySpec::name)
      .def_readonly("trials", &StudySpec::trials)
      .def_readonly("seed", &StudySpec::seed)
      .def_property_readonly("conditions",
                             [](const StudySpec& s) {
                               std::vector<std::string> names;
                               for (const auto& c : s.conditions) names.push_back(c.name);
                               return names;
                             })
      .def(
          "scenario",
          [](const StudySpec& s, const std::string& condition, int index) {
            for (const auto& c : s.conditions) {
              if (c.name == condition) return sim::experiment::trialScenario(s, c, index);
            }
            throw py::key_error("the study has no condition '" + condition + "'");
          },
          py::arg("condition"), py::arg("index") = 0,
          "The scenario trial `index` of `condition` runs (its world chosen from the study's).")
      .def(
          "trial_seed",
          [](const StudySpec& s, const std::string& condition, int index) {
            return sim::experiment::trialSeed(s.seed, condition, index);
          },
          py::arg("condition"), py::arg("index") = 0);
  m.def("load_scenario", &sim::spec::loadScenarioSpec, py::arg("path"),
        "Reads and checks a scenario file; raises ValueError with FILE:LINE:COL.");
  m.def("load_study", &sim::spec::loadStudySpec, py::arg("path"),
        "Reads and checks a study file; raises ValueError with FILE:LINE:COL.");
}

void bindTrials(py::module_& m) {
  py::class_<SteppedTrial>(m, "Trial", "One trial stepped from Python, one frame slot a step.")
      .def(py::init<ScenarioSpec, std::uint64_t, std::string, int>(), py::arg("scenario"),
           py::arg("seed"), py::arg("condition") = "", py::arg("index") = 0)
      .def("reset", &SteppedTrial::reset, py::arg("seed") = py::none(),
           "Sets the trial up afresh (with `seed`, if given) and returns the first frame.")
      .def("step", &SteppedTrial::step, py::arg("command"), py::arg("decided_by") = py::none(),
           "Sends (v, w) (None: nothing) for the last frame and returns the next, or None once "
           "the trial has ended. decided_by: the PaperController that chose it, if one did.")
      .def_property_readonly("finished", [](const SteppedTrial& t) { return t.trial().finished(); })
      .def_property_readonly("time_s", [](const SteppedTrial& t) { return t.trial().time(); })
      .def_property_readonly(
          "info", [](const SteppedTrial& t) { return infoObject(t.trial().controllerInfo()); })
      .def_property_readonly(
          "record_json",
          [](const SteppedTrial& t) { return sim::experiment::toJsonLine(t.trial().record()); })
      .def_property_readonly(
          "true_pose",
          [](const SteppedTrial& t) {
            const nav::Pose2 p = t.trial().robot().groundTruthPose();
            return py::make_tuple(p.x_m, p.y_m, p.yaw_rad);
          },
          "Ground truth (x_m, y_m, yaw_rad), for rewards and plots: never a controller's input.");
  py::class_<nav::PaperController>(m, "PaperController",
                                   "The paper's navigation stack as a Python controller.")
      .def(py::init([](const ScenarioSpec& s) {
             return std::make_unique<nav::PaperController>(s.navigation);
           }),
           py::arg("scenario"))
      .def("reset",
           [](nav::PaperController& c, const py::object& info) { c.reset(infoFromObject(info)); })
      .def("command", [](nav::PaperController& c, const py::object& frame) -> py::object {
        nav::ControllerFrame input;
        const py::tuple odometry = frame.attr("odometry");
        input.odometry = {odometry[0].cast<double>(), odometry[1].cast<double>(),
                          odometry[2].cast<double>()};
        input.time_s = frame.attr("time_s").cast<double>();
        nav::DepthFrame depth;
        if (!frame.attr("depth").is_none()) {
          depth = depthFrameFromObject(frame, c.info().intrinsics);
          input.depth = &depth;
        }
        const auto command = c.command(input);
        if (!command) return py::none();
        return py::make_tuple(command->linear_mps, command->angular_radps);
      });
  m.def("run_trial_json", &runTrialJson, py::arg("scenario"), py::arg("seed"),
        py::arg("controller") = py::none(), py::arg("condition") = "", py::arg("index") = 0);
  m.def("run_study_json", &runStudyJson, py::arg("study"), py::arg("threads") = 1,
        py::arg("shard") = 0, py::arg("shards") = 1,
        py::arg("controllers") = std::map<std::string, py::object>{},
        py::arg("progress") = py::none());
}

}  // namespace
}  // namespace corridor::python

PYBIND11_MODULE(_core, m) {
  using namespace corridor;
  using namespace corridor::python;
  m.doc() = "corridor-sim's simulator: the C++ core of the corridor_sim package.";
  py::register_exception<sim::spec::SpecError>(m, "SpecError", PyExc_ValueError);
  py::register_exception<sim::experiment::ControllerSetupError>(m, "ControllerSetupError",
                                                                PyExc_ValueError);
  py::register_exception<nav::ControllerError>(m, "ControllerError", PyExc_RuntimeError);
  bindSpecs(m);
  bindTrials(m);
}
