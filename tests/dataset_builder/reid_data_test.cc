// Re-identification crops of a small two-group dataset: Market-1501 layout, names, the split, the
// queries, the crops against the ground truth, determinism.
#include "dataset_builder/reid_data.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "common/input_error.h"
#include "harness/generate.h"
#include "tracker/detection.h"

namespace tgrsim::dataset_builder {
namespace {

namespace fs = std::filesystem;

harness::Scenario SmallBase() {
  harness::Scenario s;
  s.name = "reid_small";
  s.world.group_size = 5;
  s.camera = camera_model::DefaultFisheye(512, 512);
  s.renderer.face_size_px = 256;
  return s;
}

std::string Slurp(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

// Every file below a folder, relative to it, with its bytes.
std::map<std::string, std::string> Files(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = Slurp(entry.path());
  }
  return files;
}

class ReidDataTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::temp_directory_path() / ("tgrsim_reid_data_" + std::to_string(::getpid())));
    fs::remove_all(*root_);
    dataset_.groups = 2;  // group 1 trains, group 2 tests
    plan_ = new std::vector<DatasetEntry>(PlanDataset(SmallBase(), dataset_));
    for (DatasetEntry& entry : *plan_) entry.scenario.duration_s = 3.0;
    config_.every_frames = 5;
    config_.chunk_s = 1.0;
    report_ = WriteReidData(*plan_, dataset_, config_, *root_ / "a");
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete plan_;
  }
  static void CheckMarketLayoutNamesAndSplit();
  static void CheckCropsAreOfPeopleInViewAndVisibleEnough();
  static void CheckSameSeedSameFiles();

  static fs::path* root_;
  static std::vector<DatasetEntry>* plan_;
  static DatasetConfig dataset_;
  static ReidDataConfig config_;
  static ReidDataReport report_;
};

fs::path* ReidDataTest::root_ = nullptr;
std::vector<DatasetEntry>* ReidDataTest::plan_ = nullptr;
DatasetConfig ReidDataTest::dataset_;
ReidDataConfig ReidDataTest::config_;
ReidDataReport ReidDataTest::report_;

void ReidDataTest::CheckMarketLayoutNamesAndSplit() {
  ASSERT_EQ(report_.sequences, 10);
  EXPECT_EQ(report_.frames_simulated, 10 * 75);
  EXPECT_EQ(report_.frames_rendered, 10 * 15);  // frames 1, 6, ..., 71
  EXPECT_GT(report_.train_crops, 0);
  EXPECT_GT(report_.query_crops, 0);
  EXPECT_GT(report_.gallery_crops, 0);
  const fs::path out = *root_ / "a";
  std::set<int> train_ids, test_ids;
  std::map<std::tuple<std::string, int, int>, std::set<int>> query_chunks;  // (part, id, camera) -> chunks
  std::map<std::tuple<std::string, int, int>, int> queries;
  std::map<int, std::set<int>> cameras_of;
  long files = 0;
  for (const char* part : {"wb", "hs"}) {
    for (const char* folder : {"bounding_box_train", "query", "bounding_box_test"}) {
      for (const auto& entry : fs::directory_iterator(out / part / folder)) {
        ++files;
        const ReidCropKey key = ParseReidCropName(entry.path().filename().string());
        const int group = key.identity / 10;
        const int person = key.identity % 10;
        EXPECT_TRUE(person >= 1 && person <= 5) << entry.path();
        EXPECT_TRUE(key.camera >= 1 && key.camera <= 5) << entry.path();
        EXPECT_EQ((key.frame - 1) % 5, 0) << entry.path();
        EXPECT_EQ(key.sequence, 1 + (key.frame - 1) / 25) << entry.path();  // 1 s chunks at 25 fps
        const cv::Mat crop = cv::imread(entry.path().string());
        EXPECT_EQ(crop.cols, 64);
        EXPECT_EQ(crop.rows, std::string(part) == "wb" ? 128 : 64);
        cameras_of[key.identity].insert(key.camera);
        if (std::string(folder) == "bounding_box_train") {
          EXPECT_EQ(group, 1);
          train_ids.insert(key.identity);
        } else {
          EXPECT_EQ(group, 2);
          test_ids.insert(key.identity);
        }
        if (std::string(folder) == "query") {
          query_chunks[{part, key.identity, key.camera}].insert(key.sequence);
          ++queries[{part, key.identity, key.camera}];
        }
      }
    }
  }
  EXPECT_EQ(files, report_.train_crops + report_.query_crops + report_.gallery_crops);
  EXPECT_EQ(train_ids.size(), 5u);
  EXPECT_EQ(test_ids.size(), 5u);
  // identities are kept across rounds: each person appears in several cameras (rounds)
  for (const auto& [identity, cameras] : cameras_of) EXPECT_GE(cameras.size(), 3u) << identity;
  // queries: at most 2 per identity, round and part, all from one chunk
  for (const auto& [key, chunks] : query_chunks) EXPECT_EQ(chunks.size(), 1u);
  for (const auto& [key, n] : queries) EXPECT_LE(n, 2);
  // every sequence has a manifest listing its files
  long listed = 0;
  for (const DatasetEntry& entry : *plan_) {
    std::istringstream manifest(Slurp(out / "manifests" / (entry.name + ".txt")));
    for (std::string line; std::getline(manifest, line);) {
      EXPECT_TRUE(fs::is_regular_file(out / line)) << line;
      ++listed;
    }
  }
  EXPECT_EQ(listed, files);
}

