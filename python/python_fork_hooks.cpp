#include "python/python_fork_hooks.h"

#include <pybind11/pybind11.h>

namespace corridor::python {

namespace py = pybind11;

namespace {

// Flushes sys.stdout and sys.stderr (the GIL held); a failed flush is not the study's error.
void flushPythonOutput() {
  try {
    const py::module_ sys = py::module_::import("sys");
    for (const char* stream : {"stdout", "stderr"}) {
      if (!sys.attr(stream).is_none()) sys.attr(stream).attr("flush")();
    }
  } catch (const py::error_already_set&) {
  }
}

}  // namespace

sim::experiment::ForkHooks pythonForkHooks() {
  // One fork at a time, from one thread: the state taken before is released after.
  static PyGILState_STATE state;
  sim::experiment::ForkHooks hooks;
  hooks.before = [] {
    state = PyGILState_Ensure();
    flushPythonOutput();  // else what Python buffered so far is written once by every worker
    PyOS_BeforeFork();
  };
  hooks.after_in_parent = [] {
    PyOS_AfterFork_Parent();
    PyGILState_Release(state);
  };
  hooks.after_in_child = [] {
    PyOS_AfterFork_Child();
    PyGILState_Release(state);
  };
  hooks.child_exiting = [] {
    const py::gil_scoped_acquire gil;
    flushPythonOutput();
  };
  return hooks;
}

}  // namespace corridor::python
