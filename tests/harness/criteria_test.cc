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

}  // namespace
}  // namespace tgrsim::harness
