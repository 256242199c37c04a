#include "metrics/report.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test_sequences.h"

namespace tgrsim::metrics {
namespace {

using testing::Box;
using ::testing::HasSubstr;

std::vector<TrackerEvaluation> OneSwitch() {
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  for (int t = 1; t <= 4; ++t) {
    gt.push_back(Box(t, 1, 0, 0, 10, 10));
    tracker.push_back(Box(t, t <= 2 ? 1 : 2, 0, 0, 10, 10));
  }
  TrackerEvaluation evaluation;
  evaluation.tracker = "mine";
  evaluation.sequence_names = {"seqA"};
  evaluation.sequences = {ScoreSequence(testing::Prepare(gt, tracker, 4), MetricSelection{})};
  evaluation.combined = CombineScores(evaluation.sequences, MetricSelection{});
  return {evaluation};
}

TEST(ReportTest, JsonHasFractionsCountsAndPerAlphaArrays) {
  const nlohmann::json json = ToJson(OneSwitch());
  const nlohmann::json& seq = json.at("mine").at("seqA");
  EXPECT_DOUBLE_EQ(seq.at("MOTA").get<double>(), 0.75);
  EXPECT_TRUE(seq.at("IDSW").is_number_integer());
  EXPECT_EQ(seq.at("IDSW").get<int>(), 1);
  EXPECT_EQ(seq.at("Dets").get<int>(), 4);
  EXPECT_DOUBLE_EQ(seq.at("IDF1").get<double>(), 0.5);
  EXPECT_EQ(seq.at("per_alpha").at("HOTA").size(), 19u);
  EXPECT_TRUE(seq.at("per_alpha").at("TGR_TP").at(0).is_number_integer());
  EXPECT_TRUE(json.at("mine").contains("COMBINED"));
}

TEST(ReportTest, TablesShowValuesTimesHundredWithThreeDecimals) {
  const std::string table = FormatTables(OneSwitch());
  EXPECT_THAT(table, HasSubstr("CLEAR: mine-pedestrian"));
  EXPECT_THAT(table, HasSubstr("75.000"));  // MOTA
  EXPECT_THAT(table, HasSubstr("70.711"));  // HOTA = sqrt(0.5)
  EXPECT_THAT(table, HasSubstr("TGR_HOTA: mine-pedestrian"));
  EXPECT_THAT(table, HasSubstr("COMBINED"));
}

}  // namespace
}  // namespace tgrsim::metrics
