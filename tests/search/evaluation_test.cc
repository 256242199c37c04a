#include "search/evaluation.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/script.h"

namespace tgrsim::search {
namespace evaluation_test {

using ::testing::HasSubstr;
using Status = harness::Verdict::Status;

// A space with only an objective: (criterion text, scale) per term.
SearchSpace ObjectiveSpace(const std::vector<std::pair<std::string, double>>& terms) {
  SearchSpace space;
  for (const auto& [text, scale] : terms) space.objective.push_back({harness::ParseCriterion(text), scale, 0});
  return space;
}

// A figure verdict as harness::Judge gives it.
harness::Verdict FigureVerdict(const std::string& text, double value, Status status) {
  harness::Verdict v;
  v.criterion = harness::ParseCriterion(text);
  v.value = value;
  v.status = status;
  v.passed = status == Status::kPass;
  v.margin_s = kNaN;
  v.first_frame = 1;
  v.last_frame = 650;
  return v;
}

// An event verdict as harness::JudgeEvents gives it.
harness::Verdict EventVerdict(const std::string& text, double margin_s, Status status, int last_frame) {
  harness::Verdict v;
  v.criterion = harness::ParseCriterion(text);
  v.value = kNaN;
  v.status = status;
  v.passed = status == Status::kPass;
  v.margin_s = margin_s;
  v.first_frame = 100;
  v.last_frame = last_frame;
  return v;
}

harness::EventOutcome CrossEvent(bool realised, double premise_slack) {
  harness::EventOutcome e;
  e.name = "cross_p5_p3";
  e.kind = sim::ActionKind::kCross;
  e.people = {5, 3};
  e.realised = realised;
  e.premise_slack = premise_slack;
  return e;
}

const harness::Scenario kAnyScenario;

TEST(AssessTest, AFigureBelowItsAtLeastThresholdFailsByTheScaledDistance) {
  const SearchSpace space = ObjectiveSpace({{"HOTA >= 0.5", 0.1}});
  harness::RunResult result;
  result.verdicts = {FigureVerdict("HOTA >= 0.5", 0.4, Status::kFail)};
  result.timings.frames = 650;
  result.ground_truth_hash = "0123456789abcdef";
  result.tracks_hash = "fedcba9876543210";
  const RunRecord r = Assess(space, kAnyScenario, result);
  ASSERT_EQ(r.terms.size(), 1u);
  EXPECT_DOUBLE_EQ(r.terms[0].value, 0.4);
  EXPECT_EQ(r.terms[0].status, "FAIL");
  EXPECT_NEAR(r.terms[0].margin, -1.0, 1e-12);  // (0.4 - 0.5) / 0.1
  EXPECT_TRUE(r.premise_held);
  EXPECT_TRUE(std::isnan(r.premise_slack));  // no scripted event
  EXPECT_NEAR(r.robustness, -1.0, 1e-12);
  EXPECT_NEAR(r.ranking, -1.0, 1e-12);
  EXPECT_EQ(r.verdict, RunVerdict::kFail);
  EXPECT_EQ(r.failure.criterion, "HOTA >= 0.5");
  EXPECT_EQ(r.failure.event, "");
  EXPECT_EQ(r.failure.Text(), "HOTA >= 0.5");
  EXPECT_EQ(r.failure.last_frame, 650);
  EXPECT_EQ(r.frames, 650);
  EXPECT_EQ(r.ground_truth_hash, "0123456789abcdef");
  EXPECT_EQ(r.tracks_hash, "fedcba9876543210");
}

TEST(AssessTest, AFigureAboveItsAtMostThresholdFailsByTheScaledDistance) {
  const SearchSpace space = ObjectiveSpace({{"IDSW <= 2", 1.0}});
  harness::RunResult result;
  result.verdicts = {FigureVerdict("IDSW <= 2", 5, Status::kFail)};
  const RunRecord r = Assess(space, kAnyScenario, result);
  EXPECT_DOUBLE_EQ(r.terms[0].margin, -3.0);  // (2 - 5) / 1
  EXPECT_DOUBLE_EQ(r.robustness, -3.0);
  EXPECT_EQ(r.verdict, RunVerdict::kFail);
}

TEST(AssessTest, APassingFigureHasAPositiveMarginAndPasses) {
  const SearchSpace space = ObjectiveSpace({{"HOTA > 0.5", 0.1}, {"IDSW < 4", 2.0}});
  harness::RunResult result;
  result.verdicts = {FigureVerdict("HOTA > 0.5", 0.75, Status::kPass), FigureVerdict("IDSW < 4", 1, Status::kPass)};
  const RunRecord r = Assess(space, kAnyScenario, result);
  EXPECT_NEAR(r.terms[0].margin, 2.5, 1e-12);  // (0.75 - 0.5) / 0.1
  EXPECT_DOUBLE_EQ(r.terms[1].margin, 1.5);    // (4 - 1) / 2
  EXPECT_DOUBLE_EQ(r.robustness, 1.5);         // the least margin
  EXPECT_DOUBLE_EQ(r.ranking, 1.5);
  EXPECT_EQ(r.verdict, RunVerdict::kPass);
  EXPECT_EQ(r.failure.criterion, "");
}

TEST(AssessTest, AnEventCriterionsMarginIsItsSecondsOverTheScale) {
  const SearchSpace space = ObjectiveSpace({{"event cross_p5_p3: ids_kept", 2.0}});
  harness::RunResult result;
  result.verdicts = {EventVerdict("event cross_p5_p3: ids_kept", -1.5, Status::kFail, 240)};
  result.events = {CrossEvent(true, 0.4)};
  const RunRecord r = Assess(space, kAnyScenario, result);
  EXPECT_DOUBLE_EQ(r.terms[0].value, -1.5);  // the margin in seconds
  EXPECT_DOUBLE_EQ(r.terms[0].margin, -0.75);
  EXPECT_TRUE(r.premise_held);
  EXPECT_DOUBLE_EQ(r.premise_slack, 0.4);
  EXPECT_EQ(r.verdict, RunVerdict::kFail);
  // the signature: the criterion, its event, the event's kind and its people, sorted
  EXPECT_EQ(r.failure.criterion, "event cross_p5_p3: ids_kept");
  EXPECT_EQ(r.failure.event, "cross_p5_p3");
  EXPECT_EQ(r.failure.event_kind, "cross");
  EXPECT_EQ(r.failure.people, (std::vector<int>{3, 5}));
  EXPECT_EQ(r.failure.last_frame, 240);
  EXPECT_EQ(r.failure.Text(), "event cross_p5_p3: ids_kept [cross P3,P5]");
}

TEST(AssessTest, TheSignatureNamesTheTermThatFailedByTheMost) {
  const SearchSpace space = ObjectiveSpace({{"HOTA >= 0.5", 0.1}, {"event cross_p5_p3: ids_kept", 2.0}});
  harness::RunResult result;
  result.verdicts = {FigureVerdict("HOTA >= 0.5", 0.45, Status::kFail),
                     EventVerdict("event cross_p5_p3: ids_kept", -3.0, Status::kFail, 240)};
  result.events = {CrossEvent(true, 0.4)};
  const RunRecord r = Assess(space, kAnyScenario, result);
  EXPECT_NEAR(r.terms[0].margin, -0.5, 1e-12);
  EXPECT_DOUBLE_EQ(r.terms[1].margin, -1.5);
  EXPECT_DOUBLE_EQ(r.robustness, -1.5);
  EXPECT_EQ(r.failure.criterion, "event cross_p5_p3: ids_kept");
}

TEST(AssessTest, AnEventThatDidNotHappenGivesPremiseRankedAfterEveryHeldRun) {
  const SearchSpace space = ObjectiveSpace({{"event cross_p5_p3: ids_kept", 2.0}});
  auto ranking_at = [&](double slack) {
    harness::RunResult result;
    result.verdicts = {EventVerdict("event cross_p5_p3: ids_kept", kNaN, Status::kNotJudged, 0)};
    result.events = {CrossEvent(false, slack)};
    const RunRecord r = Assess(space, kAnyScenario, result);
    EXPECT_EQ(r.verdict, RunVerdict::kPremise);
    EXPECT_FALSE(r.premise_held);
    EXPECT_TRUE(std::isnan(r.robustness));
    EXPECT_TRUE(std::isnan(r.terms[0].margin));
    EXPECT_EQ(r.terms[0].status, "NOT JUDGED");
    EXPECT_EQ(r.failure.criterion, "");
    return r.ranking;
  };
  const double near_miss = ranking_at(-0.2);
  const double far_miss = ranking_at(-0.9);
  EXPECT_GT(near_miss, 1000.0);
  EXPECT_GT(far_miss, near_miss);
  EXPECT_NEAR(near_miss, 1000.2, 1e-9);
  EXPECT_NEAR(far_miss, 1000.9, 1e-9);
}

TEST(AssessTest, AnEventThatNeverStartedRanksAsAFullMiss) {
  const SearchSpace space = ObjectiveSpace({{"event cross_p5_p3: ids_kept", 2.0}});
  harness::RunResult result;
  result.verdicts = {EventVerdict("event cross_p5_p3: ids_kept", kNaN, Status::kNotJudged, 0)};
  result.events = {CrossEvent(false, kNaN)};
  const RunRecord r = Assess(space, kAnyScenario, result);
  EXPECT_EQ(r.verdict, RunVerdict::kPremise);
  EXPECT_DOUBLE_EQ(r.premise_slack, -1.0);
  EXPECT_DOUBLE_EQ(r.ranking, 1001.0);
}

TEST(AssessTest, AFigureFailureBesideANotJudgedEventCriterionIsAFailureWhenTheEventsHappened) {
  // every event happened and HOTA failed: tgrsim run exits 1, so the search counts a failure
  const SearchSpace space = ObjectiveSpace({{"HOTA >= 0.5", 0.1}, {"event cross_p5_p3: ids_kept", 2.0}});
  harness::RunResult result;
  result.verdicts = {FigureVerdict("HOTA >= 0.5", 0.2, Status::kFail),
                     EventVerdict("event cross_p5_p3: ids_kept", kNaN, Status::kNotJudged, 240)};
  result.events = {CrossEvent(true, 0.3)};
  const RunRecord r = Assess(space, kAnyScenario, result);
  EXPECT_EQ(r.verdict, RunVerdict::kFail);
  EXPECT_TRUE(r.premise_held);
  EXPECT_NEAR(r.robustness, -3.0, 1e-12);  // (0.2 - 0.5) / 0.1
  EXPECT_TRUE(std::isnan(r.terms[1].margin));
  EXPECT_EQ(r.failure.criterion, "HOTA >= 0.5");
}

TEST(AssessTest, AnInconclusiveVerdictGivesPremise) {
  const SearchSpace space = ObjectiveSpace({{"event cross_p5_p3: ids_kept", 2.0}});
  harness::RunResult result;
  result.verdicts = {EventVerdict("event cross_p5_p3: ids_kept", kNaN, Status::kInconclusive, 240)};
  result.events = {CrossEvent(true, 0.3)};
  const RunRecord r = Assess(space, kAnyScenario, result);
  EXPECT_EQ(r.verdict, RunVerdict::kPremise);
  EXPECT_EQ(r.terms[0].status, "INCONCLUSIVE");
}

TEST(AssessTest, AMissingFigureFailsWithoutAMarginAndGivesPremise) {
  // harness::Judge fails a criterion whose figure is NaN; the search cannot say by how much
  const SearchSpace space = ObjectiveSpace({{"HOTA >= 0.5", 0.1}});
  harness::RunResult result;
  result.verdicts = {FigureVerdict("HOTA >= 0.5", kNaN, Status::kFail)};
  const RunRecord r = Assess(space, kAnyScenario, result);
  EXPECT_TRUE(std::isnan(r.terms[0].margin));
  EXPECT_EQ(r.verdict, RunVerdict::kPremise);
}

TEST(FailureSignatureTest, SameAsComparesCriterionEventAndPeopleOnly) {
  const FailureSignature a{"event x: ids_kept", "x", "cross", {3, 5}, 200};
  FailureSignature b = a;
  b.last_frame = 300;
  b.event_kind = "swap";
  EXPECT_TRUE(a.SameAs(b));
  b.people = {3, 4};
  EXPECT_FALSE(a.SameAs(b));
  FailureSignature c = a;
  c.criterion = "event x: no_group_id";
  EXPECT_FALSE(a.SameAs(c));
}

// A record with every field set, NaN in some.
RunRecord FullRecord() {
  RunRecord r;
  r.index = 12;
  r.round = 2;
  r.u = {0.1, 1.0 / 3.0, std::nextafter(1.0, 0.0)};
  r.values = {"1.0560", "7", "left, or \"right\""};
  r.terms = {{-1.5, "FAIL", -0.75}, {kNaN, "NOT JUDGED", kNaN}, {0.62, "PASS", 1.2}};
  r.premise_held = true;
  r.premise_slack = kNaN;
  r.robustness = -0.75;
  r.ranking = -0.75;
  r.verdict = RunVerdict::kFail;
  r.failure = {"event cross_p5_p3: ids_kept", "cross_p5_p3", "cross", {3, 5}, 240};
  r.frames = 650;
  r.ground_truth_hash = "0123456789abcdef";
  r.tracks_hash = "fedcba9876543210";
  r.seconds = 12.25;
  return r;
}

// NaN equals NaN here.
bool SameNumber(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

TEST(RecordJsonTest, ARecordReadsBackWithEveryFieldNaNIncluded) {
  const RunRecord r = FullRecord();
  const RunRecord back = RecordFromJson(RecordToJson(r), "runs/00012.json");
  EXPECT_EQ(back.index, 12);
  EXPECT_EQ(back.round, 2);
  EXPECT_EQ(back.u, r.u);  // every bit
  EXPECT_EQ(back.values, r.values);
  ASSERT_EQ(back.terms.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_TRUE(SameNumber(back.terms[k].value, r.terms[k].value)) << k;
    EXPECT_EQ(back.terms[k].status, r.terms[k].status) << k;
    EXPECT_TRUE(SameNumber(back.terms[k].margin, r.terms[k].margin)) << k;
  }
  EXPECT_TRUE(back.premise_held);
  EXPECT_TRUE(std::isnan(back.premise_slack));
  EXPECT_EQ(back.robustness, -0.75);
  EXPECT_EQ(back.ranking, -0.75);
  EXPECT_EQ(back.verdict, RunVerdict::kFail);
  EXPECT_EQ(back.failure.criterion, r.failure.criterion);
  EXPECT_EQ(back.failure.event, r.failure.event);
  EXPECT_EQ(back.failure.event_kind, r.failure.event_kind);
  EXPECT_EQ(back.failure.people, r.failure.people);
  EXPECT_EQ(back.failure.last_frame, 240);
  EXPECT_EQ(back.frames, 650);
  EXPECT_EQ(back.ground_truth_hash, r.ground_truth_hash);
  EXPECT_EQ(back.tracks_hash, r.tracks_hash);
  EXPECT_EQ(back.seconds, 12.25);
  // and writes back to the same text
  EXPECT_EQ(RecordToJson(back), RecordToJson(r));
}

TEST(RecordJsonTest, APremiseRecordReadsBackWithoutAFailure) {
  RunRecord r = FullRecord();
  r.verdict = RunVerdict::kPremise;
  r.premise_held = false;
  r.premise_slack = -0.4;
  r.robustness = kNaN;
  r.ranking = 1000.4;
  r.failure = {};
  const RunRecord back = RecordFromJson(RecordToJson(r), "runs/00012.json");
  EXPECT_EQ(back.verdict, RunVerdict::kPremise);
  EXPECT_FALSE(back.premise_held);
  EXPECT_EQ(back.premise_slack, -0.4);
  EXPECT_TRUE(std::isnan(back.robustness));
  EXPECT_EQ(back.ranking, 1000.4);
  EXPECT_EQ(back.failure.criterion, "");
  EXPECT_TRUE(back.failure.people.empty());
}

TEST(RecordJsonTest, GarbageIsRefusedNamingTheLabel) {
  for (const std::string& text :
       {std::string("not json at all"), std::string("{\"index\": 1}"), std::string("[1, 2]"), std::string("")}) {
    SCOPED_TRACE(text);
    try {
      RecordFromJson(text, "runs/00007.json");
      FAIL() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_THAT(error.what(), HasSubstr("runs/00007.json"));
    }
  }
}

TEST(RecordJsonTest, AnUnknownVerdictIsRefusedNamingTheLabelAndTheVerdict) {
  std::string text = RecordToJson(FullRecord());
  const std::string from = "\"verdict\": \"fail\"";
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, from.size(), "\"verdict\": \"maybe\"");
  try {
    RecordFromJson(text, "runs/00003.json");
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("runs/00003.json"));
    EXPECT_THAT(error.what(), HasSubstr("'maybe'"));
  }
}

TEST(RunVerdictTest, NamesArePassFailPremise) {
  EXPECT_STREQ(NamesOf(RunVerdict{}).Name(RunVerdict::kPass), "pass");
  EXPECT_STREQ(NamesOf(RunVerdict{}).Name(RunVerdict::kFail), "fail");
  EXPECT_STREQ(NamesOf(RunVerdict{}).Name(RunVerdict::kPremise), "premise");
}

TEST(AssessTest, AnEventFailureWithoutAMarginFailsByItsWholeWindow) {
  // same_id_within when the id never came back: JudgeEvents gives FAIL and no margin_s; the search
  // counts it a failure by the window's length: frames 100-349 at 25 fps = 10 s, scale 2 -> -5
  const SearchSpace space = ObjectiveSpace({{"event cross_p5_p3: same_id_within 1.0", 2.0}});
  harness::RunResult result;
  result.verdicts = {EventVerdict("event cross_p5_p3: same_id_within 1.0", kNaN, Status::kFail, 349)};
  result.events = {CrossEvent(true, 0.5)};
  harness::Scenario scenario;
  scenario.world.frame_rate_hz = 25.0;
  const RunRecord r = Assess(space, scenario, result);
  EXPECT_EQ(r.verdict, RunVerdict::kFail);
  EXPECT_NEAR(r.terms[0].margin, -5.0, 1e-12);
  EXPECT_NEAR(r.robustness, -5.0, 1e-12);
  EXPECT_EQ(r.failure.event, "cross_p5_p3");
}

TEST(AssessTest, AFailureBesideATermThatJudgedNothingIsAFailure) {
  // as tgrsim run decides (a failed criterion outweighs an inconclusive one): exit 1, so a failure
  const SearchSpace space =
      ObjectiveSpace({{"event cross_p5_p3: same_id_within 1.0", 1.0}, {"event cross_p5_p3: ids_kept", 2.0}});
  harness::RunResult result;
  result.verdicts = {EventVerdict("event cross_p5_p3: same_id_within 1.0", kNaN, Status::kInconclusive, 349),
                     EventVerdict("event cross_p5_p3: ids_kept", -0.88, Status::kFail, 349)};
  result.events = {CrossEvent(true, 0.2)};
  const RunRecord r = Assess(space, kAnyScenario, result);
  EXPECT_EQ(r.verdict, RunVerdict::kFail);
  EXPECT_NEAR(r.robustness, -0.44, 1e-12);
  EXPECT_EQ(r.failure.criterion, "event cross_p5_p3: ids_kept");
}

}  // namespace evaluation_test
}  // namespace tgrsim::search
