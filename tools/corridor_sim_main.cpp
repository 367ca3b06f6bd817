// corridor-sim: the command-line front end. One subcommand per job; bad flags exit with status 2
// and one line naming the flag.
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <numbers>

#include "sensors/kernel_paths.h"
#include "tools/capture_command.h"
#include "tools/drive_command.h"
#include "tools/run_command.h"
#include "tools/snapshot_command.h"
#include "tools/study_command.h"
#include "tools/validate_command.h"

namespace {

// CLI11 reads "nan" and "inf" as numbers; a pose or a speed must be finite.
const CLI::Validator kFinite(
    [](std::string& text) -> std::string {
      const double value = std::strtod(text.c_str(), nullptr);
      return std::isfinite(value) ? "" : "must be a finite number, got " + text;
    },
    "FINITE");

// CLI11 wraps "-5" into a huge unsigned seed; a seed is a whole number from 0.
const CLI::Validator kSeed(
    [](std::string& text) -> std::string {
      std::uint64_t value = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      const bool whole = error == std::errc() && end == text.data() + text.size();
      return whole ? "" : "must be a whole number from 0 to 2^64 - 1, got " + text;
    },
    "SEED");

constexpr int kBadInput = 2;

// One help text for every subcommand's --overwrite, so that all say the same rule.
constexpr char kOverwriteHelp[] =
    "replace the results in --out: the files any subcommand writes there (trials.jsonl, "
    "report.md, top_*.png, trial.json, nav.json, ...), which are removed first; without it a "
    "folder holding any is refused (exit 2). Other files are kept";

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"corridor-sim: a closed-loop simulator of Kinect corridor navigation"};
  // With no subcommand, the default job: the paper's Table 1 study into results/.
  app.require_subcommand(0, 1);
  bool default_overwrite = false;
  app.add_flag("--overwrite", default_overwrite,
               "with no subcommand: replace the results already in results/");

  std::vector<std::string> validate_files;
  auto* validate = app.add_subcommand(
      "validate",
      "Check world, robot and lighting YAML files; one line per bad file, exit 2 if any");
  validate->add_option("files", validate_files, "YAML files to check")->required();

  corridor::tools::DriveOptions drive_options;
  drive_options.start_x_m = std::numeric_limits<double>::quiet_NaN();
  double yaw_deg = 0.0;
  auto* drive = app.add_subcommand(
      "drive",
      "Hold one (v, w) command in a world, open loop, with Bullet physics; report the end");
  drive->add_option("world", drive_options.world_file, "world YAML")->required();
  drive->add_option("robot", drive_options.robot_file, "robot YAML")->required();
  drive->add_option("--v", drive_options.linear_mps, "forward speed, m/s")
      ->capture_default_str()
      ->check(kFinite);
  drive->add_option("--w", drive_options.angular_radps, "turn rate, rad/s")
      ->capture_default_str()
      ->check(kFinite);
  drive->add_option("--seconds", drive_options.duration_s, "simulated duration, s")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str()
      ->check(kFinite);
  drive->add_option("--start-x", drive_options.start_x_m, "start x, m (default: the entrance)")
      ->check(kFinite);
  drive->add_option("--start-y", drive_options.start_y_m, "start y, m")
      ->capture_default_str()
      ->check(kFinite);
  drive->add_option("--start-yaw-deg", yaw_deg, "start heading, deg")
      ->capture_default_str()
      ->check(kFinite);
  drive->add_option("--trajectory", drive_options.trajectory_csv,
                    "write the 10 Hz trajectory (truth and odometry) to this CSV file");

  corridor::tools::CaptureOptions capture_options;
  double capture_yaw_deg = 0.0;
  auto* capture = app.add_subcommand(
      "capture",
      "Take one simulated Kinect frame from a pose; write depth.png, preview.png, cloud.pcd");
  capture->add_option("world", capture_options.world_file, "world YAML")->required();
  capture->add_option("robot", capture_options.robot_file, "robot YAML (its Kinect mount)")
      ->required();
  capture->add_option("--lighting", capture_options.lighting_file,
                      "lighting preset YAML (scenarios/lighting/*.yaml; default: ambient only)");
  capture->add_option("--x", capture_options.x_m, "robot x, m")
      ->capture_default_str()
      ->check(kFinite);
  capture->add_option("--y", capture_options.y_m, "robot y, m")
      ->capture_default_str()
      ->check(kFinite);
  capture->add_option("--yaw-deg", capture_yaw_deg, "robot heading, deg")
      ->capture_default_str()
      ->check(kFinite);
  capture->add_option("--resolution", capture_options.resolution, "vga or qvga")
      ->check(CLI::IsMember({"vga", "qvga"}))
      ->capture_default_str();
  capture->add_option("--caster", capture_options.caster, "embree (default) or bullet (reference)")
      ->check(CLI::IsMember({"embree", "bullet"}))
      ->capture_default_str();
  bool no_faults = false;
  capture->add_flag("--no-faults", no_faults, "ideal depth: every Kinect fault off");
  capture->add_option("--seed", capture_options.seed, "noise seed")
      ->capture_default_str()
      ->check(kSeed);
  capture->add_option("--out", capture_options.out_dir, "output folder")->required();
  capture->add_flag("--overwrite", capture_options.overwrite, kOverwriteHelp);

  corridor::tools::RunOptions run_options;
  std::uint64_t run_seed = 0;
  auto* run = app.add_subcommand(
      "run", "Run one closed-loop trial; exit 0 when it traversed the corridor, 1 when it failed");
  run->add_option("scenario", run_options.scenario_file,
                  "scenario YAML, or a study YAML to replay one of its trials")
      ->required();
  run->add_option("--condition", run_options.condition,
                  "with a study file: replay that condition's trial whose seed is --seed");
  auto* run_seed_option =
      run->add_option("--seed", run_seed, "trial seed (default: the scenario's)")->check(kSeed);
  run->add_option("--out", run_options.out_dir,
                  "write trial.json, trajectory.csv, top.png (and chase.png if it failed) here");
  run->add_flag("--overwrite", run_options.overwrite, kOverwriteHelp);
  run->add_flag("--json", run_options.json, "print the trial's trials.jsonl object");

  corridor::tools::StudyOptions study_options;
  auto* study = app.add_subcommand(
      "study", "Run a Monte Carlo study; write trials.jsonl, summary.csv, report.md");
  study->add_option("study", study_options.study_file, "study YAML");
  study->add_option("--threads", study_options.threads, "trials in parallel (default: every core)")
      ->check(CLI::Range(1, 256));
  study->add_option("--shard", study_options.shard, "K/N: run only the trials whose index % N == K")
      ->capture_default_str();
  study->add_option("--trials", study_options.trials, "trials per condition (default: the study's)")
      ->check(CLI::Range(1, 1000000));
  auto* study_out = study->add_option("--out", study_options.out_dir, "output folder");
  auto* study_overwrite = study->add_flag("--overwrite", study_options.overwrite, kOverwriteHelp);
  study
      ->add_option("--resume", study_options.resume_dir,
                   "finish a stopped study in its output folder (runs only the missing trials)")
      ->excludes(study_out)
      ->excludes(study_overwrite)
      ->excludes("study")
      ->excludes("--trials")
      ->excludes("--shard");

  corridor::tools::SnapshotOptions snapshot_options;
  std::uint64_t snapshot_seed = 0;
  double snapshot_at_s = 0.0;
  auto* snapshot = app.add_subcommand(
      "snapshot", "Run a trial to a moment and draw it: top view or chase view, as PNG");
  snapshot
      ->add_option("scenario", snapshot_options.scenario_file,
                   "scenario YAML, or a study YAML to picture one of its trials")
      ->required();
  snapshot->add_option("--condition", snapshot_options.condition,
                       "with a study file: that condition's trial whose seed is --seed");
  auto* snapshot_seed_option =
      snapshot->add_option("--seed", snapshot_seed, "trial seed (default: the scenario's)")
          ->check(kSeed);
  snapshot->add_option("--view", snapshot_options.view, "top or chase")->capture_default_str();
  auto* snapshot_at_option =
      snapshot->add_option("--at", snapshot_at_s, "simulated time, s (default: the trial's end)");
  snapshot->add_option("--out", snapshot_options.out_file, "PNG file to write")->required();

  corridor::tools::FramesOptions frames_options;
  std::uint64_t frames_seed = 0;
  auto* frames = app.add_subcommand(
      "frames",
      "Run a trial to a moment; write that frame's depth.png, cloud.pcd, panel.png, nav.json");
  frames
      ->add_option("scenario", frames_options.scenario_file,
                   "scenario YAML, or a study YAML to look into one of its trials")
      ->required();
  frames->add_option("--condition", frames_options.condition,
                     "with a study file: that condition's trial whose seed is --seed");
  auto* frames_seed_option =
      frames->add_option("--seed", frames_seed, "trial seed (default: the scenario's)")
          ->check(kSeed);
  frames->add_option("--at", frames_options.at_s, "simulated time, s: the last frame by then")
      ->required();
  frames->add_option("--out", frames_options.out_dir, "output folder")->required();
  frames->add_flag("--overwrite", frames_options.overwrite, kOverwriteHelp);

  std::vector<std::string> merge_dirs;
  std::string merge_out;
  auto* merge = app.add_subcommand("merge", "Join the output folders of a study's shards into one");
  merge->add_option("dirs", merge_dirs, "shard output folders")->required();
  bool merge_overwrite = false;
  merge->add_option("--out", merge_out, "output folder (may be one of the shard folders)")
      ->required();
  merge->add_flag("--overwrite", merge_overwrite, kOverwriteHelp);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "corridor-sim: " << e.what() << '\n';
    return kBadInput;
  }

  // The kernel paths are decided (and their environment variables checked) before any work, so
  // that a bad CORRIDOR_VECTOR_ISA or CORRIDOR_EMBREE_ISA is one line, not a failed trial.
  try {
    corridor::sensors::kernelPaths();
  } catch (const std::invalid_argument& e) {
    std::cerr << "corridor-sim: " << e.what() << '\n';
    return kBadInput;
  }

  // The top-level flag is the default job's; a subcommand has its own.
  if (default_overwrite && !app.get_subcommands().empty()) {
    std::cerr << "corridor-sim: --overwrite: give it after the subcommand\n";
    return kBadInput;
  }
  if (app.get_subcommands().empty()) {
    corridor::tools::StudyOptions defaults;
    defaults.study_file = "scenarios/table1.yaml";
    defaults.out_dir = "results";
    defaults.overwrite = default_overwrite;
    defaults.progress_on_terminal = isatty(STDERR_FILENO) != 0;
    return corridor::tools::runStudyCommand(defaults, std::cout, std::cerr);
  }
  if (validate->parsed()) return corridor::tools::runValidate(validate_files, std::cerr);
  if (drive->parsed()) {
    drive_options.start_yaw_rad = yaw_deg * std::numbers::pi / 180.0;
    return corridor::tools::runDrive(drive_options, std::cout, std::cerr);
  }
  if (run->parsed()) {
    if (*run_seed_option) run_options.seed = run_seed;
    return corridor::tools::runTrialCommand(run_options, std::cout, std::cerr);
  }
  if (snapshot->parsed()) {
    if (*snapshot_seed_option) snapshot_options.seed = snapshot_seed;
    if (*snapshot_at_option) snapshot_options.at_s = snapshot_at_s;
    return corridor::tools::runSnapshotCommand(snapshot_options, std::cout, std::cerr);
  }
  if (frames->parsed()) {
    if (*frames_seed_option) frames_options.seed = frames_seed;
    return corridor::tools::runFramesCommand(frames_options, std::cout, std::cerr);
  }
  if (study->parsed()) {
    study_options.progress_on_terminal = isatty(STDERR_FILENO) != 0;
    return corridor::tools::runStudyCommand(study_options, std::cout, std::cerr);
  }
  if (merge->parsed())
    return corridor::tools::runMergeCommand(merge_dirs, merge_out, merge_overwrite, std::cout,
                                            std::cerr);
  if (capture->parsed()) {
    capture_options.yaw_rad = capture_yaw_deg * std::numbers::pi / 180.0;
    capture_options.faults = !no_faults;
    return corridor::tools::runCapture(capture_options, std::cout, std::cerr);
  }
  return kBadInput;
}
