// Detector training frames of a small two-group dataset: the COCO files against the sequence's own
// ground-truth files, the split, the frames, shards merged, determinism, bad input.
#include "dataset_builder/det_data.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/input_error.h"
#include "harness/generate.h"
#include "harness/sequence_files.h"

namespace tgrsim::dataset_builder {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

harness::Scenario DetSmallBase() {
  harness::Scenario s;
  s.name = "det_small";
  s.world.group_size = 5;
  s.camera = camera_model::DefaultFisheye(512, 512);
  s.renderer.face_size_px = 256;
  return s;
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

std::map<std::string, std::string> FilesBelow(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) files[fs::relative(entry.path(), root).string()] = ReadBytes(entry.path());
  }
  return files;
}

class DetDataTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = new fs::path(fs::temp_directory_path() / ("tgrsim_det_data_" + std::to_string(::getpid())));
    fs::remove_all(*root_);
    dataset_.groups = 2;  // group 1 trains, group 2 tests
    plan_ = new std::vector<DatasetEntry>(PlanDataset(DetSmallBase(), dataset_));
    for (DatasetEntry& entry : *plan_) entry.scenario.duration_s = 2.0;
    config_.every_frames = 10;
    report_ = WriteDetData(*plan_, dataset_, config_, *root_ / "a");
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
    delete plan_;
  }

  static fs::path* root_;
  static std::vector<DatasetEntry>* plan_;
  static DatasetConfig dataset_;
  static DetDataConfig config_;
  static DetDataReport report_;
};

fs::path* DetDataTest::root_ = nullptr;
std::vector<DatasetEntry>* DetDataTest::plan_ = nullptr;
DatasetConfig DetDataTest::dataset_;
DetDataConfig DetDataTest::config_;
DetDataReport DetDataTest::report_;

TEST_F(DetDataTest, ReportCountsFramesAndMergesWhenEverySequenceIsThere) {
  EXPECT_EQ(report_.sequences, 10);
  EXPECT_EQ(report_.frames_simulated, 10 * 50);
  EXPECT_EQ(report_.frames_rendered, 10 * 5);  // frames 1, 11, 21, 31, 41
  EXPECT_TRUE(report_.merged);
  EXPECT_TRUE(fs::is_regular_file(*root_ / "a" / "annotations" / "train.json"));
  EXPECT_TRUE(fs::is_regular_file(*root_ / "a" / "annotations" / "test.json"));
}

// Every annotation equals a row of the sequence's gt.txt / gt_hs.txt (MOTChallenge's 1-based
// left/top, the same amodal boxes) written by `tgrsim generate`'s code for the same scenario, and
// every person in view has both (when its hs box is not empty); the frames are the JPEGs named.
TEST_F(DetDataTest, AnnotationsAreTheSequencesGroundTruthRows) {
  const fs::path out = *root_ / "a";
  for (size_t k = 0; k < plan_->size(); ++k) {
    const DatasetEntry& entry = (*plan_)[k];
    const json coco = json::parse(ReadBytes(out / "annotations" / "sequences" / (entry.name + ".json")));
    ASSERT_EQ(coco.at("images").size(), 5u) << entry.name;
    std::map<long, int> frame_of_image;
    for (const json& image : coco.at("images")) {
      const int frame = image.at("frame").get<int>();
      EXPECT_EQ((frame - 1) % 10, 0);
      EXPECT_EQ(image.at("id").get<long>(), CocoImageId(k, frame));
      EXPECT_EQ(image.at("split").get<std::string>(), entry.split);
      EXPECT_EQ(image.at("sequence").get<std::string>(), entry.name);
      const cv::Mat decoded = cv::imread((out / image.at("file_name").get<std::string>()).string());
      ASSERT_FALSE(decoded.empty()) << image.at("file_name");
      EXPECT_EQ(decoded.cols, image.at("width").get<int>());
      EXPECT_EQ(decoded.rows, 512);
      frame_of_image[image.at("id").get<long>()] = frame;
    }
    // the same sequence's ground truth, generated again, as the MOTChallenge files hold it
    harness::SequenceGenerator generator(entry.scenario, /*colour=*/false);
    std::vector<harness::FrameRecord> frames;
    while (generator.Next()) frames.push_back(generator.frame());
    std::map<std::tuple<int, int, int>, dataset::MotRow> rows;  // (frame, id, category)
    for (const auto& [box, category] :
         {std::pair{harness::GtBox::kWholeBody, kCocoWholeBody}, std::pair{harness::GtBox::kHeadShoulder, kCocoHeadShoulder}}) {
      for (const dataset::MotRow& row : harness::GroundTruthRows(frames, box, 0.0)) {
        if ((row.frame_index - 1) % 10 == 0) rows[{row.frame_index, row.id, category}] = row;
      }
    }
    size_t matched = 0;
    std::set<long> ids;
    for (const json& a : coco.at("annotations")) {
      EXPECT_TRUE(ids.insert(a.at("id").get<long>()).second) << "duplicate annotation id";
      const int frame = frame_of_image.at(a.at("image_id").get<long>());
      const auto found = rows.find({frame, a.at("track_id").get<int>(), a.at("category_id").get<int>()});
      ASSERT_NE(found, rows.end()) << entry.name << " frame " << frame << " id " << a.at("track_id");
      const dataset::MotRow& row = found->second;
      const json& bbox = a.at("bbox");
      EXPECT_NEAR(bbox[0].get<double>() + 1.0, row.x, 0.011);
      EXPECT_NEAR(bbox[1].get<double>() + 1.0, row.y, 0.011);
      EXPECT_NEAR(bbox[2].get<double>(), row.width, 0.011);
      EXPECT_NEAR(bbox[3].get<double>(), row.height, 0.011);
      EXPECT_NEAR(a.at("area").get<double>(), bbox[2].get<double>() * bbox[3].get<double>(), 1e-3);
      EXPECT_EQ(a.at("iscrowd").get<int>(), 0);
      const double visibility = a.at("visibility").get<double>();
      EXPECT_TRUE(visibility >= 0.0 && visibility <= 1.0);
      if (a.at("category_id").get<int>() == kCocoWholeBody) {
        EXPECT_NEAR(visibility, row.visibility, 1e-4);
      }
      const double truncation = a.at("truncation").get<double>();
      EXPECT_TRUE(truncation >= 0.0 && truncation <= 1.0);
      // a part with visible pixels has its tight box inside the amodal one
      if (a.at("pixels").get<int>() > 0) {
        const json& tight = a.at("tight_bbox");
        ASSERT_EQ(tight.size(), 4u);
        EXPECT_GE(tight[0].get<double>(), bbox[0].get<double>() - 0.011);
        EXPECT_LE(tight[0].get<double>() + tight[2].get<double>(), bbox[0].get<double>() + bbox[2].get<double>() + 0.022);
      } else {
        EXPECT_TRUE(a.at("tight_bbox").empty());
      }
      ++matched;
    }
    EXPECT_EQ(matched, rows.size()) << entry.name << ": every ground-truth row has its annotation";
    EXPECT_GT(matched, 0u);
  }
}

