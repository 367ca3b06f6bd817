#pragma once

#include "sim/experiment/controller_catalogue.h"
#include "sim/experiment/study_processes.h"

namespace corridor::python {

/// For a program that is not Python (corridor-sim, corridor-bench): starts an interpreter on the
/// first call (without its signal handlers, which stay the program's) and releases its lock, so
/// that each Python controller takes it for its own calls. Never finalised: numpy does not
/// support it. Later calls do nothing.
void startEmbeddedInterpreter();

/// A catalogue of the paper's stack and Python classes, which starts the interpreter when the
/// first Python controller is made.
[[nodiscard]] sim::experiment::ControllerCatalogue embeddedCatalogue();

/// pythonForkHooks(), with the interpreter started first.
[[nodiscard]] sim::experiment::ForkHooks embeddedForkHooks();

}  // namespace corridor::python
