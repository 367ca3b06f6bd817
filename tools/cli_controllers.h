#pragma once

#include "sim/experiment/controller_catalogue.h"
#include "sim/experiment/study_processes.h"

namespace corridor::tools {

/// The controllers corridor-sim's commands can make: the paper's stack, and Python classes
/// (`controller: {python: FILE.py, class: NAME}`) run by an interpreter embedded on first use.
/// A ControllerSetupError from it ends a command with exit status 2 (see main).
[[nodiscard]] const sim::experiment::ControllerCatalogue& cliControllers();

/// What a study of Python controllers does around each fork of a worker process.
[[nodiscard]] sim::experiment::ForkHooks cliForkHooks();

}  // namespace corridor::tools
