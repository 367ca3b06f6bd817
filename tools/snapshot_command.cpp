#include "tools/snapshot_command.h"
#include "tools/cli_controllers.h"

#include <CLI/CLI.hpp>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "sim/experiment/trial.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/io/atomic_file.h"
#include "sim/io/depth_export.h"
#include "sim/io/io_error.h"
#include "sim/io/navigator_record_json.h"
#include "sim/render/gl_canvas.h"
#include "sim/render/trial_views.h"
#include "sim/spec/scenario_spec.h"
#include "tools/cli_flags.h"
#include "tools/frame_stats_text.h"
#include "tools/io_failure.h"
#include "tools/output_folder.h"
#include "tools/trial_selection.h"

namespace corridor::tools {

namespace {

bool checkTime(const std::string& command, double at_s, std::ostream& errors) {
  if (!std::isfinite(at_s) || at_s < 0.0) {
    errors << "corridor-sim: " << command << ": --at: must be a finite time >= 0 s, got " << at_s
           << '\n';
    return false;
  }
  return true;
}

void reportEarlyEnd(const sim::experiment::Trial& trial, double at_s, std::ostream& out) {
  if (trial.finished() && trial.time() + 1e-9 < at_s) {
    out << "the trial ended (" << trial.record().outcome << ") at " << std::fixed
        << std::setprecision(2) << trial.time() << " s, before --at " << at_s
        << " s: pictured its end\n";
  }
}

}  // namespace

int preparePngPath(const std::string& path, std::ostream& errors) {
  const std::filesystem::path p(path);
  std::string extension = p.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".png" || p.filename() == ".png") {
    errors << "corridor-sim: --out: expected a file name ending in .png, got '" << path << "'\n";
    return kBadInput;
  }
  if (std::filesystem::is_directory(p)) {
    errors << "corridor-sim: --out: '" << path << "' is a folder\n";
    return kBadInput;
  }
  const std::filesystem::path parent = p.parent_path();
  return parent.empty() ? 0 : createOutputFolder(parent.string(), errors);
}

int runSnapshotCommand(const SnapshotOptions& options, std::ostream& out, std::ostream& errors) {
  if (options.view != "top" && options.view != "chase") {
    errors << "corridor-sim: snapshot: --view: expected top or chase, got '" << options.view
           << "'\n";
    return 2;
  }
  if (options.at_s && !checkTime("snapshot", *options.at_s, errors)) return 2;
  const auto selection =
      selectTrial("snapshot", options.scenario_file, options.condition, options.seed, errors);
  if (!selection) return 2;
  auto controller = cliControllers().make(selection->scenario);
  const int prepared = preparePngPath(options.out_file, errors);
  if (prepared != 0) return prepared;

  sim::experiment::Trial trial(selection->scenario, selection->seed, std::move(controller),
                               selection->condition, selection->index);
  if (options.at_s) {
    trial.runUntil(*options.at_s);
    reportEarlyEnd(trial, *options.at_s, out);
  } else {
    trial.run();
  }
  try {
    sim::render::GlCanvas canvas;
    const sim::render::RgbImage image = options.view == "top"
                                            ? sim::render::trialTopView(canvas, trial)
                                            : sim::render::trialChaseView(canvas, trial);
    image.writePng(options.out_file);
  } catch (const sim::io::IoError& e) {
    return reportIoError("snapshot", e, errors);
  } catch (const std::runtime_error& e) {
    errors << "corridor-sim: snapshot: " << e.what() << '\n';
    return 2;
  }
  out << "wrote the " << options.view << " view at " << std::fixed << std::setprecision(2)
      << trial.time() << " s to " << options.out_file << '\n';
  return 0;
}

