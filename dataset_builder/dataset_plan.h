#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "harness/scenario.h"

namespace tgrsim::dataset_builder {

// A dataset of many groups after TGRDB's protocol: every group does 5 rounds, one in its own
// clothes and 4 in shared outfits (4 of TGRDB's 8, drawn per group); a person keeps its id in every
// round. Groups are split into train and test as TGRDB's 10 / 8.
struct DatasetConfig {
  int groups{18};
  uint64_t seed{1};    // every group's and round's seed is derived from this
  int shard_index{1};  // generate the sequences k with k % shard_count == shard_index - 1
  int shard_count{1};

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// One sequence of a dataset.
struct DatasetEntry {
  int group{0};                // 1-based
  int round{0};                // 0 = casual, 1..4 = shared outfits
  std::string split;           // "train" or "test"
  std::string name;            // "G02_original", "G02_blue_black", ... (TGRDB's <group>_<outfit>)
  harness::Scenario scenario;  // the base scenario with this group's people and this round's seed
};

// Returns whether group g (1-based) of n is a test group: 8 of 18 as TGRDB (groups 2, 4, ..., 16),
// in proportion for other counts.
bool IsTestGroup(int group, int groups);

// Returns every sequence of the dataset in order (group by group, round 0 first); shards are chosen
// with InShard.
std::vector<DatasetEntry> PlanDataset(const harness::Scenario& base, const DatasetConfig& config);

// Returns whether the k-th entry (0-based) of a plan belongs to the configured shard.
bool InShard(const DatasetConfig& config, size_t k);

}  // namespace tgrsim::dataset_builder
