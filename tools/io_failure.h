#pragma once

#include <ostream>
#include <string>

#include "sim/io/io_error.h"

namespace corridor::tools {

/// Writes `e` as the one line "corridor-sim: COMMAND: PATH: what failed: reason" (`command`, e.g.
/// "study", names the subcommand) and returns the exit status: kBadInput when the file is simply
/// not there (a path the user gave that names nothing), kIoFailure otherwise.
int reportIoError(const std::string& command, const sim::io::IoError& e, std::ostream& errors);

}  // namespace corridor::tools
