#pragma once

#include <string>

namespace corridor::sim::spec {

/// Which controller drives a scenario's robot (the `controller` key of a scenario or a study
/// condition). The paper's stack is the default; the others are made by whichever program runs
/// the trial (corridor-sim knows the paper's and Python classes; a C++ program adds its own).
struct ControllerSpec {
  enum class Kind {
    kPaper,   ///< `controller: paper`: the navigation stack of the paper, set by `navigation`
    kPython,  ///< `controller: {python: FILE.py, class: NAME, params: {...}}`
    kCpp,     ///< `controller: {cpp: NAME, params: {...}}`: one the running program registered
  };
  Kind kind = Kind::kPaper;
  /// For kPython: the file's absolute path (as the scenario named it, relative to the scenario).
  std::string python_file;
  /// For kPython: the class in that file; for kCpp: the registered name.
  std::string class_name;
  /// The `params` mapping as a JSON object (numbers, strings, booleans, lists, mappings).
  std::string params_json = "{}";
  /// Wall-clock seconds a single command() may take before the trial ends as controller_error
  /// (0: no limit). A budget, not a simulated time: it catches a controller that hangs.
  double budget_s = 10.0;
  /// Where the `controller` key was written, `FILE:LINE:COL: key.path`, for errors found when
  /// the controller is made (a missing class, parameters it refuses); empty for the default.
  std::string where;

  /// "paper", "python:FILE.py:NAME" (the file's name only) or "cpp:NAME".
  [[nodiscard]] std::string label() const;
};

}  // namespace corridor::sim::spec
