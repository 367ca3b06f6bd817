#include "tools/cli_controllers.h"

#include <pybind11/embed.h>

#include "python/python_controller.h"

namespace corridor::tools {

namespace {

// Starts the interpreter on first use (a run of the paper's stack never does) and hands its
// lock back, so that each Python controller takes it for its own calls. It is never finalised:
// controllers may outlive main's scope in a worker, and finalising numpy is not supported.
void startInterpreterOnce() {
  static const bool started = [] {
    if (Py_IsInitialized() == 0) {
      pybind11::initialize_interpreter(/*init_signal_handlers=*/false);
      (void)PyEval_SaveThread();
    }
    return true;
  }();
  (void)started;
}

}  // namespace

const sim::experiment::ControllerCatalogue& cliControllers() {
  static const sim::experiment::ControllerCatalogue catalogue = [] {
    sim::experiment::ControllerCatalogue c;
    c.setPython([](const sim::spec::ScenarioSpec& scenario) {
      startInterpreterOnce();
      return python::makePythonController(scenario);
    });
    return c;
  }();
  return catalogue;
}

sim::experiment::ForkHooks cliForkHooks() {
  startInterpreterOnce();
  return python::pythonForkHooks();
}

}  // namespace corridor::tools
