#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include "tools/cli_flags.h"

namespace corridor::tools {

/// What `corridor-sim snapshot` is asked to do: one picture of a trial at a moment.
struct SnapshotOptions {
  std::string scenario_file;          ///< a scenario, or a study (then `condition` and `seed`)
  std::string condition;              ///< for a study file: the condition of the trial
  std::optional<std::uint64_t> seed;  ///< default: the scenario's
  std::string view = "top";           ///< top | chase
  std::optional<double> at_s;         ///< default: the end of the trial
  std::string out_file;               ///< a .png path
};

/// Runs the scenario's trial up to --at (or to its end) and writes the top view (world,
/// trajectory so far, robot) or the chase view (behind and above the robot) as PNG. Returns 0,
/// or 2 for a bad input (one line on `errors` naming the flag; nothing written).
int runSnapshotCommand(const SnapshotOptions& options, std::ostream& out, std::ostream& errors);

/// What `corridor-sim frames` is asked to do: the navigator's view of one frame.
struct FramesOptions {
  std::string scenario_file;          ///< a scenario, or a study (then `condition` and `seed`)
  std::string condition;              ///< for a study file: the condition of the trial
  std::optional<std::uint64_t> seed;  ///< default: the scenario's
  double at_s = 0.0;                  ///< the last frame at or before this time
  std::string out_dir;
  bool overwrite = false;  ///< replace the results already in out_dir (else refused)
};

/// Runs the trial to --at and writes, for the last frame the navigator processed by then:
/// depth.png (16-bit, millimetres), cloud.pcd (camera frame), panel.png (Fig. 8-like) and
/// nav.json (the navigator's debug record). Returns 0, 2 for a bad input or 74 (kIoFailure) when
/// a file cannot be written.
int runFramesCommand(const FramesOptions& options, std::ostream& out, std::ostream& errors);

/// Checks a --out picture path: ends in ".png" and is not a folder; creates its parent folder.
/// Returns 0, or after one line naming --out the exit status (kBadInput, or kIoFailure when the
/// folder cannot be made).
[[nodiscard]] int preparePngPath(const std::string& path, std::ostream& errors);

/// Adds `snapshot SCENARIO --out FILE [--condition --seed --view --at]` to `app`.
Subcommand addSnapshotCommand(CLI::App& app);

/// Adds `frames SCENARIO --at T --out DIR [--condition --seed --overwrite]` to `app`.
Subcommand addFramesCommand(CLI::App& app);

}  // namespace corridor::tools
