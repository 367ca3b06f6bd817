#include "sim/experiment/study_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/experiment/build_identity_json.h"
#include "sim/experiment/study.h"
#include "sim/experiment/trial_record_json.h"
#include "tests/support/scratch_folder.h"

namespace corridor::sim {
namespace {

namespace fs = std::filesystem;

using testing::readWholeFile;

// A study of two conditions, four trials each, and the records of its trials as a run would
// leave them (the seeds the study derives, nothing simulated).
class StudyFolderTest : public testing::ScratchFolderTest {
 protected:
  void SetUp() override {
    ScratchFolderTest::SetUp();
    study_.name = "folder_study";
    study_.trials = 4;
    study_.seed = 42;
    for (const char* name : {"day", "night"}) {
      spec::StudyCondition c;
      c.name = name;
      study_.conditions.push_back(c);
    }
  }
  experiment::TrialRecord record(const std::string& condition, int trial) const {
    experiment::TrialRecord r;
    r.condition = condition;
    r.trial = trial;
    r.seed = experiment::trialSeed(study_.seed, condition, trial);
    r.world = "w";
    r.outcome =
        trial % 2 == 0 ? experiment::TrialOutcome::kSuccess : experiment::TrialOutcome::kCollision;
    r.time_s = 1.0 + trial;
    return r;
  }

  experiment::StudyDescription description(const fs::path& folder, int shard = 0,
                                           int shards = 1) const {
    return experiment::describeStudy(study_, (folder / "study.yaml").string(), shard, shards);
  }

