#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace corridor::sim::experiment {

/// This process's buildIdentity() as the "build" object of study.json, trial.json and
/// timing.json.
nlohmann::ordered_json buildIdentityJson();

/// The arithmetic class a "build" object records; "unrecorded" for results written before
/// builds were recorded.
std::string arithmeticClassOf(const nlohmann::ordered_json& build);

}  // namespace corridor::sim::experiment
