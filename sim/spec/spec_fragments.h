#pragma once
// Internal to corridor_sim: pieces of YAML reading that scenario and study files share.

#include <string>

#include "sensors/kinect.h"
#include "sensors/lighting.h"
#include "sim/spec/scenario_spec.h"
#include "sim/spec/yaml_reader.h"

namespace corridor::sim::spec {

/// The file `node` names, relative to the file `node` is in; fails at `node` unless it exists.
std::string namedFile(const yaml::NodeRef& node);

/// Loads the lighting file `node` names into the scenario (its name, its light in the scenario's
/// world and, for a sun placed by place and time, its compass azimuth).
void readLighting(const yaml::NodeRef& node, ScenarioSpec& scenario);

/// Applies a `lighting_overrides` mapping (ambient and sun irradiance, sun azimuth and elevation)
/// to the scenario's lighting; an azimuth given here is the world's, whatever the file placed.
void readLightingOverrides(const yaml::NodeRef& node, ScenarioSpec& scenario);

/// Applies a `navigation` mapping (the scenario file's keys) to `scenario.navigation`, then checks
/// that the result suits the scenario's robot (speed limit) and corridor (room for the wall gap).
void readNavigationOverrides(const yaml::NodeRef& node, ScenarioSpec& scenario);

/// Applies a `kinect` mapping (resolution, rate_hz, threads, range limits, fault switches) and
/// checks the result.
void readKinectOverrides(const yaml::NodeRef& node, sensors::KinectParams& kinect);

/// Reads a `controller` value (`paper`, `{python: FILE.py, class: NAME, params, budget_s}` or
/// `{cpp: NAME, params, budget_s}`), remembering where it was written.
void readController(const yaml::NodeRef& node, ControllerSpec& controller);

/// Reads `[min, max]` in degrees (min <= max, each within `bounds_deg`) as radians.
UniformRange readDegreeRange(const yaml::NodeRef& node, yaml::Bounds bounds_deg);

}  // namespace corridor::sim::spec
