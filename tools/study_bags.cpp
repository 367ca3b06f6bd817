#include "tools/study_bags.h"

#include <stdexcept>

#include "sim/experiment/study.h"
#include "sim/experiment/trial.h"
#include "sim/experiment/trial_record_json.h"
#include "sim/rosbag/trial_bag.h"

namespace corridor::tools {

namespace {

// Condition names are single words without slashes (the study loader's rule): safe in a file name.
std::string bagName(const sim::experiment::TrialRecord& r) {
  return "bag_" + r.condition + "_" + std::to_string(r.trial) + ".bag";
}

const sim::spec::StudyCondition* conditionNamed(const sim::spec::StudySpec& study,
                                                const std::string& name) {
  for (const auto& c : study.conditions) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

}  // namespace

bool writeStudyBags(const sim::spec::StudySpec& study,
                    const std::vector<sim::experiment::TrialRecord>& records, StudyBags which,
                    int points_every, const std::filesystem::path& dir, std::ostream& out,
                    std::ostream& errors) {
  for (const auto& record : records) {
    const bool failed = record.outcome != sim::experiment::TrialOutcome::kSuccess;
    if (which == StudyBags::kNone || (which == StudyBags::kFailed && !failed)) continue;
    const sim::spec::StudyCondition* condition = conditionNamed(study, record.condition);
    if (condition == nullptr) {
      errors << "corridor-sim: --bags: the study has no condition '" << record.condition << "'\n";
      return false;
    }
    const std::string path = (dir / bagName(record)).string();
    sim::experiment::Trial trial(sim::experiment::trialScenario(study, *condition, record.trial),
                                 record.seed, record.condition, record.trial);
    try {
      const auto& replayed =
          sim::rosbag::runTrialIntoBag(trial, path, {.points_every = points_every});
      if (sim::experiment::toJsonLine(replayed) != sim::experiment::toJsonLine(record)) {
        std::filesystem::remove(path);
        errors << "corridor-sim: --bags: " << path
               << ": the replayed trial differs from the study's record\n";
        return false;
      }
    } catch (const std::runtime_error& e) {
      errors << "corridor-sim: --bags: " << e.what() << '\n';
      return false;
    }
    out << "wrote " << path << " (" << record.condition << " #" << record.trial << ", "
        << record.outcome << ")\n";
  }
  return true;
}

}  // namespace corridor::tools
