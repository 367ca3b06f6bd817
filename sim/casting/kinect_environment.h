#pragma once

#include <string>
#include <vector>

#include "sensors/kinect.h"
#include "sim/physics/world.h"
#include "sim/spec/lighting_spec.h"  // loadLighting, for the callers that pair it with the environment

namespace corridor::sim::casting {

/// In-band (830 nm) reflectance of each kind of surface. Estimates for typical office materials:
/// white wall paint about 0.8, dark skirting 0.25, grey vinyl floor 0.35, cardboard 0.55.
float infraredReflectance(physics::SolidKind kind);

/// The window openings of a world, on the outer faces of their walls.
std::vector<sensors::WindowOpening> windowOpenings(const spec::WorldSpec& spec);

/// Everything the Kinect's light model needs from a world under `lighting`.
sensors::KinectEnvironment makeKinectEnvironment(const physics::World& world,
                                                 const sensors::Lighting& lighting);

}  // namespace corridor::sim::casting
