#include "sim/experiment/trial_outcome.h"

#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace corridor::sim {
namespace {

using experiment::TrialOutcome;

TEST(TrialOutcome, NamesAreTheTextTheRecordsHaveAlwaysHeld) {
  // trials.jsonl and report.md of earlier runs hold these strings: they must not move.
  const std::vector<std::pair<TrialOutcome, std::string>> expected = {
      {TrialOutcome::kRunning, "running"},
      {TrialOutcome::kSuccess, "success"},
      {TrialOutcome::kCollision, "collision"},
      {TrialOutcome::kTimeout, "timeout"},
      {TrialOutcome::kStuck, "stuck"},
      {TrialOutcome::kTipped, "tipped"},
      {TrialOutcome::kNumericalError, "numerical_error"},
      {TrialOutcome::kControllerError, "controller_error"}};
  ASSERT_EQ(expected.size(), experiment::kTrialOutcomes.size());
  for (const auto& [outcome, text] : expected) EXPECT_EQ(experiment::name(outcome), text);
}

TEST(TrialOutcome, ParseInvertsName) {
  for (const TrialOutcome outcome : experiment::kTrialOutcomes) {
    EXPECT_EQ(experiment::parseTrialOutcome(experiment::name(outcome)), outcome)
        << experiment::name(outcome);
  }
}

TEST(TrialOutcome, ParseRejectsUnknownText) {
  // lost_walls was documented once but never produced; it is not an outcome.
  for (const char* text : {"", "lost_walls", "Success", "SUCCESS", " success", "success ",
                           "numerical error", "invalid", "succes"}) {
    EXPECT_EQ(experiment::parseTrialOutcome(text), std::nullopt) << '"' << text << '"';
  }
}

TEST(TrialOutcome, TheListHoldsEachEnumeratorOnceInOrder) {
  std::set<std::string_view> names;
  for (std::size_t i = 0; i < experiment::kTrialOutcomes.size(); ++i) {
    EXPECT_EQ(experiment::kTrialOutcomes[i], static_cast<TrialOutcome>(i));
    names.insert(experiment::name(experiment::kTrialOutcomes[i]));
  }
  EXPECT_EQ(names.size(), experiment::kTrialOutcomes.size());  // no two share a name
}

TEST(TrialOutcome, PrintsItsName) {
  std::ostringstream out;
  out << TrialOutcome::kNumericalError << ' ' << TrialOutcome::kSuccess;
  EXPECT_EQ(out.str(), "numerical_error success");
}

TEST(TrialOutcome, CountsIterateAlphabeticallyByName) {
  // The order of declaration is not alphabetical; reports list reasons as the strings sorted.
  experiment::TrialOutcomeCounts counts;
  for (const TrialOutcome outcome :
       {TrialOutcome::kTipped, TrialOutcome::kNumericalError, TrialOutcome::kTimeout,
        TrialOutcome::kCollision, TrialOutcome::kStuck, TrialOutcome::kSuccess,
        TrialOutcome::kRunning}) {
    ++counts[outcome];
  }
  std::vector<std::string_view> order;
  for (const auto& [outcome, count] : counts) order.push_back(experiment::name(outcome));
  EXPECT_EQ(order, (std::vector<std::string_view>{"collision", "numerical_error", "running",
                                                  "stuck", "success", "timeout", "tipped"}));
}

}  // namespace
}  // namespace corridor::sim
