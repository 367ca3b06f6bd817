#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "tools/cli_flags.h"

namespace corridor::tools {

/// What `corridor-sim video` is asked to do: one trial as an MP4.
struct VideoOptions {
  std::string scenario_file;  ///< a scenario, or a study (then `condition` and `seed` pick a trial)
  std::string condition;
  std::optional<std::uint64_t> seed;
  std::string view = "panel";  ///< panel, chase or top
  int fps = 10;
  std::string out_file;
  bool overwrite = false;
  bool progress_on_terminal = false;  ///< one progress line kept up to date, else one per 5 s
};

/// Runs the trial into the video (see sim/video/trial_video.h), reporting progress on `errors`.
/// Returns 0 when the robot traversed the corridor, 1 when the trial failed, 2 for a bad input or
/// a video that cannot be written (one line on `errors`).
int videoCommand(const VideoOptions& options, std::ostream& out, std::ostream& errors);

/// Adds `video SCENARIO|STUDY [--condition --seed --view --fps] --out FILE.mp4 [--overwrite]`.
Subcommand addVideoCommand(CLI::App& app);

}  // namespace corridor::tools
