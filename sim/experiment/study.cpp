#include "sim/experiment/study.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

#include "sensors/seed_mixing.h"
#include "sim/experiment/study_merge.h"
#include "sim/experiment/trial.h"

namespace corridor::sim::experiment {

std::uint64_t trialSeed(std::uint64_t study_seed, const std::string& condition, int index) {
  const std::uint64_t condition_key = sensors::deriveStreamKey(study_seed, condition.c_str());
  // Draw index + 1 of the condition's stream (draw 0 has never been used).
  return sensors::streamBits(condition_key, static_cast<std::uint64_t>(index + 1));
}

spec::ScenarioSpec trialScenario(const spec::StudySpec& study,
                                 const spec::StudyCondition& condition, int index) {
  spec::ScenarioSpec scenario = condition.scenario;
  if (study.worlds.empty()) return scenario;
  const spec::WorldSpec& world =
      study.worlds[static_cast<std::size_t>(index) % study.worlds.size()];
  // Keep the start's distance to the followed wall; tell the robot this corridor's width (TD_o).
  const double old_half = 0.5 * scenario.world.corridor.width_m;
  const double new_half = 0.5 * world.corridor.width_m;
  const bool right = scenario.navigation.follow_wall.side == nav::WallSide::kRight;
  scenario.start.y_m = right ? -new_half + (scenario.start.y_m + old_half)
                             : new_half - (old_half - scenario.start.y_m);
  scenario.start.x_m = std::max(scenario.start.x_m, 0.0);
  scenario.navigation.follow_wall.corridor_width_m = world.corridor.width_m;
  scenario.world = world;
  // A sun placed by place and time stands where this world's bearing puts it.
  spec::turnSunToWorld(scenario);
  return scenario;
}

TrialRecord runStudyJob(const spec::StudySpec& study, const StudyJob& job,
                        const StudyRunOptions& options) {
  const spec::ScenarioSpec scenario = trialScenario(study, *job.condition, job.index);
  const ControllerCatalogue paper_only;
  const ControllerCatalogue& catalogue =
      options.controllers != nullptr ? *options.controllers : paper_only;
  Trial trial(scenario, job.seed, catalogue.make(scenario), job.condition->name, job.index);
  return trial.run();
}

namespace {

// Runs `jobs` on options.threads threads of this process (see runJobsInProcesses).
void runJobsInThreads(const spec::StudySpec& study, const std::vector<StudyJob>& jobs,
                      const StudyRunOptions& options, std::vector<TrialRecord>& records,
                      std::vector<char>& ran);

}  // namespace

std::vector<TrialRecord> runStudy(const spec::StudySpec& study, const StudyRunOptions& options) {
  // Every trial and its seed is fixed here, on the calling thread, before any runs.
  std::vector<StudyJob> jobs;
  for (const auto& condition : study.conditions) {
    for (int i = 0; i < study.trials; ++i) {
      if (!shardOwns(i, options.shard, options.shards)) continue;
      if (options.skip && options.skip(condition.name, i)) continue;
      jobs.push_back({&condition, i, trialSeed(study.seed, condition.name, i)});
    }
  }
  std::vector<TrialRecord> records(jobs.size());
  std::vector<char> ran(jobs.size(), 0);
  if (options.processes) {
    runJobsInProcesses(study, jobs, options, records, ran);
  } else {
    runJobsInThreads(study, jobs, options, records, ran);
  }
  std::vector<TrialRecord> finished;  // jobs were listed in canonical order
  finished.reserve(records.size());
  for (std::size_t j = 0; j < records.size(); ++j) {
    if (ran[j] != 0) finished.push_back(std::move(records[j]));
  }
  return finished;
}

namespace {

void runJobsInThreads(const spec::StudySpec& study, const std::vector<StudyJob>& jobs,
                      const StudyRunOptions& options, std::vector<TrialRecord>& records,
                      std::vector<char>& ran) {
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  // The first exception of any worker (a trial's or the progress callback's, such as a journal
  // that cannot be written): no further trial starts, and it is thrown once all have joined.
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  auto stopped = [&] { return failed.load() || (options.stop != nullptr && options.stop->load()); };
  auto runJob = [&](std::size_t j) {
    const auto start = std::chrono::steady_clock::now();
    records[j] = runStudyJob(study, jobs[j], options);
    ran[j] = 1;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (options.progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(records[j], seconds);
    }
  };
  auto worker = [&] {
    for (std::size_t j = next++; j < jobs.size() && !stopped(); j = next++) {
      try {
        runJob(j);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        if (!failure) failure = std::current_exception();
        failed.store(true);
      }
    }
  };
  std::vector<std::thread> pool;
  const int extra = std::max(0, std::min<int>(options.threads, static_cast<int>(jobs.size())) - 1);
  try {
    for (int t = 0; t < extra; ++t) pool.emplace_back(worker);
  } catch (const std::system_error&) {  // fewer threads than asked: the study runs on those
  }
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

std::vector<TrialRecord> runStudy(const spec::StudySpec& study, int threads, int shard, int shards,
                                  const std::function<void(const TrialRecord&, double)>& progress) {
  StudyRunOptions options;
  options.threads = threads;
  options.shard = shard;
  options.shards = shards;
  options.progress = progress;
  return runStudy(study, options);
}

}  // namespace corridor::sim::experiment
