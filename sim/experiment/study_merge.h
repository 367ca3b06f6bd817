#pragma once

#include <string>
#include <utility>
#include <vector>

#include "sim/experiment/trial_record.h"

namespace corridor::sim::experiment {

/// Joins the records of a study's shards into the order an unsharded run writes: by condition in
/// `condition_order`, then by trial index. So a merged result is byte-identical to a serial one.
/// Throws std::runtime_error naming the condition and trial of a duplicate (a shard run twice or
/// two shards given the same K), or a record whose condition is not in `condition_order`.
[[nodiscard]] std::vector<TrialRecord> mergeTrials(
    const std::vector<std::vector<TrialRecord>>& shards,
    const std::vector<std::string>& condition_order);

/// Whether shard `shard` of `shards` runs trial `trial_index` (index % shards == shard): round
/// robin, so every shard gets a similar mix of early and late trials of each condition.
/// Throws std::invalid_argument unless trial_index >= 0 and 0 <= shard < shards.
[[nodiscard]] bool shardOwns(int trial_index, int shard, int shards);

/// Parses a `--shard K/N` value ("0/4") into {K, N}, requiring decimal digits only, N >= 1 and
/// K < N. Throws std::invalid_argument as `--shard TEXT: what is wrong`.
[[nodiscard]] std::pair<int, int> parseShard(const std::string& text);

}  // namespace corridor::sim::experiment
