#include "tools/trial_selection.h"

#include "sim/experiment/study.h"
#include "sim/spec/spec_error.h"
#include "sim/spec/spec_file.h"
#include "sim/spec/study_spec.h"

namespace corridor::tools {

namespace {

// The study's trial of `condition` whose derived seed is `seed`.
std::optional<TrialSelection> selectStudyTrial(const std::string& command,
                                               const sim::spec::StudySpec& study,
                                               const std::string& condition,
                                               std::optional<std::uint64_t> seed,
                                               std::ostream& errors) {
  if (condition.empty() || !seed) {
    errors << "corridor-sim: " << command
           << ": a study file needs --condition NAME and --seed S (as recorded in its "
              "trials.jsonl)\n";
    return std::nullopt;
  }
  const sim::spec::StudyCondition* chosen = nullptr;
  for (const auto& c : study.conditions) chosen = c.name == condition ? &c : chosen;
  if (chosen == nullptr) {
    std::string names;
    for (const auto& c : study.conditions) names += (names.empty() ? "" : ", ") + c.name;
    errors << "corridor-sim: --condition " << condition
           << ": the study has no such condition (it has " << names << ")\n";
    return std::nullopt;
  }
  for (int i = 0; i < study.trials; ++i) {
    if (sim::experiment::trialSeed(study.seed, chosen->name, i) == *seed) {
      return TrialSelection{sim::experiment::trialScenario(study, *chosen, i), *seed, chosen->name,
                            i};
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
    const sim::spec::SpecKind kind = sim::spec::validateSpecFile(file);
    if (kind == sim::spec::SpecKind::kStudy) {
      return selectStudyTrial(command, sim::spec::loadStudySpec(file), condition, seed, errors);
    }
    if (kind != sim::spec::SpecKind::kScenario) {
      errors << "corridor-sim: " << command << ": " << file
             << ": expected a scenario or a study file, got a " << sim::spec::specKindName(kind)
             << " file\n";
      return std::nullopt;
    }
    if (!condition.empty()) {
      errors << "corridor-sim: --condition " << condition << ": only a study file has conditions; "
             << file << " is a scenario\n";
      return std::nullopt;
    }
    TrialSelection selection;
    selection.scenario = sim::spec::loadScenarioSpec(file);
    selection.seed = seed.value_or(selection.scenario.seed);
    return selection;
  } catch (const sim::spec::SpecError& e) {
    errors << e.what() << '\n';
    return std::nullopt;
  }
}

}  // namespace corridor::tools