  spec::StudySpec study_;
};

TEST_F(StudyFolderTest, CreateWritesTheDescriptionFirstAndFinishReplacesTheJournal) {
  auto folder = experiment::StudyFolder::create(dir_, description(dir_));
  EXPECT_TRUE(fs::exists(dir_ / "study.json"));
  folder.append(record("day", 0));
  folder.append(record("night", 1));
  const std::string journal = readWholeFile(dir_ / experiment::StudyFolder::kJournal);
  EXPECT_EQ(journal, experiment::toJsonLine(record("day", 0)) + "\n" +
                         experiment::toJsonLine(record("night", 1)) + "\n");

  experiment::writeStudyResults(dir_, folder.description(), {record("day", 0), record("night", 1)},
                                {"extra line"});
  folder.finish();
  EXPECT_FALSE(fs::exists(dir_ / experiment::StudyFolder::kJournal));
  EXPECT_EQ(readWholeFile(dir_ / "trials.jsonl"), journal);
  EXPECT_NE(readWholeFile(dir_ / "report.md").find("extra line"), std::string::npos);
  EXPECT_NE(readWholeFile(dir_ / "summary.csv").find("day,1,1,"), std::string::npos);
  const auto read = experiment::readStudyJson(dir_ / "study.json");
  EXPECT_EQ(read.name, "folder_study");
  EXPECT_EQ(read.conditions, (std::vector<std::string>{"day", "night"}));
  EXPECT_EQ(read.trials, 4);
  EXPECT_EQ(read.shard, "0/1");
  EXPECT_EQ(experiment::arithmeticClassOf(read.build),
            experiment::arithmeticClassOf(experiment::buildIdentityJson()));
  EXPECT_EQ(experiment::studyJson(read), readWholeFile(dir_ / "study.json"));
}

TEST_F(StudyFolderTest, ResumeFindsEveryFinishedTrialOnceInStudyOrder) {
  {
    auto folder = experiment::StudyFolder::create(dir_, description(dir_));
    experiment::writeStudyResults(dir_, folder.description(), {record("night", 0)}, {});
    folder.finish();
  }
  {
    // A second run, stopped: its journal repeats one trial of trials.jsonl and ends cut short.
    auto folder = experiment::StudyFolder::resume(dir_);
    folder.append(record("night", 0));
    folder.append(record("day", 3));
  }
  std::ofstream(dir_ / experiment::StudyFolder::kJournal, std::ios::app) << "{\"condition\": \"da";
  const auto folder = experiment::StudyFolder::resume(dir_);
  std::ostringstream notes;
  const auto finished = folder.finishedTrials(study_, notes);
  ASSERT_EQ(finished.size(), 2u);
  EXPECT_EQ(finished[0].condition, "day");
  EXPECT_EQ(finished[0].trial, 3);
  EXPECT_EQ(finished[1].condition, "night");
  EXPECT_NE(notes.str().find("ignored the last journal line"), std::string::npos);
}

TEST_F(StudyFolderTest, ResumeRefusesTrialsOfAnotherStudy) {
  auto folder = experiment::StudyFolder::create(dir_, description(dir_));
  auto foreign = record("day", 1);
  foreign.seed += 1;  // what a changed study seed gives
  folder.append(foreign);
  std::ostringstream notes;
  EXPECT_THROW((void)folder.finishedTrials(study_, notes), std::runtime_error);

  const fs::path other = dir_ / "other";
  fs::create_directories(other);
  auto second = experiment::StudyFolder::create(other, description(other));
  second.append(record("day", 3));
  EXPECT_EQ(second.finishedTrials(study_, notes).size(), 1u);
  study_.trials = 3;  // a study file changed to fewer trials: #3 is no longer one of them
  EXPECT_THROW((void)second.finishedTrials(study_, notes), std::runtime_error);
}

TEST_F(StudyFolderTest, ResumeRefusesAMergedFolderAndAnotherArithmeticClass) {
  auto merged = description(dir_);
  merged.shard = "merged";
  experiment::writeStudyResults(dir_, merged, {}, {});
  EXPECT_THROW((void)experiment::StudyFolder::resume(dir_), std::runtime_error);

  auto other = description(dir_);
  other.build["arithmetic_class"] = "x86-64-v9";
  experiment::writeStudyResults(dir_, other, {}, {});
  try {
    (void)experiment::StudyFolder::resume(dir_);
    FAIL() << "resumed a folder of another arithmetic class";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x86-64-v9"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)experiment::StudyFolder::resume(dir_ / "missing"), std::runtime_error);
}

TEST_F(StudyFolderTest, ShardsMergeIntoTheUnshardedOrder) {
  std::vector<fs::path> shards;
  for (int k = 0; k < 2; ++k) {
    shards.push_back(dir_ / ("shard-" + std::to_string(k)));
    fs::create_directories(shards.back());
    std::vector<experiment::TrialRecord> records;
    for (const auto& c : study_.conditions)
      for (int i = k; i < study_.trials; i += 2) records.push_back(record(c.name, i));
    experiment::writeStudyResults(shards.back(), description(shards.back(), k, 2), records, {});
  }
  const auto merged = experiment::readShards(shards);
  EXPECT_EQ(merged.description.shard, "merged");
  ASSERT_EQ(merged.trials.size(), 8u);
  for (std::size_t i = 0; i < merged.trials.size(); ++i) {
    EXPECT_EQ(merged.trials[i].condition, i < 4 ? "day" : "night");
    EXPECT_EQ(merged.trials[i].trial, static_cast<int>(i % 4));
  }
  EXPECT_THROW((void)experiment::readShards({shards[0], shards[0]}), std::runtime_error);
}

TEST_F(StudyFolderTest, ShardsOfAnotherStudyOrArithmeticClassAreRefusedByName) {
  const fs::path a = dir_ / "a", b = dir_ / "b";
  fs::create_directories(a);
  fs::create_directories(b);
  experiment::writeStudyResults(a, description(a, 0, 2), {}, {});
  auto renamed = description(b, 1, 2);
  renamed.name = "another_study";
  experiment::writeStudyResults(b, renamed, {}, {});
  const auto messageOf = [&] {
    try {
      (void)experiment::readShards({a, b});
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("merged");
  };
  EXPECT_NE(messageOf().find(b.string() + ": comes from another study"), std::string::npos);
  auto other_class = description(b, 1, 2);
  other_class.build["arithmetic_class"] = "x86-64-v9";
  experiment::writeStudyResults(b, other_class, {}, {});
  EXPECT_NE(messageOf().find("arithmetic class x86-64-v9"), std::string::npos);
}

}  // namespace
}  // namespace corridor::sim
