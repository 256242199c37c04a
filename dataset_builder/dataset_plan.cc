#include "dataset_builder/dataset_plan.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>

#include "common/input_error.h"
#include "sim/person.h"

namespace tgrsim::dataset_builder {
namespace {

// SplitMix64: decorrelated seeds from (dataset seed, stream) pairs.
uint64_t Mix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

uint64_t Derive(uint64_t seed, uint64_t a, uint64_t b) { return Mix(Mix(Mix(seed) ^ a) ^ (b << 8)); }

}  // namespace

void DatasetConfig::ValidateOrThrow() const {
  if (groups < 1 || groups > 999) throw InputError("dataset: groups must lie in 1..999, got " + std::to_string(groups));
  if (shard_count < 1 || shard_index < 1 || shard_index > shard_count) {
    throw InputError("dataset: shard must be i/N with 1 <= i <= N, got " + std::to_string(shard_index) + "/" +
                     std::to_string(shard_count));
  }
}

bool IsTestGroup(int group, int groups) {
  // TGRDB: 8 test groups of 18; every second group from the second on, until the share is reached
  const int test_groups = std::max(1, static_cast<int>(std::lround(groups * 8.0 / 18.0)));
  if (groups == 1) return false;
  return group % 2 == 0 && group / 2 <= test_groups;
}

std::vector<DatasetEntry> PlanDataset(const harness::Scenario& base, const DatasetConfig& config) {
  config.ValidateOrThrow();
  const std::vector<sim::Outfit>& shared = sim::SharedOutfits();
  std::vector<DatasetEntry> plan;
  for (int g = 1; g <= config.groups; ++g) {
    const uint64_t group_seed = Derive(config.seed, 1, static_cast<uint64_t>(g));
    std::mt19937_64 rng(Derive(config.seed, 2, static_cast<uint64_t>(g)));
    const int group_size = std::uniform_int_distribution<int>(5, 6)(rng);
    std::vector<int> outfits(shared.size());
    std::iota(outfits.begin(), outfits.end(), 0);
    std::shuffle(outfits.begin(), outfits.end(), rng);
    char group_name[16];
    std::snprintf(group_name, sizeof(group_name), "G%02d", g);
    for (int round = 0; round < 5; ++round) {
      DatasetEntry entry;
      entry.group = g;
      entry.round = round;
      entry.split = IsTestGroup(g, config.groups) ? "test" : "train";
      entry.scenario = base;
      sim::WorldConfig& world = entry.scenario.world;
      world.group_seed = group_seed;
      world.group_size = group_size;
      world.seed = Derive(config.seed, 3, static_cast<uint64_t>(g) * 8 + static_cast<uint64_t>(round));
      world.same_cloth = round > 0;
      world.shared_outfit = round > 0 ? outfits[static_cast<size_t>(round - 1)] : 0;
      entry.name = std::string(group_name) + "_" +
                   (round == 0 ? std::string("original") : shared[static_cast<size_t>(world.shared_outfit)].name);
      entry.scenario.name = entry.name;
      plan.push_back(std::move(entry));
    }
  }
  return plan;
}

bool InShard(const DatasetConfig& config, size_t k) {
  return static_cast<int>(k % static_cast<size_t>(config.shard_count)) == config.shard_index - 1;
}

}  // namespace tgrsim::dataset_builder
