#include "sim/study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

#include "sensors/pixel_random.h"
#include "sim/kinect_environment.h"
#include "sim/spec_fragments.h"
#include "sim/study_merge.h"
#include "sim/trial.h"
#include "sim/yaml_reader.h"

namespace corridor::sim {

namespace {

using yaml::MapReader;
using yaml::NodeRef;

StudyCondition readCondition(const NodeRef& node, const ScenarioSpec& base) {
  MapReader map(node);
  StudyCondition c;
  c.name = map.string("name");
  if (c.name.empty() || c.name.find_first_of(" \t\n\"/,") != std::string::npos) {
    map.required("name").fail(
        "a condition name must be a non-empty word (no spaces, quotes, commas or slashes)");
  }
  c.scenario = base;
  if (auto lighting = map.optional("lighting")) {
    c.scenario.lighting = loadLighting(spec::namedFile(*lighting));
    c.scenario.lighting_name = std::filesystem::path(lighting->asString()).stem().string();
  }
  if (auto overrides = map.optional("lighting_overrides")) {
    spec::readLightingOverrides(*overrides, c.scenario.lighting);
  }
  if (auto sun = map.optional("sun_range")) {
    MapReader s(*sun);
    auto& r = c.scenario.randomise;
    if (auto az = s.optional("azimuth_deg")) {
      r.sun_azimuth = true;
      r.sun_azimuth_rad = spec::readDegreeRange(*az, {-360.0, 360.0});
    }
    if (auto el = s.optional("elevation_deg")) {
      r.sun_elevation = true;
      r.sun_elevation_rad = spec::readDegreeRange(*el, {0.0, 90.0});
    }
    s.rejectUnknownKeys();
  }
  if (auto navigation = map.optional("navigation")) {
    spec::readNavigationOverrides(*navigation, c.scenario);
  }
  if (auto sweep = map.optional("sweep_value")) c.sweep_value = sweep->asNumber();
  if (auto paper = map.optional("paper")) {
    MapReader p(*paper);
    c.paper.trials = p.required("trials").asInteger(1, 1000000);
    c.paper.successes = p.required("successes").asInteger(0, c.paper.trials);
    p.rejectUnknownKeys();
  }
  map.rejectUnknownKeys();
  return c;
}

StudySpec readStudy(const NodeRef& root) {
  MapReader map(root);
  if (!map.has("conditions") && map.has("world") && map.has("robot")) {
    root.fail(
        "this is a scenario file, not a study (a study names a 'scenario' and lists "
        "'conditions'); run it with 'corridor-sim run'");
  }
  StudySpec s;
  s.source_file = root.file();
  s.name = map.string("name");
  if (auto axis = map.optional("sweep_axis")) {
    s.sweep_axis = axis->asString();
    const bool printable = std::all_of(s.sweep_axis.begin(), s.sweep_axis.end(),
                                       [](char ch) { return ch >= ' ' && ch <= '~'; });
    if (s.sweep_axis.empty() || !printable) {
      axis->fail(
          "a sweep axis must be a non-empty label of printable ASCII (the plot's font has "
          "no other letters)");
    }
  }
  const ScenarioSpec base = loadScenarioSpec(spec::namedFile(map.required("scenario")));
  s.trials = map.required("trials").asInteger(1, 1000000);
  if (auto seed = map.optional("seed"))
    s.seed = static_cast<std::uint64_t>(seed->asInteger(0, 2147483647));
  if (auto worlds = map.optional("worlds")) {
    for (const NodeRef& w : worlds->elements())
      s.worlds.push_back(loadWorldSpec(spec::namedFile(w)));
  }
  const NodeRef conditions = map.required("conditions");
  for (const NodeRef& c : conditions.elements()) {
    s.conditions.push_back(readCondition(c, base));
    const StudyCondition& added = s.conditions.back();
    for (std::size_t k = 0; k + 1 < s.conditions.size(); ++k) {
      if (s.conditions[k].name == added.name) {
        MapReader(c).required("name").fail("the condition '" + added.name + "' is listed twice");
      }
    }
    // A sweep is all or nothing: a plot with some conditions missing would mislead.
    if (!s.sweep_axis.empty() && !added.sweep_value) {
      c.fail("the study has a sweep_axis, so every condition needs a sweep_value");
    }
    if (s.sweep_axis.empty() && added.sweep_value) {
      MapReader(c).required("sweep_value").fail("a sweep_value needs the study's sweep_axis");
    }
    for (std::size_t k = 0; added.sweep_value && k + 1 < s.conditions.size(); ++k) {
      if (s.conditions[k].sweep_value == added.sweep_value) {
        MapReader(c)
            .required("sweep_value")
            .fail("condition '" + s.conditions[k].name + "' has the same sweep_value");
      }
    }
  }
  if (s.conditions.empty()) conditions.fail("a study needs at least one condition");
  map.rejectUnknownKeys();
  return s;
}

}  // namespace

StudySpec loadStudySpec(const std::string& path) { return readStudy(NodeRef::loadFile(path)); }

std::uint64_t trialSeed(std::uint64_t study_seed, const std::string& condition, int index) {
  const std::uint64_t condition_key = sensors::deriveStreamKey(study_seed, condition.c_str());
  return sensors::PixelRandom::mix(condition_key +
                                   0x9e3779b97f4a7c15ULL * static_cast<std::uint64_t>(index + 1));
}

ScenarioSpec trialScenario(const StudySpec& study, const StudyCondition& condition, int index) {
  ScenarioSpec scenario = condition.scenario;
  if (study.worlds.empty()) return scenario;
  const WorldSpec& world = study.worlds[static_cast<std::size_t>(index) % study.worlds.size()];
  // Keep the start's distance to the followed wall; tell the robot this corridor's width (TD_o).
  const double old_half = 0.5 * scenario.world.corridor.width_m;
  const double new_half = 0.5 * world.corridor.width_m;
  const bool right = scenario.navigation.follow_wall.side == nav::WallSide::kRight;
  scenario.start.y_m = right ? -new_half + (scenario.start.y_m + old_half)
                             : new_half - (old_half - scenario.start.y_m);
  scenario.start.x_m = std::max(scenario.start.x_m, 0.0);
  scenario.navigation.follow_wall.corridor_width_m = world.corridor.width_m;
  scenario.world = world;
  return scenario;
}

std::vector<TrialRecord> runStudy(const StudySpec& study, const StudyRunOptions& options) {
  // Every trial and its seed is fixed here, on the calling thread, before any runs.
  struct Job {
    const StudyCondition* condition;
    int index;
    std::uint64_t seed;
  };
  std::vector<Job> jobs;
  for (const auto& condition : study.conditions) {
    for (int i = 0; i < study.trials; ++i) {
      if (!shardOwns(i, options.shard, options.shards)) continue;
      if (options.skip && options.skip(condition.name, i)) continue;
      jobs.push_back({&condition, i, trialSeed(study.seed, condition.name, i)});
    }
  }
  std::vector<TrialRecord> records(jobs.size());
  std::vector<char> ran(jobs.size(), 0);
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  auto stopped = [&] { return options.stop != nullptr && options.stop->load(); };
  auto worker = [&] {
    for (std::size_t j = next++; j < jobs.size() && !stopped(); j = next++) {
      const auto start = std::chrono::steady_clock::now();
      Trial trial(trialScenario(study, *jobs[j].condition, jobs[j].index), jobs[j].seed,
                  jobs[j].condition->name, jobs[j].index);
      records[j] = trial.run();
      ran[j] = 1;
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (options.progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(records[j], seconds);
      }
    }
  };
  std::vector<std::thread> pool;
  const int extra = std::max(0, std::min<int>(options.threads, static_cast<int>(jobs.size())) - 1);
  for (int t = 0; t < extra; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  std::vector<TrialRecord> finished;  // jobs were listed in canonical order
  finished.reserve(records.size());
  for (std::size_t j = 0; j < records.size(); ++j) {
    if (ran[j] != 0) finished.push_back(std::move(records[j]));
  }
  return finished;
}

std::vector<TrialRecord> runStudy(const StudySpec& study, int threads, int shard, int shards,
                                  const std::function<void(const TrialRecord&, double)>& progress) {
  StudyRunOptions options;
  options.threads = threads;
  options.shard = shard;
  options.shards = shards;
  options.progress = progress;
  return runStudy(study, options);
}

}  // namespace corridor::sim
