#include "tools/io_failure.h"

#include "tools/cli_flags.h"

namespace corridor::tools {

int reportIoError(const std::string& command, const sim::io::IoError& e, std::ostream& errors) {
  errors << "corridor-sim: " << command << ": " << e.what() << '\n';
  return e.missing() ? kBadInput : kIoFailure;
}

}  // namespace corridor::tools
