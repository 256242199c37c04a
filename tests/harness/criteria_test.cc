#include "harness/criteria.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::harness {
namespace {

using ::testing::HasSubstr;

std::string CriterionErrorOf(const std::string& text) {
  try {
    ParseCriterion(text);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(CriteriaTest, ParsesEveryOperatorAndWritesItBack) {
  const Criterion a = ParseCriterion("TGR_HOTA >= 0.6");
  EXPECT_EQ(a.metric, "TGR_HOTA");
  EXPECT_EQ(a.op, Criterion::Op::kAtLeast);
  EXPECT_EQ(a.threshold, 0.6);
  EXPECT_EQ(a.Text(), "TGR_HOTA >= 0.6");
  EXPECT_EQ(ParseCriterion("IDSW <= 5").op, Criterion::Op::kAtMost);
  EXPECT_EQ(ParseCriterion("  HOTA>0.5 ").op, Criterion::Op::kAbove);
  EXPECT_EQ(ParseCriterion("REAPPEAR_SAME_ID < 1").op, Criterion::Op::kBelow);
  for (const char* text : {"HOTA >= 0.25", "IDSW <= 5", "MOTA > -0.5", "SETTLED_IDSW < 3"}) {
    EXPECT_EQ(ParseCriterion(ParseCriterion(text).Text()).Text(), ParseCriterion(text).Text()) << text;
  }
}

TEST(CriteriaTest, BadCriteriaNameWhatIsWrong) {
  EXPECT_THAT(CriterionErrorOf("HOTTA >= 0.5"), HasSubstr("HOTTA"));
  EXPECT_THAT(CriterionErrorOf("HOTA == 0.5"), HasSubstr("HOTA == 0.5"));
  EXPECT_THAT(CriterionErrorOf("HOTA >= abc"), HasSubstr("abc"));
  EXPECT_THAT(CriterionErrorOf("HOTA >= nan"), HasSubstr("nan"));
  EXPECT_NE(CriterionErrorOf(""), "(no error)");
}

TEST(CriteriaTest, JudgeComparesAsWrittenAndFailsMissingOrNanFigures) {
  const std::map<std::string, double> figures = {{"HOTA", 0.6}, {"IDSW", 5.0}, {"REAPPEAR_SAME_ID", std::nan("")}};
  const std::vector<Criterion> criteria = {ParseCriterion("HOTA >= 0.6"),
                                           ParseCriterion("HOTA > 0.6"),
                                           ParseCriterion("IDSW <= 5"),
                                           ParseCriterion("IDSW < 5"),
                                           ParseCriterion("REAPPEAR_SAME_ID >= 0"),
                                           ParseCriterion("MOTA >= 0")};
  const std::vector<Verdict> verdicts = Judge(criteria, figures);
  ASSERT_EQ(verdicts.size(), 6u);
  const bool expected[] = {true, false, true, false, false, false};  // boundaries by hand; NaN and missing fail
  for (size_t k = 0; k < verdicts.size(); ++k) EXPECT_EQ(verdicts[k].passed, expected[k]) << verdicts[k].criterion.Text();
  EXPECT_EQ(verdicts[0].value, 0.6);
  EXPECT_TRUE(std::isnan(verdicts[5].value));
}

TEST(CriteriaTest, ParsesEventCriteriaAndWritesThemBack) {
  const Criterion kept = ParseCriterion("event swap_p2_p3: ids_kept");
  EXPECT_TRUE(kept.OnEvent());
  EXPECT_EQ(kept.event, "swap_p2_p3");
  EXPECT_EQ(kept.check, Criterion::EventCheck::kIdsKept);
  EXPECT_TRUE(kept.metric.empty());
  EXPECT_EQ(kept.Text(), "event swap_p2_p3: ids_kept");

  const Criterion within = ParseCriterion("event x: same_id_within 1.5");
  EXPECT_EQ(within.event, "x");
  EXPECT_EQ(within.check, Criterion::EventCheck::kSameIdWithin);
  EXPECT_EQ(within.threshold, 1.5);
  EXPECT_EQ(within.Text(), "event x: same_id_within 1.5");

  const Criterion stranger = ParseCriterion("  event s1:no_group_id ");
  EXPECT_EQ(stranger.event, "s1");
  EXPECT_EQ(stranger.check, Criterion::EventCheck::kNoGroupId);
  EXPECT_EQ(stranger.Text(), "event s1: no_group_id");

  EXPECT_FALSE(ParseCriterion("HOTA >= 0.5").OnEvent());
  for (const char* text : {"event swap_p2_p3: ids_kept", "event x: same_id_within 1.5", "event s1: no_group_id",
                           "event back: same_id_within 0.04"}) {
    const Criterion c = ParseCriterion(text);
    const Criterion back = ParseCriterion(c.Text());
    EXPECT_EQ(back.Text(), text);
    EXPECT_EQ(back.event, c.event);
    EXPECT_EQ(back.check, c.check);
    EXPECT_EQ(back.threshold, c.threshold);
  }
}

TEST(CriteriaTest, BadEventCriteriaNameWhatIsWrong) {
  EXPECT_THAT(CriterionErrorOf("event swap ids_kept"), HasSubstr("must read 'event NAME: CHECK'"));
  EXPECT_THAT(CriterionErrorOf("event swap ids_kept"), HasSubstr("'event swap ids_kept'"));
  EXPECT_THAT(CriterionErrorOf("event : ids_kept"), HasSubstr("must read 'event NAME: CHECK'"));
  EXPECT_THAT(CriterionErrorOf("event a b: ids_kept"), HasSubstr("must read 'event NAME: CHECK'"));
  EXPECT_THAT(CriterionErrorOf("event x: keeps_ids"), HasSubstr("unknown event check 'keeps_ids'"));
  EXPECT_THAT(CriterionErrorOf("event x: same_id_within"),
              HasSubstr("same_id_within needs a positive number of seconds, got ''"));
  EXPECT_THAT(CriterionErrorOf("event x: same_id_within 0"), HasSubstr("got '0'"));
  EXPECT_THAT(CriterionErrorOf("event x: same_id_within -1"), HasSubstr("got '-1'"));
  EXPECT_THAT(CriterionErrorOf("event x: same_id_within soon"), HasSubstr("got 'soon'"));
  EXPECT_THAT(CriterionErrorOf("event x: same_id_within inf"), HasSubstr("got 'inf'"));
  EXPECT_THAT(CriterionErrorOf("event x: ids_kept 3"), HasSubstr("ids_kept takes no value, got '3'"));
  EXPECT_THAT(CriterionErrorOf("event x: no_group_id yes"), HasSubstr("no_group_id takes no value, got 'yes'"));
}

TEST(CriteriaTest, JudgeLeavesEventCriteriaToJudgeEvents) {
  const std::vector<Verdict> verdicts =
      Judge({ParseCriterion("event x: ids_kept"), ParseCriterion("HOTA >= 0.5")}, {{"HOTA", 0.7}});
  ASSERT_EQ(verdicts.size(), 1u);
  EXPECT_EQ(verdicts[0].criterion.metric, "HOTA");
  EXPECT_EQ(verdicts[0].status, Verdict::Status::kPass);
}

}  // namespace
}  // namespace tgrsim::harness
