// Speed of the closed loop: a whole trial of the paper's scenario on one core, as a real-time
// factor (simulated seconds per wall second).
#include <benchmark/benchmark.h>

#include <string>

#include "sim/experiment/trial.h"
#include "sim/spec/scenario_spec.h"

namespace {

const std::string kSourceDir = CORRIDOR_SOURCE_DIR;

void BM_Trial(benchmark::State& state, corridor::sensors::KinectResolution resolution) {
  corridor::sim::spec::ScenarioSpec scenario =
      corridor::sim::spec::loadScenarioSpec(kSourceDir + "/scenarios/paper_trial.yaml");
  scenario.kinect.resolution = resolution;
  scenario.success.time_limit_s = 10.0;  // a trial's first 10 s at most: the cost is per second
  double simulated_s = 0.0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    corridor::sim::experiment::Trial trial(scenario, seed++);
    simulated_s += trial.run().time_s;
  }
  state.counters["rtf"] = benchmark::Counter(simulated_s, benchmark::Counter::kIsRate);
}

using corridor::sensors::KinectResolution;
BENCHMARK_CAPTURE(BM_Trial, vga30, KinectResolution::kVga)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);
BENCHMARK_CAPTURE(BM_Trial, qvga30, KinectResolution::kQvga)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
