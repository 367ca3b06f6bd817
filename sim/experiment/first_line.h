#pragma once

#include <string>

namespace corridor::sim::experiment {

/// The first line of a message: what a record, a worker's answer and the CLI's one line keep of
/// an exception (a Python traceback follows its first line).
[[nodiscard]] inline std::string firstLine(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

}  // namespace corridor::sim::experiment
