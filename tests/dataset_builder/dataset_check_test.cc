#include "dataset_builder/dataset_check.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::dataset_builder {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A dataset folder by hand: the plan of three sequences (shard count 2), each a folder with two
// files and its manifest (no rendering: the check reads files only).
struct FakeDataset {
  fs::path dir;
  std::vector<DatasetEntry> plan;
  DatasetConfig config;

  explicit FakeDataset(const std::string& name) : dir(fs::temp_directory_path() / ("tgrsim_dataset_check_" + name)) {
    fs::remove_all(dir);
    config.groups = 1;
    config.shard_count = 2;
    for (const char* sequence : {"G01_original", "G01_blue_black", "G01_suit_black"}) {
      DatasetEntry entry;
      entry.name = sequence;
      entry.split = "train";
      plan.push_back(entry);
    }
    fs::create_directories(dir);
    WriteDatasetPlan(dir, harness::Scenario{}, config, plan);
    for (size_t k = 0; k < plan.size(); ++k) Write(k);
  }

  fs::path Sequence(size_t k) const { return dir / "TGRSIM-train" / plan[k].name; }

  void Write(size_t k) {
    fs::create_directories(Sequence(k) / "gt");
    std::ofstream(Sequence(k) / "seqinfo.ini") << "[Sequence]\nname=" << plan[k].name << "\n";
    std::ofstream(Sequence(k) / "gt" / "gt.txt") << "1,1,0,0,10,10,1,1,1\n";
    DatasetConfig shard = config;
    shard.shard_index = static_cast<int>(k % 2) + 1;
    WriteSequenceManifest(Sequence(k), plan[k], shard);
  }
};

TEST(DatasetCheckTest, CompleteDatasetGetsItsSeqmaps) {
  FakeDataset d("complete");
  const DatasetCheck check = CheckDataset(d.dir);
  EXPECT_TRUE(check.Complete());
  EXPECT_EQ(check.sequences.size(), 3u);
  std::ifstream seqmap(d.dir / "seqmaps" / "TGRSIM-train.txt");
  const std::string text((std::istreambuf_iterator<char>(seqmap)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "name\nG01_original\nG01_blue_black\nG01_suit_black\n");
}

TEST(DatasetCheckTest, MissingChangedAndUnlistedFilesNameTheirShard) {
  FakeDataset d("broken");
  fs::remove_all(d.Sequence(0));                                           // shard 1
  std::ofstream(d.Sequence(2) / "gt" / "gt.txt", std::ios::app) << "2\n";  // shard 1
  DatasetCheck check = CheckDataset(d.dir);
  EXPECT_FALSE(check.Complete());
  EXPECT_THAT(check.shards_to_rerun, ElementsAre(1));
  EXPECT_EQ(check.sequences[0].problem, "missing");
  EXPECT_EQ(check.sequences[2].problem, "gt/gt.txt differs from its checksum");
  EXPECT_TRUE(check.sequences[1].complete);
  EXPECT_FALSE(fs::exists(d.dir / "seqmaps"));  // seqmaps only for a complete dataset
  d.Write(0);
  d.Write(2);
  std::ofstream(d.Sequence(1) / "extra.txt") << "x";  // shard 2
  check = CheckDataset(d.dir);
  EXPECT_THAT(check.shards_to_rerun, ElementsAre(2));
  EXPECT_EQ(check.sequences[1].problem, "extra.txt is not in the manifest");
  EXPECT_THAT(FormatDatasetCheck(check, d.dir), HasSubstr("rerun shards: 2/2"));
}

TEST(DatasetCheckTest, UnfinishedWriterLeavesNothingComplete) {
  FakeDataset d("unfinished");
  // a killed writer: the staging folder holds every file but the manifest, the target is absent
  fs::rename(d.Sequence(1), d.Sequence(1).string() + ".tmp-tgrsim-123-0");
  fs::remove(d.Sequence(1).string() + ".tmp-tgrsim-123-0/manifest.json");
  DatasetCheck check = CheckDataset(d.dir);
  EXPECT_THAT(check.shards_to_rerun, ElementsAre(2));
  ASSERT_EQ(check.stale.size(), 1u);
  EXPECT_THAT(FormatDatasetCheck(check, d.dir), HasSubstr("staging folder of an unfinished writer"));
  EXPECT_EQ(RemoveStaleStaging(d.Sequence(1)), 1);
  // a folder under its final name without a manifest (killed before it) is not complete either
  d.Write(1);
  fs::remove(d.Sequence(1) / "manifest.json");
  check = CheckDataset(d.dir);
  EXPECT_EQ(check.sequences[1].problem, "no manifest (unfinished)");
}

TEST(DatasetCheckTest, FolderThatIsNotADatasetIsRefused) {
  const fs::path dir = fs::temp_directory_path() / "tgrsim_dataset_check_not";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_THROW(CheckDataset(dir), InputError);
  std::ofstream(dir / "dataset.json") << "{\"kind\": \"something else\"}";
  try {
    CheckDataset(dir);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("dataset.json: not a dataset plan"));
  }
  EXPECT_THROW(CheckDataset(dir / "nope"), InputError);
}

}  // namespace
}  // namespace tgrsim::dataset_builder
