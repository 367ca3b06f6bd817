#include "tools/run_command.h"
#include "tools/cli_controllers.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "sim/experiment/build_identity_json.h"
#include "sim/experiment/trial.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/io/atomic_file.h"
#include "sim/io/io_error.h"
#include "sim/render/gl_canvas.h"
#include "sim/render/trial_views.h"
#include "sim/rosbag/trial_bag.h"
#include "sim/spec/scenario_spec.h"
#include "tools/cli_flags.h"
#include "tools/io_failure.h"
#include "tools/output_folder.h"
#include "tools/trial_selection.h"

namespace corridor::tools {

namespace {

void printSummary(std::ostream& out, const sim::spec::ScenarioSpec& scenario,
                  const sim::experiment::TrialRecord& r) {
  out << std::fixed << std::setprecision(3);
  out << scenario.name << " (seed " << r.seed << ", " << scenario.lighting_name
      << "): " << r.outcome;
  if (!r.collision_body.empty()) out << " with " << r.collision_body;
  out << " at " << r.time_s << " s";
  if (r.cause != sim::experiment::FailureCause::kNone) out << ", cause " << name(r.cause);
  out << '\n';
  out << "path " << r.path_length_m << " m, minimum clearance " << r.min_clearance_m
      << " m, RMS from the reference line " << r.rms_reference_error_m << " m\n";
  out << r.frames << " frames: " << r.frames_no_floor << " without floor, " << r.frames_one_wall
      << " with one wall, " << r.frames_no_walls << " without walls; mean dropout "
      << r.mean_dropout_fraction << '\n';
}

// Writes trial.json, trajectory.csv, top.png (and chase.png for a failure) into --out; returns 0,
// or kBadInput when OSMesa cannot draw. Throws io::IoError when a file cannot be written.
int writeTrialFiles(const RunOptions& options, const sim::experiment::Trial& trial,
                    std::ostream& out, std::ostream& errors) {
  const sim::experiment::TrialRecord& r = trial.record();
  const std::filesystem::path dir(options.out_dir);
  // The trial's own facts, as trials.jsonl has them, and what computed them.
  auto trial_json = nlohmann::ordered_json::parse(sim::experiment::toJsonLine(r));
  trial_json["build"] = sim::experiment::buildIdentityJson();
  sim::io::writeFileAtomically((dir / "trial.json").string(), trial_json.dump() + "\n");
  std::ostringstream csv;
  csv << std::setprecision(9) << "t_s,x_m,y_m,yaw_rad\n";
  for (const auto& s : r.trajectory) {
    csv << s.t_s << ',' << s.x_m << ',' << s.y_m << ',' << s.yaw_rad << '\n';
  }
  sim::io::writeFileAtomically((dir / "trajectory.csv").string(), csv.str());
  // The trial stands at its end: for a failure, the chase view shows the moment it failed.
  const bool failed = r.outcome != sim::experiment::TrialOutcome::kSuccess;
  try {
    sim::render::GlCanvas canvas;
    sim::render::trialTopView(canvas, trial).writePng((dir / "top.png").string());
    if (failed) sim::render::trialChaseView(canvas, trial).writePng((dir / "chase.png").string());
  } catch (const sim::io::IoError&) {
    throw;
  } catch (const std::runtime_error& e) {
    errors << "corridor-sim: run: cannot draw the pictures: " << e.what() << '\n';
    return kBadInput;
  }
  if (!options.json) {
    out << "wrote trial.json, trajectory.csv, top.png" << (failed ? ", chase.png" : "") << " in "
        << options.out_dir << '\n';
  }
  return 0;
}

}  // namespace

int runTrialCommand(const RunOptions& options, std::ostream& out, std::ostream& errors) {
  const auto selection =
      selectTrial("run", options.scenario_file, options.condition, options.seed, errors);
  if (!selection) return 2;
  const sim::spec::ScenarioSpec& scenario = selection->scenario;
  // The bag's file first: a refused flag must not have cleared the --out folder.
  if (!options.bag_file.empty() &&
      !outputFileWritable("run: --bag", options.bag_file, options.overwrite, errors))
    return kBadInput;
  // Made before any folder is: a controller the program cannot make leaves nothing behind.
  auto controller = cliControllers().make(scenario);
  if (!options.out_dir.empty()) {
    const int made = prepareResultFolder(options.out_dir, options.overwrite, errors);
    if (made != 0) return made;
  }
  sim::experiment::Trial trial(scenario, selection->seed, std::move(controller),
                               selection->condition, selection->index);
  // A bag the disk refuses stops recording, not the trial: its outcome is still reported.
  std::optional<sim::io::IoError> bag_failure;
  if (options.bag_file.empty()) {
    trial.run();
  } else {
    try {
      sim::rosbag::runTrialIntoBag(trial, options.bag_file,
                                   {.points_every = options.bag_points_every,
                                    .depth_in_metres = options.bag_depth == "32FC1"});
    } catch (const sim::io::IoError& e) {
      if (!trial.finished()) return reportIoError("run: --bag", e, errors);  // never created
      bag_failure = e;
    }
  }
  const sim::experiment::TrialRecord& r = trial.record();
  if (options.json) {
    out << sim::experiment::toJsonLine(r) << '\n';
  } else {
    printSummary(out, scenario, r);
  }
  // The trial's own files are kept even when its bag could not be: they may be on another disk.
  if (!options.out_dir.empty()) {
    try {
      const int drawn = writeTrialFiles(options, trial, out, errors);
      if (drawn != 0) return drawn;
    } catch (const sim::io::IoError& e) {
      return reportIoError("run", e, errors);
    }
  }
  if (bag_failure) return reportIoError("run: --bag", *bag_failure, errors);
  // A failed traversal is a result, not an error: 1, apart from bad input's 2.
  return r.outcome == sim::experiment::TrialOutcome::kSuccess ? 0 : 1;
}

Subcommand addRunCommand(CLI::App& app) {
  struct Flags {
    RunOptions options;
    TrialChoice choice;
  };
  auto flags = std::make_shared<Flags>();
  RunOptions& o = flags->options;
  auto* command = app.add_subcommand(
      "run", "Run one closed-loop trial; exit 0 when it traversed the corridor, 1 when it failed");
  addTrialChoiceFlags(*command, o.scenario_file, o.condition, flags->choice, "replay");
  command->add_option(
      "--out", o.out_dir,
      "write trial.json, trajectory.csv, top.png (and chase.png if it failed) here");
  addOverwriteFlag(*command, o.overwrite);
  command->add_flag("--json", o.json, "print the trial's trials.jsonl object");
  command->add_option("--bag", o.bag_file, "write the trial as a ROS 1 bag (docs/rosbags.md)");
  addBagPointsFlag(*command, o.bag_points_every);
  command
      ->add_option("--bag-depth", o.bag_depth,
                   "the bag's depth image: 16UC1 (mm, as the openni drivers) or 32FC1 (m)")
      ->check(CLI::IsMember({"16UC1", "32FC1"}))
      ->capture_default_str();
  return {command, [flags] {
            if (*flags->choice.seed_given) flags->options.seed = flags->choice.seed;
            return runTrialCommand(flags->options, std::cout, std::cerr);
          }};
}

}  // namespace corridor::tools
