// Throughput of a study of a Python controller (examples/python/wall_follower.py) on one and two
// threads: on two, its trials run in two worker processes, so that Python's lock does not
// serialise them. The counter is trials per wall second.
#include <benchmark/benchmark.h>

#include <string>

#include "python/embedded_interpreter.h"
#include "sim/experiment/study.h"
#include "sim/spec/study_spec.h"

namespace {

const std::string kSourceDir = CORRIDOR_SOURCE_DIR;

void BM_PythonStudy(benchmark::State& state) {
  namespace experiment = corridor::sim::experiment;
  corridor::sim::spec::StudySpec study =
      corridor::sim::spec::loadStudySpec(kSourceDir + "/examples/python/wall_follower_study.yaml");
  std::erase_if(study.conditions, [](const auto& c) { return c.name != "wall_follower_daylight"; });
  study.trials = 6;
  for (auto& c : study.conditions) c.scenario.success.time_limit_s = 10.0;
  const experiment::ControllerCatalogue controllers = corridor::python::embeddedCatalogue();
  experiment::StudyRunOptions options;
  options.threads = static_cast<int>(state.range(0));
  options.controllers = &controllers;
  options.processes = options.threads > 1;
  options.fork_hooks = corridor::python::embeddedForkHooks();
  double trials = 0.0;
  for (auto _ : state) trials += static_cast<double>(experiment::runStudy(study, options).size());
  state.counters["trials_per_s"] = benchmark::Counter(trials, benchmark::Counter::kIsRate);
}

BENCHMARK(BM_PythonStudy)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace
