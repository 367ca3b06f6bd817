// Speed of the snapshots: a 1280x720 top view of the paper's corridor with 30 trajectories,
// rendered on OSMesa and written as PNG, as `corridor-sim study` draws one per condition.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/render/gl_canvas.h"
#include "sim/render/palette.h"
#include "sim/render/top_view.h"
#include "sim/spec/scenario_spec.h"
#include "sim/spec/world_spec.h"

namespace {

const std::string kSourceDir = CORRIDOR_SOURCE_DIR;

using corridor::sim::experiment::TrajectorySample;
using corridor::sim::render::TrajectoryOverlay;

// Thirty 60 s trajectories at 10 Hz weaving down the corridor, a few ending early in failure:
// the size of a condition of the paper's study.
std::vector<TrajectoryOverlay> studyTrajectories() {
  std::vector<TrajectoryOverlay> overlays;
  for (int k = 0; k < 30; ++k) {
    const bool failed = k % 7 == 3;
    TrajectoryOverlay o;
    o.colour = failed ? corridor::sim::render::palette::kCollision
                      : corridor::sim::render::palette::kSuccess;
    o.mark_end = failed;
    const int samples = failed ? 250 : 600;
    for (int i = 0; i < samples; ++i) {
      const double t = 0.1 * i;
      const double x = 1.0 + 13.0 * t / 60.0;
      const double y = -0.6 + 0.25 * std::sin(0.4 * x + 0.2 * k) + 0.01 * k;
      o.samples.push_back({t, x, y, 0.1 * std::cos(0.4 * x + 0.2 * k)});
    }
    overlays.push_back(std::move(o));
  }
  return overlays;
}

corridor::sim::render::TopViewOptions benchOptions() {
  corridor::sim::render::TopViewOptions options;
  options.width_px = 1280;
  options.height_px = 720;
  options.title = "BM_Snapshot/top720: 30 trajectories";
  options.footprint = corridor::sim::spec::FootprintSpec{};
  return options;
}

// The paper's corridor with its reference line, as both benchmarks draw it.
corridor::sim::render::Scene benchScene() {
  const corridor::sim::spec::ScenarioSpec scenario =
      corridor::sim::spec::loadScenarioSpec(kSourceDir + "/scenarios/paper_trial.yaml");
  corridor::sim::render::Scene scene =
      corridor::sim::render::sceneOfWorld(scenario.world, scenario.lighting);
  scene.reference_y_m = -0.65;
  return scene;
}

// The context is made once, as the study command makes one for all its pictures; each iteration
// renders the view, reads it back and writes the PNG.
void BM_Snapshot(benchmark::State& state) {
  const corridor::sim::render::Scene scene = benchScene();
  const auto trajectories = studyTrajectories();
  const auto options = benchOptions();
  const std::string path =
      (std::filesystem::temp_directory_path() / "corridor_bm_snapshot.png").string();
  corridor::sim::render::GlCanvas canvas;
  for (auto _ : state) {
    corridor::sim::render::renderTopView(canvas, scene, trajectories, options).writePng(path);
  }
  std::filesystem::remove(path);
}

BENCHMARK(BM_Snapshot)->Name("BM_Snapshot/top720")->Unit(benchmark::kMillisecond)->UseRealTime();

// The same once with a fresh context, as `corridor-sim snapshot` pays it: Mesa sets up its
// pipeline on the first picture.
void BM_SnapshotColdContext(benchmark::State& state) {
  const corridor::sim::render::Scene scene = benchScene();
  const auto trajectories = studyTrajectories();
  const auto options = benchOptions();
  const std::string path =
      (std::filesystem::temp_directory_path() / "corridor_bm_snapshot_cold.png").string();
  for (auto _ : state) {
    corridor::sim::render::GlCanvas canvas;
    corridor::sim::render::renderTopView(canvas, scene, trajectories, options).writePng(path);
  }
  std::filesystem::remove(path);
}

BENCHMARK(BM_SnapshotColdContext)
    ->Name("BM_Snapshot/top720_cold_context")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
