#include "sim/experiment/controller_catalogue.h"

#include <algorithm>
#include <utility>

#include "nav/paper_controller.h"
#include "sim/experiment/first_line.h"

namespace corridor::sim::experiment {

namespace {

[[noreturn]] void refuse(const spec::ControllerSpec& spec, const std::string& problem) {
  throw ControllerSetupError((spec.where.empty() ? "controller" : spec.where) + ": " + problem);
}

}  // namespace

void ControllerCatalogue::addCpp(const std::string& name, ControllerFactory make) {
  cpp_[name] = std::move(make);
}

void ControllerCatalogue::setPython(ControllerFactory make) { python_ = std::move(make); }

bool ControllerCatalogue::needsPython(const spec::StudySpec& study) {
  return std::any_of(study.conditions.begin(), study.conditions.end(), [](const auto& c) {
    return c.scenario.controller.kind == spec::ControllerSpec::Kind::kPython;
  });
}

std::unique_ptr<nav::Controller> ControllerCatalogue::make(
    const spec::ScenarioSpec& scenario) const {
  const spec::ControllerSpec& spec = scenario.controller;
  const ControllerFactory* factory = nullptr;
  switch (spec.kind) {
    case spec::ControllerSpec::Kind::kPaper:
      return std::make_unique<nav::PaperController>(scenario.navigation);
    case spec::ControllerSpec::Kind::kPython:
      if (!python_) {
        refuse(spec,
               "this program cannot run Python controllers (corridor-sim and the Python "
               "module corridor_sim can)");
      }
      factory = &python_;
      break;
    case spec::ControllerSpec::Kind::kCpp: {
      const auto found = cpp_.find(spec.class_name);
      if (found == cpp_.end()) {
        std::string known = "paper";
        for (const auto& [name, make] : cpp_) known += ", " + name;
        refuse(spec, "no C++ controller named '" + spec.class_name +
                         "' is registered in this program (it has: " + known + ")");
      }
      factory = &found->second;
      break;
    }
  }
  try {
    std::unique_ptr<nav::Controller> controller = (*factory)(scenario);
    if (!controller) refuse(spec, "the factory of " + spec.label() + " made no controller");
    return controller;
  } catch (const ControllerSetupError&) {
    throw;
  } catch (const std::exception& e) {
    refuse(spec, spec.label() + ": " + firstLine(e.what()));
  }
}

void ControllerCatalogue::check(const spec::StudySpec& study) const {
  for (const spec::StudyCondition& condition : study.conditions) (void)make(condition.scenario);
}

}  // namespace corridor::sim::experiment
