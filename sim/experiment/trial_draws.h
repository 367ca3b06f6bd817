#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "nav/pose2.h"
#include "sim/spec/scenario_spec.h"

namespace corridor::sim::experiment {

/// Where one box of the world stands in a trial.
struct BoxPlacement {
  double x_m = 0.0;  ///< centre of the footprint, along the corridor
  double y_m = 0.0;  ///< and across
};

/// Everything a trial draws at random when it is set up, each value already in the bounds the
/// trial uses it in. (The Kinect's noise is drawn frame by frame from its own stream of the seed.)
struct TrialDraws {
  /// One per box of the scenario's world, in its order: the box's place moved by U(-j, j) on each
  /// axis (j = randomise.box_jitter_m), then clamped so that the whole box stays between the
  /// corridor's ends and between its skirting boards.
  std::vector<BoxPlacement> boxes;
  /// The scenario's start moved by U(-j, j) along x, across y and in heading (each its own j).
  nav::Pose2 start;
  /// The sun's azimuth, drawn from randomise.sun_azimuth_rad when randomise.sun_azimuth is set;
  /// otherwise empty (the lighting keeps its own).
  std::optional<double> sun_azimuth_rad;
  /// The sun's elevation, likewise from randomise.sun_elevation_rad.
  std::optional<double> sun_elevation_rad;
};

/// The draws of the trial with seed `trial_seed` of `scenario`: a pure function of the two (no
/// state, no clock, the same bits on every platform). They come from the seed's "scenario" stream
/// in a fixed order: each box's x then y, the start's x, y and heading, the sun's azimuth, its
/// elevation; a jitter of zero, or a sun left alone, takes no number from the stream.
[[nodiscard]] TrialDraws drawTrial(const spec::ScenarioSpec& scenario, std::uint64_t trial_seed);

/// The scenario's lighting with the drawn sun: a compass azimuth (randomise.sun_azimuth_compass)
/// turned into the scenario's world by its bearing, a world azimuth taken as it is.
[[nodiscard]] sensors::Lighting trialLighting(const spec::ScenarioSpec& scenario,
                                              const TrialDraws& draws);

}  // namespace corridor::sim::experiment
