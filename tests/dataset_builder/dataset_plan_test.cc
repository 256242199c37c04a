#include "dataset_builder/dataset_plan.h"

#include <map>
#include <set>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/world.h"

namespace tgrsim::dataset_builder {
namespace {

TEST(DatasetPlanTest, EighteenGroupsFiveRoundsSplitAsTgrdb) {
  const std::vector<DatasetEntry> plan = PlanDataset(harness::Scenario{}, DatasetConfig{});
  ASSERT_EQ(plan.size(), 90u);
  int test = 0;
  std::set<std::string> names;
  std::set<uint64_t> round_seeds;
  for (const DatasetEntry& e : plan) {
    test += e.split == "test";
    names.insert(e.name);
    round_seeds.insert(e.scenario.world.seed);
    EXPECT_NO_THROW(e.scenario.ValidateOrThrow());
  }
  EXPECT_EQ(test, 40);  // TGRDB: 40 test videos, 50 training videos
  EXPECT_EQ(names.size(), 90u);
  EXPECT_EQ(round_seeds.size(), 90u);
  EXPECT_EQ(plan[0].name, "G01_original");
  EXPECT_EQ(plan[5].split, "test");  // group 2 is a test group, as TGRDB's 02
}

TEST(DatasetPlanTest, AGroupKeepsItsPeopleAndWearsFourDifferentSharedOutfits) {
  const std::vector<DatasetEntry> plan = PlanDataset(harness::Scenario{}, DatasetConfig{});
  for (int g = 0; g < 18; ++g) {
    std::set<int> outfits;
    for (int r = 0; r < 5; ++r) {
      const DatasetEntry& e = plan[static_cast<size_t>(g * 5 + r)];
      EXPECT_EQ(e.group, g + 1);
      EXPECT_EQ(e.round, r);
      EXPECT_EQ(e.scenario.world.group_seed, plan[static_cast<size_t>(g * 5)].scenario.world.group_seed);
      EXPECT_EQ(e.scenario.world.group_size, plan[static_cast<size_t>(g * 5)].scenario.world.group_size);
      EXPECT_EQ(e.scenario.world.same_cloth, r > 0);
      if (r > 0) outfits.insert(e.scenario.world.shared_outfit);
    }
    EXPECT_EQ(outfits.size(), 4u) << "group " << g + 1;
  }
}

TEST(DatasetPlanTest, IdsAndLooksAgreeAcrossTheFiveRoundsClothesOnlyDifferBetweenThem) {
  DatasetConfig config;
  config.groups = 2;
  const std::vector<DatasetEntry> plan = PlanDataset(harness::Scenario{}, config);
  for (int g = 0; g < 2; ++g) {
    const sim::World casual(plan[static_cast<size_t>(g * 5)].scenario.world);
    for (int r = 1; r < 5; ++r) {
      const sim::World round(plan[static_cast<size_t>(g * 5 + r)].scenario.world);
      ASSERT_EQ(round.people().size(), casual.people().size());
      const sim::Outfit& shared = round.people()[0].outfit;
      for (size_t k = 0; k < round.people().size(); ++k) {
        const sim::Person& a = casual.people()[k];
        const sim::Person& b = round.people()[k];
        EXPECT_EQ(a.id, b.id);
        EXPECT_EQ(a.look.height_m, b.look.height_m);
        EXPECT_EQ(a.look.skin_rgb, b.look.skin_rgb);
        EXPECT_EQ(a.look.hair_rgb, b.look.hair_rgb);
        EXPECT_EQ(a.look.hair, b.look.hair);
        // same-cloth: everyone identical
        EXPECT_EQ(b.outfit.name, shared.name);
        EXPECT_EQ(b.outfit.shirt_rgb, shared.shirt_rgb);
        EXPECT_EQ(b.outfit.trousers_rgb, shared.trousers_rgb);
        EXPECT_EQ(b.outfit.long_sleeves, shared.long_sleeves);
      }
    }
    // heads are not identical: no two people share height, skin, hair colour and style at once
    for (size_t i = 0; i < casual.people().size(); ++i) {
      for (size_t j = i + 1; j < casual.people().size(); ++j) {
        const sim::PersonLook& a = casual.people()[i].look;
        const sim::PersonLook& b = casual.people()[j].look;
        EXPECT_FALSE(a.skin_rgb == b.skin_rgb && a.hair_rgb == b.hair_rgb && a.hair == b.hair)
            << "people " << i + 1 << " and " << j + 1;
      }
    }
  }
}

TEST(DatasetPlanTest, ShardsPartitionThePlan) {
  DatasetConfig config;
  config.shard_count = 4;
  std::vector<int> owner(90, 0);
  for (int i = 1; i <= 4; ++i) {
    config.shard_index = i;
    for (size_t k = 0; k < owner.size(); ++k) owner[k] += InShard(config, k) ? 1 : 0;
  }
  for (const int count : owner) EXPECT_EQ(count, 1);
}

TEST(DatasetPlanTest, BadShardsAndGroupCountsAreNamed) {
  DatasetConfig config;
  config.shard_index = 5;
  config.shard_count = 4;
  EXPECT_THROW(config.ValidateOrThrow(), InputError);
  config = {};
  config.groups = 0;
  EXPECT_THROW(config.ValidateOrThrow(), InputError);
}

}  // namespace
}  // namespace tgrsim::dataset_builder
