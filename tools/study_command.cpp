#include "tools/study_command.h"

#include <signal.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <utility>

#include "sim/experiment/study.h"
#include "sim/experiment/study_merge.h"
#include "sim/experiment/study_report.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/render/gl_canvas.h"
#include "sim/render/sweep_plot.h"
#include "sim/render/trial_views.h"
#include "sim/spec/spec_error.h"
#include "tools/build_identity_json.h"
#include "tools/output_folder.h"
#include "tools/study_progress.h"

namespace corridor::tools {

namespace {

// Each finished trial is appended here while a study runs; removed once trials.jsonl is written.
constexpr char kJournal[] = "trials.journal.jsonl";

// What merge needs to rebuild the report: the study's name, its conditions in order, the paper,
// and the sweep axis with each condition's value on it (none when the study is not a sweep).
// Also the study file (absolute), to draw the top views again over merged trials, and what
// resume needs: the options it ran with.
struct StudyMeta {
  std::string name;
  std::vector<std::string> conditions;
  std::map<std::string, sim::spec::PaperCount> paper;
  std::string sweep_axis;
  std::map<std::string, double> sweep_values;
  std::string study_file;
  int trials = 0;             // per condition
  std::string shard = "0/1";  // "merged" for a folder merge wrote, which cannot be resumed
  // What computed the trials: a study's shards and resumed runs must share its arithmetic class.
  nlohmann::ordered_json build;
};

std::string metaJson(const StudyMeta& meta) {
  nlohmann::ordered_json j;
  j["name"] = meta.name;
  j["conditions"] = meta.conditions;
  nlohmann::ordered_json paper = nlohmann::ordered_json::object();
  for (const auto& [name, count] : meta.paper)
    paper[name] = {{"successes", count.successes}, {"trials", count.trials}};
  j["paper"] = paper;
  if (!meta.sweep_axis.empty()) {
    j["sweep_axis"] = meta.sweep_axis;
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    for (const auto& name : meta.conditions) values[name] = meta.sweep_values.at(name);
    j["sweep_values"] = values;
  }
  j["study_file"] = meta.study_file;
  j["trials"] = meta.trials;
  j["shard"] = meta.shard;
  if (!meta.build.is_null()) j["build"] = meta.build;
  return j.dump(2) + "\n";
}

StudyMeta readMeta(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read (is this a study output folder?)");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::runtime_error(path + ": not valid JSON");
  StudyMeta meta;
  meta.name = j.at("name").get<std::string>();
  meta.conditions = j.at("conditions").get<std::vector<std::string>>();
  for (const auto& [name, count] : j.at("paper").items()) {
    meta.paper[name] = {count.at("successes").get<int>(), count.at("trials").get<int>()};
  }
  // Absent in the study.json of a study without a sweep.
  if (j.contains("sweep_axis")) {
    meta.sweep_axis = j.at("sweep_axis").get<std::string>();
    for (const auto& [name, value] : j.at("sweep_values").items())
      meta.sweep_values[name] = value.get<double>();
  }
  meta.study_file = j.value("study_file", "");
  meta.trials = j.value("trials", 0);
  meta.shard = j.value("shard", "0/1");
  if (j.contains("build")) meta.build = j.at("build");
  return meta;
}

void writeResults(const std::filesystem::path& dir, const StudyMeta& meta,
                  const std::vector<sim::experiment::TrialRecord>& records,
                  const std::vector<std::string>& report_extra = {}) {
  std::string lines;
  for (const auto& r : records) lines += sim::experiment::toJsonLine(r) + "\n";
  sim::experiment::writeFileAtomically((dir / "trials.jsonl").string(), lines);
  const auto summaries =
      sim::experiment::summarise(records, meta.conditions, meta.paper, meta.sweep_values);
  sim::experiment::writeFileAtomically((dir / "summary.csv").string(),
                                       sim::experiment::summaryCsv(summaries));
  std::vector<std::string> extra_lines;
  // A sweep gets its plot (a shard that owns no trial of any condition has no point to draw),
  // linked before the other pictures.
  const auto points = sim::render::sweepPoints(summaries);
  if (!meta.sweep_axis.empty() && !points.empty()) {
    sim::render::drawSweepPlot(points, meta.name + ": success rate", meta.sweep_axis)
        .writePng((dir / "sweep.png").string());
    extra_lines.push_back("![success rate against " + meta.sweep_axis + "](sweep.png)");
    if (!report_extra.empty()) extra_lines.push_back("");
  }
  extra_lines.insert(extra_lines.end(), report_extra.begin(), report_extra.end());
  sim::experiment::writeFileAtomically(
      (dir / "report.md").string(),
      sim::experiment::reportMarkdown(meta.name, summaries, extra_lines, meta.sweep_axis));
  sim::experiment::writeFileAtomically((dir / "study.json").string(), metaJson(meta));
}

// Draws one top view per condition into `dir` and returns the report's lines linking them; adds
// the file names to `pictures`. Throws std::runtime_error if OSMesa or a file write fails.
std::vector<std::string> drawTopViews(const std::filesystem::path& dir,
                                      const sim::spec::StudySpec& study,
                                      const std::vector<sim::experiment::TrialRecord>& records,
                                      std::vector<std::string>& pictures) {
  std::vector<std::string> lines = {"## Top views", ""};
  sim::render::GlCanvas canvas;
  for (const auto& condition : study.conditions) {
    const std::string file = "top_" + sim::render::fileStem(condition.name) + ".png";
    sim::render::conditionTopView(canvas, study, condition, records)
        .writePng((dir / file).string());
    lines.insert(lines.end(),
                 {"### " + condition.name, "", "![" + condition.name + "](" + file + ")", ""});
    pictures.push_back(file);
  }
  return lines;
}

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

// The trials a resumed study already has: its trials.jsonl and the journal of the run that was
// stopped. Each must belong to this study (condition, index within the trial count and shard,
// and the seed the study derives for it).
std::vector<sim::experiment::TrialRecord> finishedTrials(const std::filesystem::path& dir,
                                                         const sim::spec::StudySpec& study,
                                                         int shard, int shards, std::ostream& out) {
  std::vector<sim::experiment::TrialRecord> all;
  if (std::filesystem::exists(dir / "trials.jsonl"))
    all = sim::experiment::readTrialsJsonl((dir / "trials.jsonl").string());
  if (std::filesystem::exists(dir / kJournal)) {
    bool dropped = false;
    for (auto& r : sim::experiment::readTrialsJournal((dir / kJournal).string(), dropped))
      all.push_back(std::move(r));
    if (dropped) out << "ignored the last journal line, cut short when the run was stopped\n";
  }
  std::map<std::pair<std::string, int>, sim::experiment::TrialRecord> unique;
  std::set<std::string> names;
  for (const auto& c : study.conditions) names.insert(c.name);
  for (auto& r : all) {
    if (names.count(r.condition) == 0 || r.trial < 0 || r.trial >= study.trials ||
        !sim::experiment::shardOwns(r.trial, shard, shards) ||
        r.seed != sim::experiment::trialSeed(study.seed, r.condition, r.trial)) {
      throw std::runtime_error((dir / "trials.jsonl").string() + ": trial " + r.condition + " #" +
                               std::to_string(r.trial) +
                               " does not belong to this study (was the study file changed?)");
    }
    unique[{r.condition, r.trial}] = std::move(r);  // the journal repeats what trials.jsonl has
  }
  std::vector<sim::experiment::TrialRecord> records;
  for (auto& [key, r] : unique) records.push_back(std::move(r));
  std::vector<std::string> order;
  for (const auto& c : study.conditions) order.push_back(c.name);
  return sim::experiment::mergeTrials({records}, order);
}

}  // namespace

int runStudyCommand(const StudyOptions& options, std::ostream& out, std::ostream& errors) {
  // A resumed study runs as it was first asked to: its file, trial count and shard are in
  // study.json.
  StudyOptions asked = options;
  const bool resuming = !options.resume_dir.empty();
  if (resuming) {
    try {
      const StudyMeta before =
          readMeta((std::filesystem::path(options.resume_dir) / "study.json").string());
      if (before.shard == "merged" || before.study_file.empty()) {
        errors << "corridor-sim: --resume " << options.resume_dir
               << ": this folder was merged from shards; resume each shard's folder instead\n";
        return 2;
      }
      const std::string here = arithmeticClassOf(buildIdentityJson());
      if (arithmeticClassOf(before.build) != here) {
        errors << "corridor-sim: --resume " << options.resume_dir
               << ": its trials were computed in "
               << "the arithmetic class " << arithmeticClassOf(before.build)
               << ", this machine's is " << here << "; the rest would not be the same study\n";
        return 2;
      }
      asked.study_file = before.study_file;
      asked.trials = before.trials;
      asked.shard = before.shard;
      asked.out_dir = options.resume_dir;
    } catch (const std::exception& e) {
      errors << "corridor-sim: --resume: " << e.what() << '\n';
      return 2;
    }
  } else if (asked.study_file.empty() || asked.out_dir.empty()) {
    errors << "corridor-sim: study: give a STUDY file and --out DIR, or --resume DIR\n";
    return 2;
  }
  int shard = 0, shards = 1;
  try {
    std::tie(shard, shards) = sim::experiment::parseShard(asked.shard);
  } catch (const std::invalid_argument& e) {
    errors << "corridor-sim: " << e.what() << '\n';
    return 2;
  }
  sim::spec::StudySpec study;
  try {
    study = sim::spec::loadStudySpec(asked.study_file);
  } catch (const sim::spec::SpecError& e) {
    errors << e.what() << '\n';
    return 2;
  }
  if (asked.trials > 0) study.trials = asked.trials;
  const std::filesystem::path dir(asked.out_dir);
  std::vector<sim::experiment::TrialRecord> previous;
  if (resuming) {
    try {
      previous = finishedTrials(dir, study, shard, shards, out);
    } catch (const std::exception& e) {
      errors << "corridor-sim: --resume: " << e.what() << '\n';
      return 2;
    }
  } else if (!makeResultFolder(asked.out_dir, options.overwrite, errors)) {
    return 2;
  }
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

  StudyMeta meta;
  meta.name = study.name;
  for (const auto& c : study.conditions) {
    meta.conditions.push_back(c.name);
    if (c.paper.successes >= 0) meta.paper[c.name] = c.paper;
    if (c.sweep_value) meta.sweep_values[c.name] = *c.sweep_value;
  }
  meta.sweep_axis = study.sweep_axis;
  meta.study_file = std::filesystem::absolute(asked.study_file).lexically_normal().string();
  meta.trials = study.trials;
  meta.shard = std::to_string(shard) + "/" + std::to_string(shards);
  meta.build = buildIdentityJson();
  std::set<std::pair<std::string, int>> done;
  for (const auto& r : previous) done.insert({r.condition, r.trial});

  int total = 0;
  for (int i = 0; i < study.trials; ++i)
    total += sim::experiment::shardOwns(i, shard, shards) ? 1 : 0;
  total *= static_cast<int>(study.conditions.size());
  total -= static_cast<int>(previous.size());
  if (resuming)
    out << "resuming " << study.name << ": " << previous.size() << " trials done, " << total
        << " to run\n";

  nlohmann::ordered_json timing;
  timing["build"] = buildIdentityJson();
  timing["threads"] = threads;
  timing["resumed"] = resuming;
  nlohmann::ordered_json per_trial = nlohmann::ordered_json::array();
  std::vector<sim::experiment::TrialRecord> fresh;
  try {
    // study.json first, so that a run killed at any moment can be resumed.
    sim::experiment::writeFileAtomically((dir / "study.json").string(), metaJson(meta));
    std::ofstream journal(dir / kJournal,
                          resuming ? std::ios::binary | std::ios::app : std::ios::binary);
    if (!journal) throw std::runtime_error((dir / kJournal).string() + ": cannot write");
    StudyProgress progress(total, errors, options.progress_on_terminal);
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed_s = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    sim::experiment::StudyRunOptions run;
    run.threads = threads;
    run.shard = shard;
    run.shards = shards;
    run.skip = [&](const std::string& condition, int index) {
      return done.count({condition, index}) != 0;
    };
    run.stop = &g_stop_requested;
    run.progress = [&](const sim::experiment::TrialRecord& r, double seconds) {
      sim::experiment::appendTrialLine(journal, r);
      progress.trialDone(r, elapsed_s());
      per_trial.push_back({{"condition", r.condition},
                           {"trial", r.trial},
                           {"wall_s", seconds},
                           {"sim_s", r.time_s}});
    };
    {
      const StopOnSignal stop_on_signal;
      fresh = sim::experiment::runStudy(study, run);
    }
    progress.finish();
    timing["total_wall_s"] = elapsed_s();
  } catch (const std::exception& e) {
    errors << "corridor-sim: study: " << e.what() << '\n';
    return 2;
  }
  timing["trials"] = per_trial;

  std::vector<std::string> order(meta.conditions);
  const auto records = sim::experiment::mergeTrials({previous, fresh}, order);
  // One top view per condition, linked from the report.
  std::vector<std::string> report_extra;
  std::vector<std::string> pictures;
  try {
    report_extra = drawTopViews(dir, study, records, pictures);
  } catch (const std::runtime_error& e) {
    errors << "corridor-sim: study: cannot draw the top views: " << e.what() << '\n';
    report_extra.clear();
    pictures.clear();
  }
  writeResults(dir, meta, records, report_extra);
  sim::experiment::writeFileAtomically((dir / "timing.json").string(), timing.dump(2) + "\n");
  std::filesystem::remove(dir / kJournal);  // trials.jsonl now holds every finished trial
  int successes = 0;
  for (const auto& r : records) successes += r.outcome == sim::experiment::TrialOutcome::kSuccess;
  out << study.name << ": " << successes << " of " << records.size() << " trials succeeded\n";
  out << "wrote trials.jsonl, summary.csv, report.md, study.json, timing.json";
  if (!study.sweep_axis.empty()) out << ", sweep.png";
  for (const auto& file : pictures) out << ", " << file;
  out << " in " << asked.out_dir << '\n';
  if (g_stop_requested.load()) {
    out << "stopped before the end: " << records.size() << " of "
        << records.size() + static_cast<std::size_t>(total) - fresh.size()
        << " trials done; finish with: corridor-sim study --resume " << asked.out_dir << '\n';
    return 128 + g_stop_signal.load();
  }
  return pictures.size() == study.conditions.size() ? 0 : 2;
}

int runMergeCommand(const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                    bool overwrite, std::ostream& out, std::ostream& errors) {
  try {
    StudyMeta meta;
    std::vector<std::vector<sim::experiment::TrialRecord>> shards;
    for (std::size_t i = 0; i < shard_dirs.size(); ++i) {
      const std::filesystem::path dir(shard_dirs[i]);
      const StudyMeta m = readMeta((dir / "study.json").string());
      if (i == 0) {
        meta = m;
        meta.shard = "merged";
      } else if (m.name != meta.name || m.conditions != meta.conditions ||
                 m.sweep_axis != meta.sweep_axis || m.sweep_values != meta.sweep_values) {
        errors << shard_dirs[i] << ": comes from another study than " << shard_dirs[0] << '\n';
        return 2;
      } else if (arithmeticClassOf(m.build) != arithmeticClassOf(meta.build)) {
        errors << "corridor-sim: merge: " << shard_dirs[i] << ": computed in the arithmetic class "
               << arithmeticClassOf(m.build) << ", " << shard_dirs[0] << " in "
               << arithmeticClassOf(meta.build) << "; their trials are not of one study\n";
        return 2;
      }
      shards.push_back(sim::experiment::readTrialsJsonl((dir / "trials.jsonl").string()));
    }
    const auto merged = sim::experiment::mergeTrials(shards, meta.conditions);
    if (!makeResultFolder(out_dir, overwrite, errors)) return 2;
    // The shards' top views each hold their own trials: draw them again over all of them, when
    // the study file is still where it was run from.
    std::vector<std::string> report_extra;
    std::vector<std::string> pictures;
    if (!meta.study_file.empty()) {
      try {
        sim::spec::StudySpec study = sim::spec::loadStudySpec(meta.study_file);
        if (meta.trials > 0) study.trials = meta.trials;
        report_extra = drawTopViews(std::filesystem::path(out_dir), study, merged, pictures);
      } catch (const std::exception& e) {
        errors << "corridor-sim: merge: no top views: " << e.what() << '\n';
        report_extra.clear();
        pictures.clear();
      }
    }
    writeResults(std::filesystem::path(out_dir), meta, merged, report_extra);
    out << "merged " << merged.size() << " trials from " << shard_dirs.size() << " folders into "
        << out_dir << (pictures.empty() ? "" : " with top views") << '\n';
    return 0;
  } catch (const std::exception& e) {
    errors << "corridor-sim: merge: " << e.what() << '\n';
    return 2;
  }
}

}  // namespace corridor::tools
