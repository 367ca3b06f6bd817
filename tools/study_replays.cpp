#include "tools/study_replays.h"
#include "tools/cli_controllers.h"

#include <stdexcept>

#include "sim/experiment/study.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/io/io_error.h"
#include "tools/cli_flags.h"
#include "tools/io_failure.h"

namespace corridor::tools {

namespace {

const sim::spec::StudyCondition* conditionNamed(const sim::spec::StudySpec& study,
                                                const std::string& name) {
  for (const auto& c : study.conditions) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace

ReplayChoice replayChoice(const std::string& name) {
  if (name == "failed") return ReplayChoice::kFailed;
  if (name == "all") return ReplayChoice::kAll;
  return ReplayChoice::kNone;
}

int replayStudyTrials(const sim::spec::StudySpec& study,
                      const std::vector<sim::experiment::TrialRecord>& records, ReplayChoice which,
                      const std::filesystem::path& dir, const std::string& prefix,
                      const std::string& extension, const std::string& flag,
                      const TrialRecorder& recorder, std::ostream& out, std::ostream& errors) {
  for (const auto& record : records) {
    const bool failed = record.outcome != sim::experiment::TrialOutcome::kSuccess;
    if (which == ReplayChoice::kNone || (which == ReplayChoice::kFailed && !failed)) continue;
    const sim::spec::StudyCondition* condition = conditionNamed(study, record.condition);
    if (condition == nullptr) {
      errors << "corridor-sim: " << flag << ": the study has no condition '" << record.condition
             << "'\n";
      return kBadInput;
    }
    // Condition names are single words without slashes (the study loader's rule).
    const std::string path = (dir / (prefix + "_" + record.condition + "_" +
                                     std::to_string(record.trial) + "." + extension))
                                 .string();
    const sim::spec::ScenarioSpec scenario =
        sim::experiment::trialScenario(study, *condition, record.trial);
    sim::experiment::Trial trial(scenario, record.seed, cliControllers().make(scenario),
                                 record.condition, record.trial);
    try {
      if (sim::experiment::toJsonLine(recorder(trial, path)) !=
          sim::experiment::toJsonLine(record)) {
        std::error_code ignored;  // the refusal below is the news, not a failed removal
        std::filesystem::remove(path, ignored);
        errors << "corridor-sim: " << flag << ": " << path
               << ": the replayed trial differs from the study's record\n";
        return kBadInput;
      }
    } catch (const sim::io::IoError& e) {
      return reportIoError("study: " + flag, e, errors);
    } catch (const std::runtime_error& e) {
      errors << "corridor-sim: " << flag << ": " << e.what() << '\n';
      return kBadInput;
    }
    out << "wrote " << path << " (" << record.condition << " #" << record.trial << ", "
        << record.outcome << ")\n";
  }
  return 0;
}

}  // namespace corridor::tools
