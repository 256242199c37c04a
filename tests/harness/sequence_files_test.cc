#include "harness/sequence_files.h"

#include <gtest/gtest.h>

namespace tgrsim::harness {
namespace {

std::vector<FrameRecord> TwoFrames() {
  FrameRecord a;
  a.frame = 1;
  a.phase = "greeting";
  sim::PersonTruth p1;
  p1.id = 1;
  p1.in_view = true;
  p1.wb_amodal = {100.0, 50.0, 160.25, 250.0};  // pixel-edge coordinates
  p1.hs_amodal = {110.0, 50.0, 150.0, 90.0};
  p1.visibility = 0.95;
  p1.hs_visibility = 0.05;
  sim::PersonTruth p2;  // out of view: no row
  p2.id = 2;
  a.people = {p1, p2};
  FrameRecord b = a;
  b.frame = 2;
  b.people[0].visibility = 0.0999;
  return {a, b};
}

TEST(SequenceFilesTest, GroundTruthRowsAreOneBasedAmodalBoxesWithTheConsiderFlag) {
  const auto rows = GroundTruthRows(TwoFrames(), GtBox::kWholeBody, 0.1);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].frame_index, 1);
  EXPECT_EQ(rows[0].id, 1);
  EXPECT_DOUBLE_EQ(rows[0].x, 101.0);  // pixel edge 100 is MOTChallenge's column 101
  EXPECT_DOUBLE_EQ(rows[0].y, 51.0);
  EXPECT_DOUBLE_EQ(rows[0].width, 60.25);
  EXPECT_DOUBLE_EQ(rows[0].height, 200.0);
  EXPECT_EQ(rows[0].zero_marked, 1);
  EXPECT_EQ(rows[1].zero_marked, 0);  // 0.0999 < 0.1
  EXPECT_EQ(dataset::FormatMotText(rows, dataset::MotFileKind::kGroundTruth),
            "1,1,101,51,60.25,200,1,1,0.95\n2,1,101,51,60.25,200,0,1,0.0999\n");
  const auto hs = GroundTruthRows(TwoFrames(), GtBox::kHeadShoulder, 0.1);
  ASSERT_EQ(hs.size(), 2u);
  EXPECT_DOUBLE_EQ(hs[0].height, 40.0);
  EXPECT_EQ(hs[0].zero_marked, 0);  // head-shoulder visibility 0.05
}

TEST(SequenceFilesTest, CsvHasAHeaderAndARowPerPersonAndFrame) {
  const std::string csv = FormatTruthCsv(TwoFrames());
  size_t lines = 0;
  for (const char c : csv) lines += c == '\n';
  EXPECT_EQ(lines, 1u + 4u);
  EXPECT_NE(csv.find("\n1,1,1,,,,,101,51,60.25,200,,,,,111,51,40,40,0,0,0.95,0.05,"), std::string::npos);
  EXPECT_NE(csv.find("\n1,2,0,"), std::string::npos);
  const std::string frames = FormatFramesCsv(TwoFrames());
  EXPECT_EQ(frames.substr(0, 14), "frame,time_s,p");
  EXPECT_NE(frames.find("\n2,0,greeting,0,0,0,1,0,0,0,0,0,0,0,0\n"), std::string::npos);
}

}  // namespace
}  // namespace tgrsim::harness
