#include "tools/trial_selection.h"

#include "sim/spec_error.h"
#include "sim/spec_file.h"
#include "sim/study.h"
#include "sim/study_spec.h"

namespace corridor::tools {

namespace {

// The study's trial of `condition` whose derived seed is `seed`.
std::optional<TrialSelection> selectStudyTrial(const std::string& command,
                                               const sim::StudySpec& study,
                                               const std::string& condition,
                                               std::optional<std::uint64_t> seed,
                                               std::ostream& errors) {
  if (condition.empty() || !seed) {
    errors << "corridor-sim: " << command
           << ": a study file needs --condition NAME and --seed S (as recorded in its "
              "trials.jsonl)\n";
    return std::nullopt;
  }
  const sim::StudyCondition* chosen = nullptr;
  for (const auto& c : study.conditions) chosen = c.name == condition ? &c : chosen;
  if (chosen == nullptr) {
    std::string names;
    for (const auto& c : study.conditions) names += (names.empty() ? "" : ", ") + c.name;
    errors << "corridor-sim: --condition " << condition
           << ": the study has no such condition (it has " << names << ")\n";
    return std::nullopt;
  }
  for (int i = 0; i < study.trials; ++i) {
    if (sim::trialSeed(study.seed, chosen->name, i) == *seed) {
      return TrialSelection{sim::trialScenario(study, *chosen, i), *seed, chosen->name, i};
    }
  }
  errors << "corridor-sim: --seed: no trial of condition '" << chosen->name << "' has this seed\n";
  return std::nullopt;
}

}  // namespace

std::optional<TrialSelection> selectTrial(const std::string& command, const std::string& file,
                                          const std::string& condition,
                                          std::optional<std::uint64_t> seed, std::ostream& errors) {
  try {
    const sim::SpecKind kind = sim::validateSpecFile(file);
    if (kind == sim::SpecKind::kStudy) {
      return selectStudyTrial(command, sim::loadStudySpec(file), condition, seed, errors);
    }
    if (kind != sim::SpecKind::kScenario) {
      errors << "corridor-sim: " << command << ": " << file
             << ": expected a scenario or a study file, got a " << sim::specKindName(kind)
             << " file\n";
      return std::nullopt;
    }
    if (!condition.empty()) {
      errors << "corridor-sim: --condition " << condition << ": only a study file has conditions; "
             << file << " is a scenario\n";
      return std::nullopt;
    }
    TrialSelection selection;
    selection.scenario = sim::loadScenarioSpec(file);
    selection.seed = seed.value_or(selection.scenario.seed);
    return selection;
  } catch (const sim::SpecError& e) {
    errors << e.what() << '\n';
    return std::nullopt;
  }
}

}  // namespace corridor::tools
