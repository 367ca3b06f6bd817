// corridor-sim: the command-line front end. One subcommand per job, each adding its own flags;
// bad flags exit with status 2 and one line naming the flag.
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "nav/perception.h"
#include "sensors/kernel_paths.h"
#include "sim/experiment/controller_catalogue.h"
#include "sim/io/io_error.h"
#include "sim/io/write_fault.h"
#include "tools/capture_command.h"
#include "tools/cli_flags.h"
#include "tools/drive_command.h"
#include "tools/io_failure.h"
#include "tools/navigate_command.h"
#include "tools/run_command.h"
#include "tools/snapshot_command.h"
#include "tools/study_command.h"
#include "tools/validate_command.h"
#include "tools/video_command.h"

namespace tools = corridor::tools;

namespace {

// With no subcommand, the default job: the paper's Table 1 study into results/.
int runDefaultStudy(bool overwrite) {
  tools::StudyOptions defaults;
  defaults.study_file = "scenarios/table1.yaml";
  defaults.out_dir = "results";
  defaults.overwrite = overwrite;
  defaults.progress_on_terminal = tools::stderrIsTerminal();
  return tools::runStudyCommand(defaults, std::cout, std::cerr);
}

// A command's status, unless what it printed could not all be written (stdout on a full disk or
// a closed pipe): then that is its one line and exit 74, as for any other file.
int checkedStandardOutput(const std::string& command, int status) {
  // std::cout writes through C's stdout (synced with stdio): fflush retries what is still
  // buffered, so errno says why even when an earlier write of a long output already failed.
  errno = 0;
  const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || !std::cout;
  if (!failed) return status;
  const int error = errno != 0 ? errno : EIO;
  return tools::reportIoError(
      command,
      corridor::sim::io::IoError("standard output", "cannot write", error, std::strerror(error)),
      std::cerr);
}

// Runs a command so that no exception leaves main: a file the system refused is its one line and
// exit 74, anything else one line and exit 70, never an abort with a core dump.
int runGuarded(const std::string& command, const std::function<int()>& run) {
  try {
    return checkedStandardOutput(command, run());
  } catch (const corridor::sim::io::IoError& e) {
    return tools::reportIoError(command, e, std::cerr);
  } catch (const corridor::sim::experiment::ControllerSetupError& e) {
    // A controller named by the user's scenario: their input, located in their file.
    std::cerr << "corridor-sim: " << command << ": " << e.what() << '\n';
    return tools::kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "corridor-sim: " << command << ": internal error: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "corridor-sim: " << command << ": internal error\n";
  }
  return tools::kInternalError;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"corridor-sim: a closed-loop simulator of Kinect corridor navigation"};
  app.require_subcommand(0, 1);
  bool default_overwrite = false;
  app.add_flag("--overwrite", default_overwrite,
               "with no subcommand: replace the results already in results/");
  const std::vector<tools::Subcommand> subcommands = {
      tools::addValidateCommand(app), tools::addDriveCommand(app), tools::addCaptureCommand(app),
      tools::addRunCommand(app),      tools::addStudyCommand(app), tools::addSnapshotCommand(app),
      tools::addFramesCommand(app),   tools::addMergeCommand(app), tools::addNavigateCommand(app),
      tools::addVideoCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "corridor-sim: " << e.what() << '\n';
    return tools::kBadInput;
  }
  // The kernel paths are decided (and their environment variables checked) before any work, so
  // that a bad CORRIDOR_VECTOR_ISA, CORRIDOR_EMBREE_ISA or CORRIDOR_TEST_FAIL_WRITE is one line,
  // not a failed trial.
  try {
    corridor::sensors::kernelPaths();
    corridor::sim::io::checkWriteFaultVariable();
  } catch (const std::invalid_argument& e) {
    std::cerr << "corridor-sim: " << e.what() << '\n';
    return tools::kBadInput;
  }
  corridor::nav::silencePclConsole();
  if (app.get_subcommands().empty()) {
    return runGuarded("corridor-sim", [&] { return runDefaultStudy(default_overwrite); });
  }
  // The top-level flag is the default job's; a subcommand has its own.
  if (default_overwrite) {
    std::cerr << "corridor-sim: --overwrite: give it after the subcommand\n";
    return tools::kBadInput;
  }
  for (const auto& subcommand : subcommands)
    if (subcommand.flags->parsed()) return runGuarded(subcommand.flags->get_name(), subcommand.run);
  return tools::kBadInput;
}
