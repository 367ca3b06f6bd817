#include "sim/experiment/study_merge.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace corridor::sim {
namespace {

experiment::TrialRecord trial(const std::string& condition, int index) {
  experiment::TrialRecord r;
  r.condition = condition;
  r.trial = index;
  r.seed = 1000 * static_cast<std::uint64_t>(condition.size()) + static_cast<std::uint64_t>(index);
  return r;
}

std::vector<std::pair<std::string, int>> keys(const std::vector<experiment::TrialRecord>& records) {
  std::vector<std::pair<std::string, int>> k;
  for (const auto& r : records) k.emplace_back(r.condition, r.trial);
  return k;
}

const std::vector<std::string> kOrder = {"night", "daylight"};  // not alphabetical on purpose

TEST(StudyMerge, ShardsMergeIntoTheUnshardedOrder) {
  // What an unsharded run writes: conditions in study order, trials by index.
  std::vector<experiment::TrialRecord> serial;
  for (const auto& c : kOrder) {
    for (int i = 0; i < 5; ++i) serial.push_back(trial(c, i));
  }
  // Three shards, each running its own trials in the same loop order.
  std::vector<std::vector<experiment::TrialRecord>> shards(3);
  for (const auto& r : serial) {
    for (int k = 0; k < 3; ++k) {
      if (experiment::shardOwns(r.trial, k, 3)) shards[k].push_back(r);
    }
  }
  // Shards arrive in any order.
  std::swap(shards[0], shards[2]);
  const auto merged = experiment::mergeTrials(shards, kOrder);
  EXPECT_EQ(keys(merged), keys(serial));
  for (std::size_t i = 0; i < merged.size(); ++i) EXPECT_EQ(merged[i].seed, serial[i].seed);
}

TEST(StudyMerge, EveryTrialHasExactlyOneShard) {
  for (int shards = 1; shards <= 5; ++shards) {
    for (int i = 0; i < 30; ++i) {
      int owners = 0;
      for (int k = 0; k < shards; ++k) owners += experiment::shardOwns(i, k, shards) ? 1 : 0;
      EXPECT_EQ(owners, 1) << i << " of " << shards;
    }
  }
  EXPECT_TRUE(experiment::shardOwns(7, 1, 3));
  EXPECT_FALSE(experiment::shardOwns(7, 0, 3));
}

TEST(StudyMerge, DuplicateTrialIsNamed) {
  try {
    (void)experiment::mergeTrials({{trial("night", 0), trial("night", 1)}, {trial("night", 1)}},
                                  kOrder);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("condition \"night\" trial 1"), std::string::npos)
        << e.what();
  }
}

TEST(StudyMerge, SameIndexInAnotherConditionIsNoDuplicate) {
  const auto merged =
      experiment::mergeTrials({{trial("daylight", 0)}, {trial("night", 0)}}, kOrder);
  EXPECT_EQ(keys(merged),
            (std::vector<std::pair<std::string, int>>{{"night", 0}, {"daylight", 0}}));
}

TEST(StudyMerge, UnknownConditionIsRejected) {
  EXPECT_THROW((void)experiment::mergeTrials({{trial("dusk", 0)}}, kOrder), std::runtime_error);
}

TEST(StudyMerge, NoShardsMergeToNothing) {
  EXPECT_TRUE(experiment::mergeTrials({}, kOrder).empty());
}

TEST(StudyMerge, ShardOwnsRejectsBadArguments) {
  EXPECT_THROW((void)experiment::shardOwns(0, 0, 0), std::invalid_argument);
  EXPECT_THROW((void)experiment::shardOwns(0, 2, 2), std::invalid_argument);
  EXPECT_THROW((void)experiment::shardOwns(0, -1, 2), std::invalid_argument);
  EXPECT_THROW((void)experiment::shardOwns(-1, 0, 2), std::invalid_argument);
}

TEST(StudyMerge, ParseShardReadsKOverN) {
  EXPECT_EQ(experiment::parseShard("0/1"), (std::pair<int, int>{0, 1}));
  EXPECT_EQ(experiment::parseShard("3/4"), (std::pair<int, int>{3, 4}));
  EXPECT_EQ(experiment::parseShard("12/100"), (std::pair<int, int>{12, 100}));
}

std::string shardError(const std::string& text) {
  try {
    (void)experiment::parseShard(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no exception";
}

TEST(StudyMerge, ParseShardErrorsQuoteTheText) {
  EXPECT_EQ(shardError("3/2"), "--shard 3/2: K must be below N");
  EXPECT_EQ(shardError("2/2"), "--shard 2/2: K must be below N");
  EXPECT_EQ(shardError("0/0"), "--shard 0/0: N must be at least 1");
  EXPECT_EQ(shardError("3"), "--shard 3: expected K/N, e.g. 0/4");
  EXPECT_EQ(shardError("-1/2"), "--shard -1/2: K must be a non-negative integer");
  EXPECT_EQ(shardError("/2"), "--shard /2: K must be a non-negative integer");
  EXPECT_EQ(shardError("1/2x"), "--shard 1/2x: N must be a positive integer");
  EXPECT_EQ(shardError("1/ 2"), "--shard 1/ 2: N must be a positive integer");
  EXPECT_EQ(shardError("1/2/3"), "--shard 1/2/3: N must be a positive integer");
  EXPECT_EQ(shardError("0/99999999999"), "--shard 0/99999999999: N must be a positive integer");
}

}  // namespace
}  // namespace corridor::sim
