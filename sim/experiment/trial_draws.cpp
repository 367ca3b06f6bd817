#include "sim/experiment/trial_draws.h"

#include <algorithm>
#include <cmath>

#include "sensors/seed_mixing.h"
#include "sim/geometry/solar_position.h"

namespace corridor::sim::experiment {

namespace {

// Uniform draws that are a pure function of a stream key and a counter (the same on every
// platform, unlike std::uniform_real_distribution).
class UniformStream {
 public:
  explicit UniformStream(std::uint64_t key) : key_(key) {}
  // The top 53 bits as a double in [0, 1), scaled to [lo, hi).
  double uniform(double lo, double hi) {
    const std::uint64_t bits = sensors::streamBits(key_, ++counter_);
    return lo + (hi - lo) * static_cast<double>(bits >> 11) * 0x1.0p-53;
  }
  // U(-half_width, half_width); a width of zero takes no draw, so that a scenario without this
  // jitter leaves the numbers after it where they were.
  double symmetric(double half_width) {
    return half_width > 0.0 ? uniform(-half_width, half_width) : 0.0;
  }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

}  // namespace

TrialDraws drawTrial(const spec::ScenarioSpec& scenario, std::uint64_t trial_seed) {
  UniformStream stream(sensors::deriveStreamKey(trial_seed, "scenario"));
  const spec::RandomisationSpec& r = scenario.randomise;
  const spec::WorldSpec& world = scenario.world;
  TrialDraws draws;
  // A box's half diagonal bounds it whatever its yaw: that circle is kept inside the free floor.
  const double half_free = 0.5 * world.corridor.width_m - world.skirting.thickness_m;
  draws.boxes.reserve(world.boxes.size());
  for (const auto& box : world.boxes) {
    const double reach = 0.5 * std::hypot(box.size_m[0], box.size_m[1]);
    BoxPlacement& place = draws.boxes.emplace_back();
    place.x_m = std::clamp(box.x_m + stream.symmetric(r.box_jitter_m), reach,
                           world.corridor.length_m - reach);
    const double y_limit = std::max(0.0, half_free - reach);
    place.y_m = std::clamp(box.y_m + stream.symmetric(r.box_jitter_m), -y_limit, y_limit);
  }
  draws.start = scenario.start;
  draws.start.x_m += stream.symmetric(r.start_x_jitter_m);
  draws.start.y_m += stream.symmetric(r.start_y_jitter_m);
  draws.start.yaw_rad += stream.symmetric(r.heading_jitter_rad);
  if (r.sun_azimuth) {
    draws.sun_azimuth_rad = stream.uniform(r.sun_azimuth_rad.min, r.sun_azimuth_rad.max);
  }
  if (r.sun_elevation) {
    draws.sun_elevation_rad = stream.uniform(r.sun_elevation_rad.min, r.sun_elevation_rad.max);
  }
  return draws;
}

sensors::Lighting trialLighting(const spec::ScenarioSpec& scenario, const TrialDraws& draws) {
  sensors::Lighting lighting = scenario.lighting;
  if (draws.sun_azimuth_rad) {
    lighting.sun_azimuth_rad =
        scenario.randomise.sun_azimuth_compass
            ? geometry::worldAzimuthRad(scenario.world.bearing_rad, *draws.sun_azimuth_rad)
            : *draws.sun_azimuth_rad;
  }
  if (draws.sun_elevation_rad) lighting.sun_elevation_rad = *draws.sun_elevation_rad;
  return lighting;
}

}  // namespace corridor::sim::experiment
