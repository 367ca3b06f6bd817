// Runs the real corridor-sim binary, as a user would, in a scratch folder of the test's own.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "tests/support/scratch_folder.h"

namespace corridor::testing {

inline const std::string kSource = CORRIDOR_SOURCE_DIR;
inline const std::string kExe = CORRIDOR_SIM_EXE;

/// What a command did: its exit status (-1 when it died of a signal) and what it printed.
struct CliResult {
  int status = -1;
  std::string output;  ///< stdout and stderr together
};

/// Runs `corridor-sim ARGUMENTS` through the shell and waits for it; `environment` (such as
/// "NAME=value") comes before the command.
inline CliResult runCli(const std::string& arguments, const std::string& environment = "") {
  CliResult result;
  const std::string command = environment + " " + kExe + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int raw = pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return result;
}

/// A short scenario for CLI tests: the paper corridor at night, QVGA, started at the entrance,
/// ending after `time_limit_s` of simulated time (written as YAML, e.g. "0.5").
inline std::string shortNightScenarioYaml(const std::string& time_limit_s) {
  return "name: short\nworld: " + kSource + "/worlds/paper_corridor.yaml\nrobot: " + kSource +
         "/worlds/robots/pioneer2at.yaml\nlighting: " + kSource +
         "/scenarios/lighting/night.yaml\nkinect: {resolution: qvga}\n"
         "start: {x_m: 1, y_m: -0.65}\nsuccess: {time_limit_s: " +
         time_limit_s + "}\n";
}

/// Every file of a folder with its bytes: what "unchanged byte for byte" compares.
inline std::map<std::string, std::string> folderContents(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    files[entry.path().filename().string()] = readWholeFile(entry.path());
  return files;
}

}  // namespace corridor::testing
