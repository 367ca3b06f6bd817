// Runs the real corridor-sim binary, as a user would, for the CLI tests.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace corridor::tools::testing {

/// What one run of corridor-sim gave.
struct CliResult {
  int status = -1;     ///< exit status; -1 if it did not exit normally
  std::string output;  ///< stdout and stderr together
};

/// Runs `corridor-sim ARGUMENTS` through the shell and collects its output and exit status.
inline CliResult runCli(const std::string& arguments) {
  CliResult result;
  const std::string command = std::string(CORRIDOR_SIM_EXE) + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    result.output.append(buffer.data(), n);
  }
  const int raw = pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return result;
}

}  // namespace corridor::tools::testing
