#pragma once

#include <ostream>
#include <string>
#include <vector>
#include "tools/cli_flags.h"

namespace corridor::tools {

/// `corridor-sim validate FILE...`: checks every file; prints one line per bad file to `errors`.
/// Returns 0 when all are valid, 2 otherwise.
int runValidate(const std::vector<std::string>& files, std::ostream& errors);

/// Adds `validate FILE...` to `app`.
Subcommand addValidateCommand(CLI::App& app);

}  // namespace corridor::tools
