#include "sim/render/trial_views.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

#include "sim/render/palette.h"
#include "sim/render/scene.h"

namespace corridor::sim::render {

namespace {

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string outcomeSoFar(const experiment::Trial& trial) {
  const experiment::TrialRecord& r = trial.record();
  if (!trial.finished()) return "running";
  const std::string cause(experiment::name(r.cause));
  return std::string(experiment::name(r.outcome)) +
         (r.collision_body.empty() ? "" : " with " + r.collision_body) +
         (cause.empty() ? "" : " (" + cause + ")");
}

std::string trialLabel(const experiment::Trial& trial) {
  return trial.record().world + ", seed " + std::to_string(trial.record().seed) + ", t " +
         fixed(trial.time(), 2) + " s";
}

}  // namespace

RgbImage trialTopView(GlCanvas& canvas, const experiment::Trial& trial, TopViewOptions options) {
  const Scene scene = sceneOfTrial(trial);
  TrajectoryOverlay overlay = overlayOf(trial.record());
  // The 10 Hz record stops up to 0.1 s short of now: end the line where the robot stands.
  const nav::Pose2 now = trial.robot().groundTruthPose();
  overlay.samples.push_back({trial.time(), now.x_m, now.y_m, now.yaw_rad});
  if (!trial.finished()) {
    overlay.colour = palette::kSuccess;
    overlay.mark_end = false;
  }
  if (options.title.empty()) options.title = trialLabel(trial) + ": " + outcomeSoFar(trial);
  return renderTopView(canvas, scene, {overlay}, options);
}

RgbImage trialChaseView(GlCanvas& canvas, const experiment::Trial& trial,
                        ChaseViewOptions options) {
  if (options.title.empty()) options.title = trialLabel(trial) + ": " + outcomeSoFar(trial);
  return renderChaseView(canvas, sceneOfTrial(trial), trial.record().trajectory, options);
}

const nav::Navigator& navigatorOrNone(const experiment::Trial& trial) {
  static const nav::Navigator kNeverStepped;
  return trial.navigator() != nullptr ? *trial.navigator() : kNeverStepped;
}

RgbImage trialFramePanel(GlCanvas& canvas, const experiment::Trial& trial,
                         FramePanelOptions options) {
  if (options.title.empty()) {
    options.title = trialLabel(trial) + ", frame at " + fixed(trial.lastFrame().stamp_s, 2) + " s";
  }
  const nav::Navigator& navigator = navigatorOrNone(trial);
  return renderFramePanel(
      canvas,
      {trial.lastFrame(), navigator.perception().result(), trial.navigation(), navigator.params()},
      options);
}

RgbImage conditionTopView(GlCanvas& canvas, const spec::StudySpec& study,
                          const spec::StudyCondition& condition,
                          const std::vector<experiment::TrialRecord>& records,
                          TopViewOptions options) {
  options.validate();
  // One band per world the condition's trials ran in, in the study's order: a trajectory is
  // only meaningful over its own corridor. Trial i runs in world i % worlds (trialScenario).
  const std::size_t world_count = std::max<std::size_t>(1, study.worlds.size());
  const int bands = static_cast<int>(std::min<std::size_t>(world_count, std::max(1, study.trials)));
  RgbImage image(options.width_px, options.height_px, palette::kBackground);
  for (int band = 0; band < bands; ++band) {
    // Constructing a trial draws its randomised start, boxes and sun without running it.
    const auto first = experiment::Trial::setUpOnly(
        experiment::trialScenario(study, condition, band),
        experiment::trialSeed(study.seed, condition.name, band), condition.name, band);
    Scene scene = sceneOfTrial(*first);
    scene.robot.reset();
    std::vector<TrajectoryOverlay> overlays;
    experiment::TrialOutcomeCounts outcomes;  // listed by name, as the legend shows them
    int trials = 0;
    for (const experiment::TrialRecord& r : records) {
      if (r.condition != condition.name || r.trial < 0 ||
          static_cast<std::size_t>(r.trial) % world_count != static_cast<std::size_t>(band)) {
        continue;
      }
      overlays.push_back(overlayOf(r));
      ++outcomes[r.outcome];
      ++trials;
    }
    // Failures last, so that their lines lie over the successes'.
    std::stable_partition(overlays.begin(), overlays.end(),
                          [](const TrajectoryOverlay& o) { return !o.mark_end; });
    TopViewOptions band_options = options;
    const int top = options.height_px * band / bands;
    band_options.height_px = options.height_px * (band + 1) / bands - top;
    if (!band_options.footprint) band_options.footprint = first->robot().spec().footprint;
    if (options.title.empty()) {
      band_options.title = study.name + ": " + condition.name + ", " + std::to_string(trials) +
                           (trials == 1 ? " trial in " : " trials in ") + scene.world.name;
    }
    if (options.legend.empty()) {
      for (const auto& [outcome, count] : outcomes) {
        band_options.legend.emplace_back(
            std::string(experiment::name(outcome)) + " " + std::to_string(count),
            outcomeColour(outcome));
      }
    }
    const RgbImage part = renderTopView(canvas, scene, overlays, band_options);
    const std::size_t row_bytes = static_cast<std::size_t>(options.width_px) * 3;
    std::copy(part.data().begin(), part.data().end(),
              image.data().begin() + static_cast<std::ptrdiff_t>(top * row_bytes));
  }
  return image;
}

std::string fileStem(const std::string& name) {
  std::string stem;
  for (const char c : name) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '-' || c == '_';
    stem += keep ? c : '_';
  }
  return stem.empty() ? "condition" : stem;
}

}  // namespace corridor::sim::render
