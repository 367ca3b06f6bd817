#include "tools/study_command.h"
#include "tools/cli_controllers.h"

#include <signal.h>
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "sim/experiment/build_identity_json.h"
#include "sim/experiment/study.h"
#include "sim/experiment/study_folder.h"
#include "sim/experiment/study_merge.h"
#include "sim/experiment/study_report.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/io/atomic_file.h"
#include "sim/io/io_error.h"
#include "sim/rosbag/trial_bag.h"
#include "sim/spec/spec_error.h"
#include "sim/video/trial_video.h"
#include "tools/cli_flags.h"
#include "tools/io_failure.h"
#include "tools/output_folder.h"
#include "tools/study_pictures.h"
#include "tools/study_progress.h"
#include "tools/study_replays.h"

namespace corridor::tools {

namespace {

// Set by SIGINT/SIGTERM: no new trial starts, the running ones finish, the results are written.
std::atomic<bool> g_stop_requested{false};
std::atomic<int> g_stop_signal{0};

extern "C" void requestStop(int signal_number) {
  g_stop_signal.store(signal_number);
  g_stop_requested.store(true);
  constexpr char kMessage[] =
      "\ncorridor-sim: stopping after the running trials (again to quit at once; finished trials "
      "are kept)\n";
  [[maybe_unused]] const auto written = ::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
}

// Installs requestStop for SIGINT and SIGTERM while a study runs; the first signal re-arms the
// default action, so a second one ends the process (the journal still holds every finished
// trial).
class StopOnSignal {
 public:
  StopOnSignal() {
    g_stop_requested.store(false);
    g_stop_signal.store(0);
    struct sigaction action {};
    action.sa_handler = requestStop;
    action.sa_flags = SA_RESETHAND;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopOnSignal() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

// The study as asked, and its folder once open: a resumed study runs as it was first asked to,
// with the file, trial count and shard of its study.json.
struct PreparedStudy {
  StudyOptions asked;
  sim::spec::StudySpec study;
  int shard = 0;
  int shards = 1;
  std::optional<sim::experiment::StudyFolder> folder;  // open at once when resuming
  std::vector<sim::experiment::TrialRecord> previous;  // finished before a resume
};

// Reads what the study is to be; nothing after one line on `errors`, with the exit status in
// `refusal` (kBadInput unless a folder to resume could not be read).
std::optional<PreparedStudy> prepareStudy(const StudyOptions& options, int& refusal,
                                          std::ostream& errors) {
  refusal = kBadInput;
  PreparedStudy p;
  p.asked = options;
  const bool resuming = !options.resume_dir.empty();
  if (resuming) {
    try {
      p.folder.emplace(sim::experiment::StudyFolder::resume(options.resume_dir));
      const auto& before = p.folder->description();
      p.asked.study_file = before.study_file;
      p.asked.trials = before.trials;
      p.asked.shard = before.shard;
      p.asked.out_dir = options.resume_dir;
    } catch (const sim::io::IoError& e) {
      refusal = reportIoError("study: --resume", e, errors);
      return std::nullopt;
    } catch (const std::exception& e) {
      errors << "corridor-sim: --resume: " << e.what() << '\n';
      return std::nullopt;
    }
  } else if (p.asked.study_file.empty() || p.asked.out_dir.empty()) {
    errors << "corridor-sim: study: give a STUDY file and --out DIR, or --resume DIR\n";
    return std::nullopt;
  }
  try {
    std::tie(p.shard, p.shards) = sim::experiment::parseShard(p.asked.shard);
  } catch (const std::invalid_argument& e) {
    errors << "corridor-sim: " << e.what() << '\n';
    return std::nullopt;
  }
  try {
    p.study = sim::spec::loadStudySpec(p.asked.study_file);
  } catch (const sim::spec::SpecError& e) {
    errors << e.what() << '\n';
    return std::nullopt;
  }
  if (p.asked.trials > 0) p.study.trials = p.asked.trials;
  // Each condition's controller is made once before anything is written: a missing class or
  // parameters it refuses are the study file's error.
  try {
    cliControllers().check(p.study);
  } catch (const sim::experiment::ControllerSetupError& e) {
    errors << "corridor-sim: study: " << e.what() << '\n';
    return std::nullopt;
  }
  return p;
}

// The trials the study's shard owns that are still to run.
int trialsToRun(const PreparedStudy& p) {
  int owned = 0;
  for (int i = 0; i < p.study.trials; ++i)
    owned += sim::experiment::shardOwns(i, p.shard, p.shards) ? 1 : 0;
  return owned * static_cast<int>(p.study.conditions.size()) - static_cast<int>(p.previous.size());
}

// Runs the missing trials, appending each to the folder's journal and to `timing`'s trials.
// Counts in `journaled` the trials the journal took; throws io::IoError, after the running trials
// have finished, when it takes one no more.
std::vector<sim::experiment::TrialRecord> runMissingTrials(
    const PreparedStudy& p, sim::experiment::StudyFolder& folder, int threads, bool terminal,
    nlohmann::ordered_json& timing, std::size_t& journaled, std::ostream& errors) {
  std::set<std::pair<std::string, int>> done;
  for (const auto& r : p.previous) done.insert({r.condition, r.trial});
  nlohmann::ordered_json per_trial = nlohmann::ordered_json::array();
  StudyProgress progress(trialsToRun(p), errors, terminal);
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  sim::experiment::StudyRunOptions run;
  run.threads = threads;
  run.shard = p.shard;
  run.shards = p.shards;
  run.skip = [&](const std::string& condition, int index) {
    return done.count({condition, index}) != 0;
  };
  run.stop = &g_stop_requested;
  run.controllers = &cliControllers();
  // Python's lock would serialise threads: Python controllers get a process each.
  if (threads > 1 && sim::experiment::ControllerCatalogue::needsPython(p.study)) {
    run.processes = true;
    run.fork_hooks = cliForkHooks();
  }
  run.progress = [&](const sim::experiment::TrialRecord& r, double seconds) {
    folder.append(r);
    ++journaled;
    progress.trialDone(r, elapsed_s());
    per_trial.push_back(
        {{"condition", r.condition}, {"trial", r.trial}, {"wall_s", seconds}, {"sim_s", r.time_s}});
  };
  std::vector<sim::experiment::TrialRecord> fresh;
  try {
    const StopOnSignal stop_on_signal;
    fresh = sim::experiment::runStudy(p.study, run);
  } catch (...) {
    progress.finish();
    throw;
  }
  progress.finish();
  timing["total_wall_s"] = elapsed_s();
  timing["trials"] = per_trial;
  return fresh;
}

// The trials --bags and --videos ask for, replayed into bag_*.bag and video_*.mp4; the exit
// status (0 when all were written).
int replayIntoFiles(const sim::spec::StudySpec& study,
                    const std::vector<sim::experiment::TrialRecord>& records,
                    const StudyOptions& options, const std::filesystem::path& dir,
                    std::ostream& out, std::ostream& errors) {
  const sim::rosbag::TrialBagOptions bag{.points_every = options.bag_points_every};
  const TrialRecorder into_bag = [&bag](sim::experiment::Trial & trial,
                                        const std::string& path) -> const auto& {
    return sim::rosbag::runTrialIntoBag(trial, path, bag);
  };
  const TrialRecorder into_video =
      [](sim::experiment::Trial & trial, const std::string& path) -> const auto& {
    return sim::video::runTrialIntoVideo(trial, path);
  };
  const int bags = replayStudyTrials(study, records, replayChoice(options.bags), dir, "bag", "bag",
                                     "--bags", into_bag, out, errors);
  if (bags != 0) return bags;
  return replayStudyTrials(study, records, replayChoice(options.videos), dir, "video", "mp4",
                           "--videos", into_video, out, errors);
}

// A study stopped by a file it could not write: its line, saying what the folder keeps and how
// to finish it once the disk takes files again.
int stoppedByIoError(const sim::io::IoError& e, std::size_t kept, const std::string& dir,
                     std::ostream& errors) {
  errors << "corridor-sim: study: " << e.what() << "; " << kept
         << " finished trials are kept; free space and run: corridor-sim study --resume " << dir
         << '\n';
  return kIoFailure;
}

// What the study's results are in `out` once written: the files and the pictures drawn.
void printWritten(const std::string& dir, const StudyPictures& pictures, std::ostream& out) {
  out << "wrote trials.jsonl, summary.csv, report.md, study.json, timing.json";
  for (const auto& file : pictures.written) out << ", " << file;
  out << " in " << dir << '\n';
}

// Writes a finished run's records, pictures, report and timing, then removes the journal;
// returns the exit status.
int writeResults(PreparedStudy& p, const std::vector<sim::experiment::TrialRecord>& records,
                 const nlohmann::ordered_json& timing, std::ostream& out, std::ostream& errors) {
  const std::filesystem::path dir(p.asked.out_dir);
  const auto& description = p.folder->description();
  StudyPictures pictures;
  try {
    // Records before pictures: a disk that fills while drawing keeps every trial's result.
    sim::experiment::writeStudyRecords(dir, description, records);
    pictures = drawStudyPictures(dir, description, &p.study, records, "study", errors);
    sim::experiment::writeStudyReport(dir, description, records, pictures.report_lines);
    sim::io::writeFileAtomically((dir / "timing.json").string(), timing.dump(2) + "\n");
    p.folder->finish();
  } catch (const sim::io::IoError& e) {
    return stoppedByIoError(e, records.size(), p.asked.out_dir, errors);
  }
  int successes = 0;
  for (const auto& r : records) successes += r.outcome == sim::experiment::TrialOutcome::kSuccess;
  out << p.study.name << ": " << successes << " of " << records.size() << " trials succeeded\n";
  printWritten(p.asked.out_dir, pictures, out);
  if (!pictures.missing.empty()) {
    errors << "corridor-sim: study: pictures not written: " << missingPicturesText(pictures)
           << '\n';
    return kIoFailure;
  }
  return pictures.drawing_failed ? kBadInput : 0;
}

}  // namespace

int runStudyCommand(const StudyOptions& options, std::ostream& out, std::ostream& errors) {
  int refusal = kBadInput;
  auto prepared = prepareStudy(options, refusal, errors);
  if (!prepared) return refusal;
  PreparedStudy& p = *prepared;
  const bool resuming = p.folder.has_value();
  if (resuming) {
    try {
      p.previous = p.folder->finishedTrials(p.study, out);
    } catch (const sim::io::IoError& e) {
      return reportIoError("study: --resume", e, errors);
    } catch (const std::exception& e) {
      errors << "corridor-sim: --resume: " << e.what() << '\n';
      return kBadInput;
    }
  } else {
    const int made = prepareResultFolder(p.asked.out_dir, options.overwrite, errors);
    if (made != 0) return made;
  }
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int total = trialsToRun(p);
  if (resuming)
    out << "resuming " << p.study.name << ": " << p.previous.size() << " trials done, " << total
        << " to run\n";
  nlohmann::ordered_json timing;
  timing["build"] = sim::experiment::buildIdentityJson();
  timing["threads"] = threads;
  timing["resumed"] = resuming;
  if (!resuming) {
    try {
      p.folder.emplace(sim::experiment::StudyFolder::create(
          p.asked.out_dir,
          sim::experiment::describeStudy(p.study, p.asked.study_file, p.shard, p.shards)));
    } catch (const sim::io::IoError& e) {
      return reportIoError("study", e, errors);
    }
  }
  std::vector<sim::experiment::TrialRecord> fresh;
  std::size_t journaled = 0;
  try {
    fresh = runMissingTrials(p, *p.folder, threads, options.progress_on_terminal, timing, journaled,
                             errors);
  } catch (const sim::io::IoError& e) {
    return stoppedByIoError(e, p.previous.size() + journaled, p.asked.out_dir, errors);
  } catch (const std::exception& e) {
    errors << "corridor-sim: study: " << e.what() << '\n';
    return kBadInput;
  }
  const auto records =
      sim::experiment::mergeTrials({p.previous, fresh}, p.folder->description().conditions);
  const int written = writeResults(p, records, timing, out, errors);
  if (written == kIoFailure) return written;
  if (g_stop_requested.load()) {
    out << "stopped before the end: " << records.size() << " of "
        << records.size() + static_cast<std::size_t>(total) - fresh.size()
        << " trials done; finish with: corridor-sim study --resume " << p.asked.out_dir << '\n';
    return 128 + g_stop_signal.load();
  }
  const int replayed = replayIntoFiles(p.study, records, options, p.asked.out_dir, out, errors);
  return replayed != 0 ? replayed : written;
}

int runMergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                    bool overwrite, std::ostream& out, std::ostream& errors) {
  try {
    const auto merged = sim::experiment::readShards({shard_dirs.begin(), shard_dirs.end()});
    const int made = prepareResultFolder(out_dir, overwrite, errors);
    if (made != 0) return made;
    // The shards' top views each hold their own trials: draw them again over all of them, when
    // the study file is still where it was run from.
    std::optional<sim::spec::StudySpec> study;
    if (!merged.description.study_file.empty()) {
      try {
        study = sim::spec::loadStudySpec(merged.description.study_file);
        if (merged.description.trials > 0) study->trials = merged.description.trials;
      } catch (const std::exception& e) {
        errors << "corridor-sim: merge: no top views: " << e.what() << '\n';
      }
    }
    sim::experiment::writeStudyRecords(out_dir, merged.description, merged.trials);
    const StudyPictures pictures = drawStudyPictures(
        out_dir, merged.description, study ? &*study : nullptr, merged.trials, "merge", errors);
    sim::experiment::writeStudyReport(out_dir, merged.description, merged.trials,
                                      pictures.report_lines);
    out << "merged " << merged.trials.size() << " trials from " << shard_dirs.size()
        << " folders into " << out_dir << (pictures.written.empty() ? "" : " with pictures")
        << '\n';
    if (pictures.missing.empty()) return 0;
    errors << "corridor-sim: merge: pictures not written: " << missingPicturesText(pictures)
           << '\n';
    return kIoFailure;
  } catch (const sim::io::IoError& e) {
    return reportIoError("merge", e, errors);
  } catch (const std::exception& e) {
    errors << "corridor-sim: merge: " << e.what() << '\n';
    return kBadInput;
  }
}

Subcommand addStudyCommand(CLI::App& app) {
  auto options = std::make_shared<StudyOptions>();
  StudyOptions& o = *options;
  auto* command = app.add_subcommand(
      "study", "Run a Monte Carlo study; write trials.jsonl, summary.csv, report.md");
  command->add_option("study", o.study_file, "study YAML");
  command->add_option("--threads", o.threads, "trials in parallel (default: every core)")
      ->check(CLI::Range(1, 256));
  command->add_option("--shard", o.shard, "K/N: run only the trials whose index % N == K")
      ->capture_default_str();
  command->add_option("--trials", o.trials, "trials per condition (default: the study's)")
      ->check(CLI::Range(1, 1000000));
  auto* out = command->add_option("--out", o.out_dir, "output folder");
  addOverwriteFlag(*command, o.overwrite);
  command
      ->add_option("--bags", o.bags,
                   "replay these trials into ROS bags afterwards: none, failed or all")
      ->check(CLI::IsMember({"none", "failed", "all"}))
      ->capture_default_str();
  addBagPointsFlag(*command, o.bag_points_every);
  command
      ->add_option("--videos", o.videos,
                   "replay these trials into MP4 videos (panel view, 10 fps) afterwards: none, "
                   "failed or all")
      ->check(CLI::IsMember({"none", "failed", "all"}))
      ->capture_default_str();
  command
      ->add_option("--resume", o.resume_dir,
                   "finish a stopped study in its output folder (runs only the missing trials)")
      ->excludes(out)
      ->excludes("--overwrite")
      ->excludes("study")
      ->excludes("--trials")
      ->excludes("--shard");
  return {command, [options] {
            options->progress_on_terminal = stderrIsTerminal();
            return runStudyCommand(*options, std::cout, std::cerr);
          }};
}

Subcommand addMergeCommand(CLI::App& app) {
  struct Flags {
    std::vector<std::string> dirs;
    std::string out;
    bool overwrite = false;
  };
  auto flags = std::make_shared<Flags>();
  auto* command =
      app.add_subcommand("merge", "Join the output folders of a study's shards into one");
  command->add_option("dirs", flags->dirs, "shard output folders")->required();
  command->add_option("--out", flags->out, "output folder (may be one of the shard folders)")
      ->required();
  addOverwriteFlag(*command, flags->overwrite);
  return {command, [flags] {
            return runMergeCommand(flags->dirs, flags->out, flags->overwrite, std::cout, std::cerr);
          }};
}

}  // namespace corridor::tools
