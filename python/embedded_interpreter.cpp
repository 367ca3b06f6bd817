#include "python/embedded_interpreter.h"

#include <pybind11/embed.h>

#include "python/python_controller.h"
#include "python/python_fork_hooks.h"

namespace corridor::python {

void startEmbeddedInterpreter() {
  static const bool started = [] {
    if (Py_IsInitialized() == 0) {
      pybind11::initialize_interpreter(/*init_signal_handlers=*/false);
      (void)PyEval_SaveThread();
    }
    return true;
  }();
  (void)started;
}

sim::experiment::ControllerCatalogue embeddedCatalogue() {
  sim::experiment::ControllerCatalogue catalogue;
  catalogue.setPython([](const sim::spec::ScenarioSpec& scenario) {
    startEmbeddedInterpreter();
    return makePythonController(scenario);
  });
  return catalogue;
}

sim::experiment::ForkHooks embeddedForkHooks() {
  startEmbeddedInterpreter();
  return pythonForkHooks();
}

}  // namespace corridor::python
