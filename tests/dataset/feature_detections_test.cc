#include "dataset/feature_detections.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::dataset {
namespace {

using ::testing::HasSubstr;

std::filesystem::path NpyFixture(const char* name) { return std::filesystem::path(TGRSIM_TEST_DATA_DIR) / "npy" / name; }

std::string ReadErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// detections_f8.npy (written by NumPy): row r is frame r + 1, box (10 + r, 20, 30, 60), confidence
// 0.75, feature r * 100 + c + 0.25 for c = 0..5.
TEST(FeatureDetectionsTest, ReadsDeepSortNpy) {
  const auto detections = ReadFeatureDetections(NpyFixture("detections_f8.npy"), 10);
  ASSERT_EQ(detections.size(), 4u);
  for (int r = 0; r < 4; ++r) {
    const FeatureDetection& d = detections[static_cast<size_t>(r)];
    EXPECT_EQ(d.row.frame_index, r + 1);
    EXPECT_EQ(d.row.x, 10 + r);
    EXPECT_EQ(d.row.height, 60);
    EXPECT_EQ(d.row.confidence, 0.75);
    ASSERT_EQ(d.feature.size(), 6u);
    for (int c = 0; c < 6; ++c) EXPECT_EQ(d.feature[static_cast<size_t>(c)], r * 100 + c + 0.25f);
  }
  EXPECT_TRUE(ReadFeatureDetections(NpyFixture("empty_1d.npy"), 10).empty());
}

TEST(FeatureDetectionsTest, NpyRoundTripIsExact) {
  const auto detections = ReadFeatureDetections(NpyFixture("detections_f8.npy"), 10);
  const std::string bytes = FormatFeatureNpy(detections);
  // NumPy wrote float64 as deep_sort does; the same table comes out byte for byte
  EXPECT_EQ(bytes, ReadTextFile(NpyFixture("detections_f8.npy")));
}

TEST(FeatureDetectionsTest, ReadsText) {
  const auto detections =
      ParseFeatureText("1,-1,10,20,30,60,0.9,-1,-1,-1,0.5,0.25\n\n2 -1 11 20 30 60 0.8 -1 -1 -1 1 2\n", "det_wb.txt", 5);
  ASSERT_EQ(detections.size(), 2u);
  EXPECT_EQ(detections[1].row.frame_index, 2);
  EXPECT_EQ(detections[1].row.line, 3);
  EXPECT_EQ(detections[1].feature, (std::vector<float>{1.0f, 2.0f}));
}

TEST(FeatureDetectionsTest, MalformedRowsNameFileLineAndValue) {
  EXPECT_EQ(ReadErrorOf([] { ParseFeatureText("1,-1,10,20,30,60,0.9,-1,-1,-1,0.5,abc\n", "det_wb.txt", 5); }),
            "det_wb.txt:1: column 12 is 'abc', not a finite number");
  EXPECT_EQ(ReadErrorOf([] {
              ParseFeatureText("1,-1,10,20,30,60,0.9,-1,-1,-1,0.5,0.1\n2,-1,10,20,30,60,0.9,-1,-1,-1,0.5\n", "f.txt", 5);
            }),
            "f.txt:2: 11 columns, the first row has 12 (every feature must have one dimension)");
  EXPECT_THAT(ReadErrorOf([] { ParseFeatureText("1,-1,10,20,30,60,0.9\n", "f.txt", 5); }), HasSubstr("f.txt:1: 7 columns"));
  EXPECT_THAT(ReadErrorOf([] { ParseFeatureText("1,-1,10,20,30,60,0.9,-1,-1,-1,nan\n", "f.txt", 5); }),
              HasSubstr("column 11 is 'nan'"));
  // the detection columns are checked as MOTChallenge detections: frame outside 1..seqLength
  EXPECT_THAT(ReadErrorOf([] { ParseFeatureText("\n\n9,-1,10,20,30,60,0.9,-1,-1,-1,0.5\n", "f.txt", 5); }), HasSubstr("f.txt:3:"));
  EXPECT_THAT(ReadErrorOf([] { ParseFeatureText("1,-1,10,20,-30,60,0.9,-1,-1,-1,0.5\n", "f.txt", 5); }), HasSubstr("f.txt:1:"));
  EXPECT_THAT(ReadErrorOf([] { ReadFeatureDetections(NpyFixture("grid_f8_c.npy"), 5); }), HasSubstr("rows have 5 columns"));
  EXPECT_THAT(ReadErrorOf([] { ReadFeatureDetections(NpyFixture("detections_f8.npy"), 3); }), HasSubstr("detections_f8.npy:4:"));
}

}  // namespace
}  // namespace tgrsim::dataset
