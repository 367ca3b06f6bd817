#pragma once

#include "sim/experiment/study_processes.h"

namespace corridor::python {

/// What a process with an interpreter does around fork(): take the GIL, flush Python's output
/// (else each worker writes what was buffered once more), let Python mend its locks
/// (PyOS_BeforeFork and its after-fork halves), and flush again when a worker ends.
[[nodiscard]] sim::experiment::ForkHooks pythonForkHooks();

}  // namespace corridor::python
