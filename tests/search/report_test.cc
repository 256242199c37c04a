#include "search/report.h"

#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "harness/criteria.h"
#include "search/search.h"

namespace tgrsim::search {
namespace report_test {

using ::testing::HasSubstr;

Parameter UniformParameter(const std::string& key) {
  Parameter p;
  p.key = key;
  p.kind = Parameter::Kind::kUniform;
  p.low = 0.0;
  p.high = 1.0;
  return p;
}

// A space of `dims` uniform parameters named p0, p1, ... and one event criterion.
SearchSpace HandSpace(int dims) {
  SearchSpace space;
  for (int d = 0; d < dims; ++d) space.parameters.push_back(UniformParameter("p" + std::to_string(d)));
  space.objective.push_back({harness::ParseCriterion("event cross_p5_p3: ids_kept"), 2.0, 0});
  return space;
}

RunRecord Held(const Point& u, double robustness) {
  RunRecord r;
  r.u = u;
  r.premise_held = true;
  r.robustness = robustness;
  r.verdict = robustness < 0 ? RunVerdict::kFail : RunVerdict::kPass;
  return r;
}

RunRecord Failure(const Point& u, const std::vector<int>& people) {
  RunRecord r = Held(u, -1.0);
  r.failure = {"event cross_p5_p3: ids_kept", "cross_p5_p3", "cross", people, 240};
  return r;
}

TEST(WilsonIntervalTest, MatchesHandComputedIntervals) {
  const Interval none = WilsonInterval(0, 10);
  EXPECT_DOUBLE_EQ(none.low, 0.0);
  EXPECT_NEAR(none.high, 0.2775, 5e-4);
  const Interval half = WilsonInterval(5, 10);
  EXPECT_NEAR(half.low, 0.2366, 5e-4);
  EXPECT_NEAR(half.high, 0.7634, 5e-4);
  const Interval all = WilsonInterval(10, 10);
  EXPECT_NEAR(all.low, 0.7225, 5e-4);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
}

TEST(WilsonIntervalTest, MatchesNewcombesPublishedIntervals) {
  // Newcombe (1998), Statistics in Medicine 17:857, Table I, method 3 (score, no continuity correction)
  struct Case {
    int successes, trials;
    double low, high;
  };
  for (const Case& c :
       {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    SCOPED_TRACE(std::to_string(c.successes) + " of " + std::to_string(c.trials));
    const Interval i = WilsonInterval(c.successes, c.trials);
    EXPECT_NEAR(i.low, c.low, 5e-5);
    EXPECT_NEAR(i.high, c.high, 5e-5);
  }
}

TEST(WilsonIntervalTest, NoTrialsGiveTheWholeInterval) {
  const Interval i = WilsonInterval(0, 0);
  EXPECT_EQ(i.low, 0.0);
  EXPECT_EQ(i.high, 1.0);
}

TEST(WilsonIntervalTest, IsSymmetricBetweenSuccessesAndFailures) {
  for (int s = 0; s <= 13; ++s) {
    const Interval a = WilsonInterval(s, 13);
    const Interval b = WilsonInterval(13 - s, 13);
    EXPECT_NEAR(a.low, 1.0 - b.high, 1e-12) << s;
    EXPECT_NEAR(a.high, 1.0 - b.low, 1e-12) << s;
    EXPECT_LE(a.low, s / 13.0 + 1e-12);
    EXPECT_GE(a.high, s / 13.0 - 1e-12);  // 13 of 13: the high end is 1 less an ulp
  }
}

TEST(ResultsCsvTest, HasAHeaderAndOneRowPerRunWithCommasQuoted) {
  const SearchSpace space = HandSpace(2);
  RunRecord r = Failure({0.25, 0.5}, {3, 5});
  r.index = 3;
  r.round = 1;
  r.robustness = -0.75;
  r.premise_slack = 0.4;
  r.values = {"1.2", "[1, 2]"};
  r.terms = {{-1.5, "FAIL", -0.75}};
  r.frames = 650;
  r.ground_truth_hash = "abc";
  r.tracks_hash = "def";
  RunRecord premise;
  premise.index = 4;
  premise.round = 1;
  premise.verdict = RunVerdict::kPremise;
  premise.premise_slack = -0.25;
  premise.values = {"say \"hi\", then", "7"};
  premise.terms = {{kNaN, "NOT JUDGED", kNaN}};
  premise.frames = 650;
  premise.ground_truth_hash = "abc";
  premise.tracks_hash = "ghi";
  EXPECT_EQ(FormatResultsCsv(space, {r, premise}),
            "run,round,verdict,robustness,premise_slack,p0,p1,value: event cross_p5_p3: ids_kept,"
            "margin: event cross_p5_p3: ids_kept,failure,frames,ground_truth_hash,tracks_hash\n"
            "3,1,fail,-0.75,0.4,1.2,\"[1, 2]\",-1.5,-0.75,\"event cross_p5_p3: ids_kept [cross P3,P5]\",650,abc,def\n"
            "4,1,premise,,-0.25,\"say \"\"hi\"\", then\",7,,,,650,abc,ghi\n");
}

TEST(ResultsCsvTest, AKeyWithACommaIsQuotedInTheHeader) {
  SearchSpace space = HandSpace(1);
  space.parameters[0].key = "point[0,1]";
  EXPECT_THAT(FormatResultsCsv(space, {}), HasSubstr(",\"point[0,1]\","));
}

TEST(ResultsCsvTest, NumbersAreRoundedToSixDecimals) {
  const SearchSpace space = HandSpace(1);
  RunRecord r = Held({0.5}, 1.0 / 3.0);
  r.index = 1;
  r.round = 1;
  r.premise_slack = 0.1 + 0.2;  // 0.30000000000000004
  r.values = {"0.5"};
  r.terms = {{2.0 / 3.0, "PASS", 1.0 / 3.0}};
  const std::string csv = FormatResultsCsv(space, {r});
  EXPECT_THAT(csv, HasSubstr("\n1,1,pass,0.333333,0.3,0.5,0.666667,0.333333,,0,,\n"));
}

TEST(ParameterInfluenceTest, AParameterThatDeterminesTheRobustnessHasInfluenceOne) {
  // a 5 x 5 grid of bin centres; the robustness is p0's bin: every p1 bin holds the same values
  const SearchSpace space = HandSpace(2);
  std::vector<RunRecord> records;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) records.push_back(Held({(i + 0.5) / 5, (j + 0.5) / 5}, i - 2.0));
  }
  const std::vector<double> influence = ParameterInfluence(space, records);
  ASSERT_EQ(influence.size(), 2u);
  EXPECT_NEAR(influence[0], 1.0, 1e-12);
  EXPECT_NEAR(influence[1], 0.0, 1e-12);
}

TEST(ParameterInfluenceTest, MatchesAHandComputedCorrelationRatio) {
  // p0 in two bins: {1, 3} and {2, 6}; mean 3; between = 2 * (2 - 3)^2 + 2 * (4 - 3)^2 = 4;
  // total = 4 + 0 + 1 + 9 = 14; eta^2 = 4 / 14
  const SearchSpace space = HandSpace(1);
  const std::vector<RunRecord> records = {Held({0.05}, 1.0), Held({0.1}, 3.0), Held({0.9}, 2.0), Held({0.95}, 6.0)};
  EXPECT_NEAR(ParameterInfluence(space, records)[0], 4.0 / 14.0, 1e-12);
}

TEST(ParameterInfluenceTest, RunsWithoutARobustnessAreLeftOut) {
  const SearchSpace space = HandSpace(1);
  std::vector<RunRecord> records = {Held({0.05}, 1.0), Held({0.1}, 3.0), Held({0.9}, 2.0), Held({0.95}, 6.0)};
  RunRecord premise;
  premise.u = {0.5};
  premise.verdict = RunVerdict::kPremise;  // robustness NaN
  records.push_back(premise);
  EXPECT_NEAR(ParameterInfluence(space, records)[0], 4.0 / 14.0, 1e-12);
}

TEST(ParameterInfluenceTest, FewerThanFourRunsGiveNaN) {
  const SearchSpace space = HandSpace(2);
  const std::vector<double> influence =
      ParameterInfluence(space, {Held({0.1, 0.1}, 1.0), Held({0.5, 0.5}, 2.0), Held({0.9, 0.9}, 3.0)});
  ASSERT_EQ(influence.size(), 2u);
  EXPECT_TRUE(std::isnan(influence[0]));
  EXPECT_TRUE(std::isnan(influence[1]));
}

TEST(ParameterInfluenceTest, AConstantRobustnessGivesZero) {
  const SearchSpace space = HandSpace(1);
  EXPECT_EQ(ParameterInfluence(space, {Held({0.1}, 1.0), Held({0.3}, 1.0), Held({0.5}, 1.0), Held({0.9}, 1.0)})[0], 0.0);
}

TEST(CountDistinctFailuresTest, TwoFailuresInOneCellWithTheSameSignatureCountOnce) {
  const SearchSpace space = HandSpace(2);
  // kCellBins = 10: 0.51 and 0.58 are both in bin 5, 0.21 and 0.29 in bin 2
  EXPECT_EQ(CountDistinctFailures(space, {Failure({0.51, 0.21}, {3, 5}), Failure({0.58, 0.29}, {3, 5})}), 1);
}

TEST(CountDistinctFailuresTest, TheWindowAndTheKindDoNotMakeAFailureDistinct) {
  const SearchSpace space = HandSpace(1);
  RunRecord a = Failure({0.51}, {3, 5});
  RunRecord b = Failure({0.52}, {3, 5});
  b.failure.last_frame = 999;
  EXPECT_EQ(CountDistinctFailures(space, {a, b}), 1);
}

TEST(CountDistinctFailuresTest, FailuresInDifferentCellsCountTwice) {
  const SearchSpace space = HandSpace(2);
  EXPECT_EQ(CountDistinctFailures(space, {Failure({0.51, 0.21}, {3, 5}), Failure({0.61, 0.21}, {3, 5})}), 2);
  EXPECT_EQ(CountDistinctFailures(space, {Failure({0.51, 0.21}, {3, 5}), Failure({0.51, 0.31}, {3, 5})}), 2);
}

TEST(CountDistinctFailuresTest, FailuresWithDifferentSignaturesCountTwice) {
  const SearchSpace space = HandSpace(1);
  RunRecord other_criterion = Failure({0.52}, {3, 5});
  other_criterion.failure.criterion = "HOTA >= 0.5";
  other_criterion.failure.event = "";
  EXPECT_EQ(CountDistinctFailures(space, {Failure({0.51}, {3, 5}), Failure({0.52}, {2, 5})}), 2);
  EXPECT_EQ(CountDistinctFailures(space, {Failure({0.51}, {3, 5}), other_criterion}), 2);
}

TEST(CountDistinctFailuresTest, OnlyFailuresCount) {
  const SearchSpace space = HandSpace(1);
  RunRecord premise;
  premise.u = {0.5};
  premise.verdict = RunVerdict::kPremise;
  EXPECT_EQ(CountDistinctFailures(space, {Held({0.1}, 0.5), premise}), 0);
  EXPECT_EQ(CountDistinctFailures(space, {Held({0.1}, 0.5), premise, Failure({0.9}, {3, 5})}), 1);
}

TEST(CountDistinctFailuresTest, AChoiceHasOneCellPerValue) {
  SearchSpace space = HandSpace(0);
  Parameter side;
  side.key = "side";
  side.kind = Parameter::Kind::kChoice;
  side.choices = {YAML::Node("left"), YAML::Node("right")};
  side.choice_texts = {"left", "right"};
  space.parameters.push_back(side);
  // 0.05 and 0.45 are both `left` (10 bins would part them); 0.55 is `right`
  EXPECT_EQ(CountDistinctFailures(space, {Failure({0.05}, {3, 5}), Failure({0.45}, {3, 5})}), 1);
  EXPECT_EQ(CountDistinctFailures(space, {Failure({0.45}, {3, 5}), Failure({0.55}, {3, 5})}), 2);
}

}  // namespace report_test
}  // namespace tgrsim::search
