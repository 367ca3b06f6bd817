#include "sim/experiment/study_merge.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>
#include <stdexcept>
#include <string_view>

namespace corridor::sim::experiment {
namespace {

// Digits only: from_chars alone would accept a leading '-' and stop at trailing junk.
bool parseCount(std::string_view s, int& value) {
  if (s.empty() || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    return false;
  }
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  return error == std::errc() && end == s.data() + s.size();
}

}  // namespace

std::vector<TrialRecord> mergeTrials(const std::vector<std::vector<TrialRecord>>& shards,
                                     const std::vector<std::string>& condition_order) {
  std::map<std::string, std::size_t> rank;
  for (const auto& name : condition_order) rank.emplace(name, rank.size());

  std::vector<TrialRecord> merged;
  std::set<std::pair<std::string, int>> seen;
  for (std::size_t shard = 0; shard < shards.size(); ++shard) {
    for (const auto& r : shards[shard]) {
      if (!rank.contains(r.condition)) {
        throw std::runtime_error("shard " + std::to_string(shard) + ": trial " +
                                 std::to_string(r.trial) + " has condition \"" + r.condition +
                                 "\", which is not in the study");
      }
      if (!seen.emplace(r.condition, r.trial).second) {
        throw std::runtime_error("duplicate record: condition \"" + r.condition + "\" trial " +
                                 std::to_string(r.trial) + " (again in shard " +
                                 std::to_string(shard) + ")");
      }
      merged.push_back(r);
    }
  }
  std::sort(merged.begin(), merged.end(), [&](const TrialRecord& a, const TrialRecord& b) {
    const std::size_t ra = rank.at(a.condition), rb = rank.at(b.condition);
    return ra != rb ? ra < rb : a.trial < b.trial;
  });
  return merged;
}

bool shardOwns(int trial_index, int shard, int shards) {
  if (shards < 1) throw std::invalid_argument("shards must be >= 1, got " + std::to_string(shards));
  if (shard < 0 || shard >= shards) {
    throw std::invalid_argument("shard must be in [0, " + std::to_string(shards) + "), got " +
                                std::to_string(shard));
  }
  if (trial_index < 0) {
    throw std::invalid_argument("trial_index must be >= 0, got " + std::to_string(trial_index));
  }
  return trial_index % shards == shard;
}

std::pair<int, int> parseShard(const std::string& text) {
  const auto fail = [&](const std::string& problem) {
    return std::invalid_argument("--shard " + text + ": " + problem);
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw fail("expected K/N, e.g. 0/4");
  int k = 0, n = 0;
  const std::string_view view(text);
  if (!parseCount(view.substr(0, slash), k)) throw fail("K must be a non-negative integer");
  if (!parseCount(view.substr(slash + 1), n)) throw fail("N must be a positive integer");
  if (n < 1) throw fail("N must be at least 1");
  if (k >= n) throw fail("K must be below N");
  return {k, n};
}

}  // namespace corridor::sim::experiment
