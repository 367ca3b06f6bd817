#include "tools/video_command.h"
#include "tools/cli_controllers.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "sim/experiment/trial.h"
#include "sim/video/trial_video.h"
#include "tools/io_failure.h"
#include "tools/output_folder.h"
#include "tools/trial_selection.h"

namespace corridor::tools {

namespace {

// A progress line: kept up to date on a terminal, else one line every 5 simulated seconds and
// one at the end.
std::function<void(double, double, bool)> progressLine(bool terminal, std::ostream& errors) {
  auto next_line_s = std::make_shared<double>(0.0);
  return [terminal, next_line_s, &errors](double t_s, double limit_s, bool ended) {
    if (!terminal && !ended && t_s < *next_line_s) return;
    *next_line_s = t_s + 5.0;
    errors << (terminal ? "\r" : "") << "video: " << std::fixed << std::setprecision(1) << t_s
           << " s of at most " << limit_s << " s simulated" << (terminal && !ended ? "" : "\n")
           << std::flush;
  };
}

}  // namespace

int videoCommand(const VideoOptions& o, std::ostream& out, std::ostream& errors) {
  sim::video::VideoView view{};
  if (!sim::video::parseVideoView(o.view, view)) {
    errors << "corridor-sim: --view: " << o.view << " not in {panel, chase, top}\n";
    return kBadInput;
  }
  if (!outputFileWritable("video: --out", o.out_file, o.overwrite, errors)) return kBadInput;
  const auto selection = selectTrial("video", o.scenario_file, o.condition, o.seed, errors);
  if (!selection) return kBadInput;
  sim::experiment::Trial trial(selection->scenario, selection->seed,
                               cliControllers().make(selection->scenario), selection->condition,
                               selection->index);
  try {
    const auto& r = sim::video::runTrialIntoVideo(
        trial, o.out_file, {view, o.fps, progressLine(o.progress_on_terminal, errors)});
    out << "wrote " << o.out_file << ": " << r.outcome << " at " << std::fixed
        << std::setprecision(2) << r.time_s << " s, " << o.view << " view at " << o.fps << " fps\n";
    return r.outcome == sim::experiment::TrialOutcome::kSuccess ? 0 : 1;
  } catch (const sim::io::IoError& e) {
    // A video that failed on the way is gone, but the trial ran to its end: its outcome first.
    if (trial.finished()) {
      const auto& r = trial.record();
      out << "no video: " << r.outcome << " at " << std::fixed << std::setprecision(2) << r.time_s
          << " s\n";
    }
    return reportIoError("video", e, errors);
  } catch (const std::runtime_error& e) {
    errors << "corridor-sim: video: " << e.what() << '\n';
    return kBadInput;
  }
}

Subcommand addVideoCommand(CLI::App& app) {
  struct Flags {
    VideoOptions options;
    TrialChoice choice;
  };
  auto flags = std::make_shared<Flags>();
  VideoOptions& o = flags->options;
  auto* command = app.add_subcommand("video", "Run one trial into an MP4 video (FFmpeg)");
  addTrialChoiceFlags(*command, o.scenario_file, o.condition, flags->choice, "film");
  command->add_option("--view", o.view, "panel (frame panel beside the chase view), chase or top")
      ->check(CLI::IsMember({"panel", "chase", "top"}))
      ->capture_default_str();
  command->add_option("--fps", o.fps, "frames per simulated second")
      ->check(CLI::Range(1, 120))
      ->capture_default_str();
  command->add_option("--out", o.out_file, "MP4 file to write")->required();
  addOverwriteFlag(*command, o.overwrite);
  return {command, [flags] {
            if (*flags->choice.seed_given) flags->options.seed = flags->choice.seed;
            flags->options.progress_on_terminal = stderrIsTerminal();
            return videoCommand(flags->options, std::cout, std::cerr);
          }};
}

}  // namespace corridor::tools