int runFramesCommand(const FramesOptions& options, std::ostream& out, std::ostream& errors) {
  if (!checkTime("frames", options.at_s, errors)) return 2;
  const auto selection =
      selectTrial("frames", options.scenario_file, options.condition, options.seed, errors);
  if (!selection) return 2;
  auto controller = cliControllers().make(selection->scenario);
  const int made = prepareResultFolder(options.out_dir, options.overwrite, errors);
  if (made != 0) return made;

  sim::experiment::Trial trial(selection->scenario, selection->seed, std::move(controller),
                               selection->condition, selection->index);
  trial.runUntil(options.at_s);
  // The first frame is taken by the first step: "--at 0" means that one.
  if (trial.lastFrame().depth_m.empty()) trial.step();
  reportEarlyEnd(trial, options.at_s, out);
  const std::filesystem::path dir(options.out_dir);
  try {
    // The picture first: if OSMesa fails, nothing of this frame is written.
    sim::render::GlCanvas canvas;
    const sim::render::RgbImage panel = sim::render::trialFramePanel(canvas, trial);
    sim::io::writeDepthPng(trial.lastFrame(), (dir / "depth.png").string());
    sim::io::writeCloudPcd(trial.lastFrame(), (dir / "cloud.pcd").string());
    panel.writePng((dir / "panel.png").string());
    sim::io::writeFileAtomically(
        (dir / "nav.json").string(),
        sim::io::navigatorRecordJson(trial.navigation(),
                                     sim::render::navigatorOrNone(trial).perception().result()));
    sim::io::writeFileAtomically((dir / "stats.txt").string(), trialFrameStatsText(trial));
  } catch (const sim::io::IoError& e) {
    return reportIoError("frames", e, errors);
  } catch (const std::runtime_error& e) {
    errors << "corridor-sim: frames: " << e.what() << '\n';
    return 2;
  }
  if (!trial.navigation().frame_delivered) {
    out << "no frame at " << std::fixed << std::setprecision(3) << trial.navigation().stamp_s
        << " s (the Kinect was restarting its projector): pictured the last one\n";
  }
  out << "frame at " << std::fixed << std::setprecision(3) << trial.lastFrame().stamp_s
      << " s: wrote depth.png, cloud.pcd, panel.png, nav.json and stats.txt in " << options.out_dir
      << '\n';
  return 0;
}

Subcommand addSnapshotCommand(CLI::App& app) {
  struct Flags {
    SnapshotOptions options;
    TrialChoice choice;
    double at_s = 0.0;
    CLI::Option* at_given = nullptr;
  };
  auto flags = std::make_shared<Flags>();
  SnapshotOptions& o = flags->options;
  auto* command = app.add_subcommand(
      "snapshot", "Run a trial to a moment and draw it: top view or chase view, as PNG");
  addTrialChoiceFlags(*command, o.scenario_file, o.condition, flags->choice, "picture");
  command->add_option("--view", o.view, "top or chase")->capture_default_str();
  flags->at_given =
      command->add_option("--at", flags->at_s, "simulated time, s (default: the trial's end)");
  command->add_option("--out", o.out_file, "PNG file to write")->required();
  return {command, [flags] {
            if (*flags->choice.seed_given) flags->options.seed = flags->choice.seed;
            if (*flags->at_given) flags->options.at_s = flags->at_s;
            return runSnapshotCommand(flags->options, std::cout, std::cerr);
          }};
}

Subcommand addFramesCommand(CLI::App& app) {
  struct Flags {
    FramesOptions options;
    TrialChoice choice;
  };
  auto flags = std::make_shared<Flags>();
  FramesOptions& o = flags->options;
  auto* command = app.add_subcommand(
      "frames",
      "Run a trial to a moment; write that frame's depth.png, cloud.pcd, panel.png, nav.json, "
      "stats.txt");
  addTrialChoiceFlags(*command, o.scenario_file, o.condition, flags->choice, "look into");
  command->add_option("--at", o.at_s, "simulated time, s: the last frame by then")->required();
  command->add_option("--out", o.out_dir, "output folder")->required();
  addOverwriteFlag(*command, o.overwrite);
  return {command, [flags] {
            if (*flags->choice.seed_given) flags->options.seed = flags->choice.seed;
            return runFramesCommand(flags->options, std::cout, std::cerr);
          }};
}

}  // namespace corridor::tools