TEST_F(DetDataTest, MergedFilesHoldTheirSplitsSequencesInPlanOrder) {
  const fs::path out = *root_ / "a";
  for (const char* split : {"train", "test"}) {
    const json merged = json::parse(ReadBytes(out / "annotations" / (std::string(split) + ".json")));
    ASSERT_EQ(merged.at("categories").size(), 2u);
    EXPECT_EQ(merged.at("categories")[0].at("name"), "whole_body");
    EXPECT_EQ(merged.at("categories")[1].at("name"), "head_shoulder");
    json images = json::array();
    json annotations = json::array();
    for (const DatasetEntry& entry : *plan_) {
      if (entry.split != split) continue;
      const json sequence = json::parse(ReadBytes(out / "annotations" / "sequences" / (entry.name + ".json")));
      for (const json& image : sequence.at("images")) images.push_back(image);
      for (const json& a : sequence.at("annotations")) annotations.push_back(a);
    }
    EXPECT_EQ(merged.at("images"), images) << split;
    EXPECT_EQ(merged.at("annotations"), annotations) << split;
    EXPECT_EQ(images.size(), 25u) << split;  // 5 rounds x 5 frames
    for (const json& image : merged.at("images")) EXPECT_EQ(image.at("group").get<int>(), std::string(split) == "train" ? 1 : 2);
  }
}

// Two shards into one folder: the first leaves the merged files out, the second writes them, and
// the folder then equals the one-process folder byte for byte.
TEST_F(DetDataTest, ShardsMergeIntoTheSameBytes) {
  const fs::path out = *root_ / "shards";
  DatasetConfig first = dataset_;
  first.shard_count = 2;
  first.shard_index = 1;
  const DetDataReport a = WriteDetData(*plan_, first, config_, out);
  EXPECT_EQ(a.sequences, 5);
  EXPECT_FALSE(a.merged);
  EXPECT_FALSE(fs::exists(out / "annotations" / "train.json"));
  DatasetConfig second = first;
  second.shard_index = 2;
  const DetDataReport b = WriteDetData(*plan_, second, config_, out);
  EXPECT_EQ(b.sequences, 5);
  EXPECT_TRUE(b.merged);
  EXPECT_EQ(FilesBelow(out), FilesBelow(*root_ / "a"));
}

TEST_F(DetDataTest, RerunningAShardReplacesItsSequencesAndRemovesStaleMergedFiles) {
  const fs::path out = *root_ / "rerun";
  fs::create_directories(out / "images" / (*plan_)[0].name);
  WriteFileAtomically(out / "images" / (*plan_)[0].name / "999999.jpg", "left over");
  DatasetConfig first = dataset_;
  first.shard_count = 2;
  first.shard_index = 1;
  WriteDetData(*plan_, first, config_, out);
  EXPECT_FALSE(fs::exists(out / "images" / (*plan_)[0].name / "999999.jpg"));  // the sequence's folder was replaced
  WriteFileAtomically(out / "annotations" / "train.json", "stale");
  WriteDetData(*plan_, first, config_, out);
  EXPECT_FALSE(fs::exists(out / "annotations" / "train.json"));  // shard 2's sequences are missing
}

TEST(DetDataConfigTest, RefusesBadValuesNamingThem) {
  DetDataConfig config;
  config.every_frames = 0;
  try {
    config.ValidateOrThrow();
    FAIL() << "every 0 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--every must lie in 1..100000, got 0"), std::string::npos) << e.what();
  }
  config.every_frames = 5;
  config.jpeg_quality = 101;
  EXPECT_THROW(config.ValidateOrThrow(), InputError);
}

}  // namespace
}  // namespace tgrsim::dataset_builder
