#include "sim/experiment/study_folder.h"

#include <set>
#include <stdexcept>
#include <utility>

#include "sim/experiment/build_identity_json.h"
#include "sim/experiment/study.h"
#include "sim/experiment/study_merge.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/io/atomic_file.h"
#include "sim/io/io_error.h"
#include "sim/io/read_file.h"

namespace corridor::sim::experiment {

namespace fs = std::filesystem;

StudyDescription describeStudy(const spec::StudySpec& study, const std::string& study_file,
                               int shard, int shards) {
  StudyDescription d;
  d.name = study.name;
  for (const auto& c : study.conditions) {
    d.conditions.push_back(c.name);
    if (c.paper.successes >= 0) d.paper[c.name] = c.paper;
    if (c.sweep_value) d.sweep_values[c.name] = *c.sweep_value;
    if (!c.baseline.empty()) d.baselines[c.name] = c.baseline;
  }
  d.sweep_axis = study.sweep_axis;
  d.study_file = fs::absolute(study_file).lexically_normal().string();
  d.trials = study.trials;
  d.shard = std::to_string(shard) + "/" + std::to_string(shards);
  d.build = buildIdentityJson();
  auto extent = [&](const spec::WorldSpec& w) {
    d.corridors[w.name] = {w.exit_x_m, w.corridor.length_m};
  };
  for (const auto& w : study.worlds) extent(w);
  if (study.worlds.empty()) {
    for (const auto& c : study.conditions) extent(c.scenario.world);
  }
  return d;
}

std::string studyJson(const StudyDescription& d) {
  nlohmann::ordered_json j;
  j["name"] = d.name;
  j["conditions"] = d.conditions;
  nlohmann::ordered_json paper = nlohmann::ordered_json::object();
  for (const auto& [name, count] : d.paper)
    paper[name] = {{"successes", count.successes}, {"trials", count.trials}};
  j["paper"] = paper;
  if (!d.sweep_axis.empty()) {
    j["sweep_axis"] = d.sweep_axis;
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    for (const auto& name : d.conditions) values[name] = d.sweep_values.at(name);
    j["sweep_values"] = values;
  }
  // Absent without baselines, so that other studies' study.json stays as it was.
  if (!d.baselines.empty()) j["baselines"] = d.baselines;
  j["study_file"] = d.study_file;
  j["trials"] = d.trials;
  j["shard"] = d.shard;
  if (!d.build.is_null()) j["build"] = d.build;
  if (!d.corridors.empty()) {
    nlohmann::ordered_json corridors = nlohmann::ordered_json::object();
    for (const auto& [name, e] : d.corridors)
      corridors[name] = {{"exit_x_m", e.exit_x_m}, {"walls_end_x_m", e.walls_end_x_m}};
    j["corridors"] = corridors;
  }
  return j.dump(2) + "\n";
}

StudyDescription readStudyJson(const fs::path& path) {
  std::string text;
  try {
    text = io::readFile(path.string());
  } catch (const io::IoError& e) {
    if (!e.missing()) throw;
    throw std::runtime_error(path.string() + ": cannot read (is this a study output folder?)");
  }
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object())
    throw std::runtime_error(path.string() + ": not valid JSON");
  StudyDescription d;
  try {
    d.name = j.at("name").get<std::string>();
    d.conditions = j.at("conditions").get<std::vector<std::string>>();
    for (const auto& [name, count] : j.at("paper").items())
      d.paper[name] = {count.at("successes").get<int>(), count.at("trials").get<int>()};
    // Absent in the study.json of a study without a sweep.
    if (j.contains("sweep_axis")) {
      d.sweep_axis = j.at("sweep_axis").get<std::string>();
      for (const auto& [name, value] : j.at("sweep_values").items())
        d.sweep_values[name] = value.get<double>();
    }
    if (j.contains("baselines")) {
      d.baselines = j.at("baselines").get<std::map<std::string, std::string>>();
    }
    d.study_file = j.value("study_file", "");
    d.trials = j.value("trials", 0);
    d.shard = j.value("shard", "0/1");
    if (j.contains("build")) d.build = j.at("build");
    if (j.contains("corridors")) {
      for (const auto& [name, e] : j.at("corridors").items())
        d.corridors[name] = {e.at("exit_x_m").get<double>(), e.at("walls_end_x_m").get<double>()};
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not a study.json (" + e.what() + ")");
  }
  return d;
}

std::vector<ConditionSummary> summariseStudy(const StudyDescription& d,
                                             const std::vector<TrialRecord>& records) {
  return summarise(records, d.conditions, d.paper, d.sweep_values, d.baselines);
}

void writeStudyRecords(const fs::path& dir, const StudyDescription& d,
                       const std::vector<TrialRecord>& records) {
  std::string lines;
  for (const auto& r : records) lines += toJsonLine(r) + "\n";
  io::writeFileAtomically((dir / "trials.jsonl").string(), lines);
  io::writeFileAtomically((dir / "summary.csv").string(), summaryCsv(summariseStudy(d, records)));
  io::writeFileAtomically((dir / "study.json").string(), studyJson(d));
}

void writeStudyReport(const fs::path& dir, const StudyDescription& d,
                      const std::vector<TrialRecord>& records,
                      const std::vector<std::string>& report_lines) {
  io::writeFileAtomically(
      (dir / "report.md").string(),
      reportMarkdown(d.name, summariseStudy(d, records), report_lines, d.sweep_axis,
                     failedStopsMarkdown(records, d.conditions, d.corridors)));
}

void writeStudyResults(const fs::path& dir, const StudyDescription& d,
                       const std::vector<TrialRecord>& records,
                       const std::vector<std::string>& report_lines) {
  writeStudyRecords(dir, d, records);
  writeStudyReport(dir, d, records, report_lines);
}

StudyFolder::StudyFolder(fs::path dir, StudyDescription description, bool append_to_journal)
    : dir_(std::move(dir)),
      description_(std::move(description)),
      journal_((dir_ / kJournal).string(), append_to_journal) {}

StudyFolder StudyFolder::create(const fs::path& dir, StudyDescription description) {
  // study.json first, so that a run killed at any moment can be resumed.
  io::writeFileAtomically((dir / "study.json").string(), studyJson(description));
  return StudyFolder(dir, std::move(description), false);
}

StudyFolder StudyFolder::resume(const fs::path& dir) {
  StudyDescription before = readStudyJson(dir / "study.json");
  if (before.shard == "merged" || before.study_file.empty()) {
    throw std::runtime_error(dir.string() +
                             ": this folder was merged from shards; resume each shard's folder "
                             "instead");
  }
  const std::string here = arithmeticClassOf(buildIdentityJson());
  if (arithmeticClassOf(before.build) != here) {
    throw std::runtime_error(dir.string() + ": its trials were computed in the arithmetic class " +
                             arithmeticClassOf(before.build) + ", this machine's is " + here +
                             "; the rest would not be the same study");
  }
  return StudyFolder(dir, std::move(before), true);
}

std::vector<TrialRecord> StudyFolder::finishedTrials(const spec::StudySpec& study,
                                                     std::ostream& notes) const {
  std::vector<TrialRecord> all;
  try {
    all = readTrialsJsonl((dir_ / "trials.jsonl").string());
  } catch (const io::IoError& e) {
    if (!e.missing()) throw;  // none yet: the study stopped before its results
  }
  // The journal is there: opening the folder made it.
  bool dropped = false;
  for (auto& r : readTrialsJournal((dir_ / kJournal).string(), dropped))
    all.push_back(std::move(r));
  if (dropped || journal_.cutTornRecord())
    notes << "ignored the last journal line, cut short when the run was stopped\n";
  const auto [shard, shards] = parseShard(description_.shard);
  std::vector<std::string> order;
  for (const auto& c : study.conditions) order.push_back(c.name);
  const std::set<std::string> names(order.begin(), order.end());
  std::map<std::pair<std::string, int>, TrialRecord> unique;
  for (auto& r : all) {
    if (names.count(r.condition) == 0 || r.trial < 0 || r.trial >= study.trials ||
        !shardOwns(r.trial, shard, shards) ||
        r.seed != trialSeed(study.seed, r.condition, r.trial)) {
      throw std::runtime_error((dir_ / "trials.jsonl").string() + ": trial " + r.condition + " #" +
                               std::to_string(r.trial) +
                               " does not belong to this study (was the study file changed?)");
    }
    unique[{r.condition, r.trial}] = std::move(r);  // the journal repeats what trials.jsonl has
  }
  std::vector<TrialRecord> records;
  for (auto& [key, r] : unique) records.push_back(std::move(r));
  return mergeTrials({records}, order);
}

void StudyFolder::append(const TrialRecord& record) { journal_.append(toJsonLine(record) + '\n'); }

void StudyFolder::finish() {
  journal_.close();
  std::error_code ec;
  fs::remove(dir_ / kJournal, ec);
  if (ec) {
    throw io::IoError((dir_ / kJournal).string(), "cannot remove the journal", ec.value(),
                      ec.message());
  }
}

MergedShards readShards(const std::vector<fs::path>& dirs) {
  MergedShards merged;
  std::vector<std::vector<TrialRecord>> shards;
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const StudyDescription d = readStudyJson(dirs[i] / "study.json");
    if (i == 0) {
      merged.description = d;
      merged.description.shard = "merged";
    } else if (d.name != merged.description.name || d.conditions != merged.description.conditions ||
               d.sweep_axis != merged.description.sweep_axis ||
               d.sweep_values != merged.description.sweep_values ||
               d.baselines != merged.description.baselines) {
      throw std::runtime_error(dirs[i].string() + ": comes from another study than " +
                               dirs[0].string());
    } else if (arithmeticClassOf(d.build) != arithmeticClassOf(merged.description.build)) {
      throw std::runtime_error(dirs[i].string() + ": computed in the arithmetic class " +
                               arithmeticClassOf(d.build) + ", " + dirs[0].string() + " in " +
                               arithmeticClassOf(merged.description.build) +
                               "; their trials are not of one study");
    }
    shards.push_back(readTrialsJsonl((dirs[i] / "trials.jsonl").string()));
  }
  merged.trials = mergeTrials(shards, merged.description.conditions);
  return merged;
}

}  // namespace corridor::sim::experiment
