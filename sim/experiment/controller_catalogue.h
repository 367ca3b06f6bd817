#pragma once

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "nav/controller.h"
#include "sim/spec/scenario_spec.h"
#include "sim/spec/study_spec.h"

namespace corridor::sim::experiment {

/// A controller the program cannot make: its Python file has no such class, it refused its
/// parameters, no C++ controller of that name is registered. what() is one line starting with
/// where the scenario named it, `FILE:LINE:COL: controller: ...`.
class ControllerSetupError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Makes the controller of a scenario. Called once per trial, on the thread that runs it.
using ControllerFactory =
    std::function<std::unique_ptr<nav::Controller>(const spec::ScenarioSpec& scenario)>;

/// The controllers a program can make: always the paper's stack, plus the C++ controllers it
/// registers by name and, if it can host Python, a factory for Python classes. A study's
/// conditions name theirs; a Trial gets what make() gives.
class ControllerCatalogue {
 public:
  /// Lets scenarios name `{cpp: NAME}`; replaces an earlier factory of that name.
  void addCpp(const std::string& name, ControllerFactory make);
  /// Lets scenarios name `{python: FILE.py, class: NAME}`.
  void setPython(ControllerFactory make);
  /// True when some condition of `study` names a Python controller.
  [[nodiscard]] static bool needsPython(const spec::StudySpec& study);

  /// The scenario's controller. Throws ControllerSetupError (located at the scenario's
  /// `controller` key) when this catalogue cannot make it, or the factory refuses.
  [[nodiscard]] std::unique_ptr<nav::Controller> make(const spec::ScenarioSpec& scenario) const;
  /// Makes every condition's controller once, so that a bad file, class or parameter is
  /// refused before the first trial; throws ControllerSetupError.
  void check(const spec::StudySpec& study) const;

 private:
  std::map<std::string, ControllerFactory> cpp_;
  ControllerFactory python_;
};

}  // namespace corridor::sim::experiment