// The person a crop is named after is, in the generator's own ground truth of that frame, in view and
// at least min_visibility visible (the same sequence generated again, frame by frame).
void ReidDataTest::CheckCropsAreOfPeopleInViewAndVisibleEnough() {
  const DatasetEntry& entry = plan_->front();  // G01_original, a train sequence
  ASSERT_EQ(entry.split, "train");
  harness::SequenceGenerator generator(entry.scenario, /*colour=*/true);
  std::map<int, harness::FrameRecord> frames;
  while (generator.Next()) frames[generator.frame().frame] = generator.frame();
  int checked = 0;
  for (const auto& file : fs::directory_iterator(*root_ / "a" / "wb" / "bounding_box_train")) {
    const ReidCropKey key = ParseReidCropName(file.path().filename().string());
    if (key.camera != 1) continue;
    const harness::FrameRecord& record = frames.at(key.frame);
    const sim::PersonTruth& person = record.people.at(static_cast<size_t>(key.identity % 10 - 1));
    ASSERT_EQ(person.id, key.identity % 10);
    EXPECT_TRUE(person.in_view) << file.path();
    EXPECT_GE(person.visibility, config_.min_visibility) << file.path();
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

void ReidDataTest::CheckSameSeedSameFiles() {
  WriteReidData(*plan_, dataset_, config_, *root_ / "b");
  EXPECT_TRUE(Files(*root_ / "a") == Files(*root_ / "b"));
}

// One test, one crop set: each gtest case runs in its own process under ctest.
TEST_F(ReidDataTest, SmallTwoGroupDataset) {
  {
    SCOPED_TRACE("MarketLayoutNamesAndSplit");
    CheckMarketLayoutNamesAndSplit();
  }
  {
    SCOPED_TRACE("CropsAreOfPeopleInViewAndVisibleEnough");
    CheckCropsAreOfPeopleInViewAndVisibleEnough();
  }
  {
    SCOPED_TRACE("SameSeedSameFiles");
    CheckSameSeedSameFiles();
  }
}

TEST(ReidCropNameTest, RoundTripsAndRejectsOtherNames) {
  EXPECT_EQ(ReidCropName(123, 1, 4, 451, 3), "0123_c2s4_000451_03.jpg");
  const ReidCropKey key = ParseReidCropName("0123_c2s4_000451_03.jpg");
  EXPECT_EQ(key.identity, 123);
  EXPECT_EQ(key.camera, 2);
  EXPECT_EQ(key.sequence, 4);
  EXPECT_EQ(key.frame, 451);
  EXPECT_EQ(key.box_index, 3);
  for (const char* bad : {"0123_c2s4_000451_03.png", "123_c2s4_000451_03.jpg", "0123_c0s4_000451_03.jpg", "0123_c2s4_000451.jpg",
                          "readme.txt", "0123_c2s4_000451_03.jpg.tmp"}) {
    try {
      ParseReidCropName(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(bad), std::string::npos);
    }
  }
}

TEST(ReidDataConfigTest, NamesBadValues) {
  ReidDataConfig config;
  config.every_frames = 0;
  try {
    config.ValidateOrThrow();
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "reid-data: --every must lie in 1..100000, got 0");
  }
}

}  // namespace
}  // namespace tgrsim::dataset_builder
