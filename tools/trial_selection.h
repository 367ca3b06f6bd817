#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "sim/spec/scenario_spec.h"

namespace corridor::tools {

/// One trial as run, snapshot and frames build it: a scenario file's (its seed, or --seed), or
/// one of a study's, picked by --condition and the seed its trials.jsonl records, with the
/// study's per-trial changes (world, TD_o, start) exactly as the study ran it.
struct TrialSelection {
  sim::spec::ScenarioSpec scenario;
  std::uint64_t seed = 0;
  std::string condition;  ///< empty for a scenario file
  int index = 0;          ///< the trial's index within its condition
};

/// Loads `file` (a scenario or a study) and picks the trial. On bad input writes one line to
/// `errors` naming the file, --condition or --seed (`command` says which subcommand asked) and
/// returns nullopt.
std::optional<TrialSelection> selectTrial(const std::string& command, const std::string& file,
                                          const std::string& condition,
                                          std::optional<std::uint64_t> seed, std::ostream& errors);

}  // namespace corridor::tools
