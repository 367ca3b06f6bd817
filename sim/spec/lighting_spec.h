#pragma once

#include <string>

#include "sensors/lighting.h"

namespace corridor::sim::spec {

/// Reads a lighting file (`scenarios/lighting/*.yaml`); throws SpecError.
sensors::Lighting loadLighting(const std::string& path);

/// Same as loadLighting, from text, naming it `file_name` in messages.
sensors::Lighting parseLighting(const std::string& text, const std::string& file_name);

}  // namespace corridor::sim::spec
