#include "search/shrink.h"

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/script.h"

namespace tgrsim::search {
namespace shrink_test {

using ::testing::StartsWith;

// lookalikes_crossing with a sixth member, two strangers and two actions the event does not need
// (action 1 is the crossing). DISTANCE and SIDE are the searched parameters' values.
std::string ScenarioText(const std::string& distance, const std::string& side) {
  return R"(
name: shrink_me
seed: 22
duration_s: 26
group: {seed: 9, size: 6, same_cloth: true, outfit: white_black}
camera: {width_px: 320, height_px: 320}
hall:
  pillars: [{position: [10.5, 10.0]}, {position: [11.0, 5.0]}]
tour: {greeting_s: 60}
crowd: {greet_distance_m: 2.8}
script:
  strangers:
    - {start: [3, 3]}
    - {start: [4, 3]}
  actions:
    - {do: hold, person: 2, start_s: 2, for_s: 3}
    - {do: cross, person: 5, with: 3, distance_m: )" +
         distance + ", speed_mps: 0.35, side: " + side + R"(, start_s: 4, event: cross_p5_p3}
    - {do: walk_to, person: 101, point: [5, 5], start_s: 1, event: stranger_walk}
tracker: {type: tgrmpt}
pass:
  - "event cross_p5_p3: ids_kept"
)";
}

constexpr int kFrames = 650;  // 26 s at 25 Hz

// The space: the base at distance 1.2 on the left; the crossing's distance and side searched.
SearchSpace HandSpace() {
  SearchSpace space;
  space.base_scenario = harness::ParseScenarioYaml(ScenarioText("1.2", "left"), "base.yaml");
  Parameter distance;
  distance.key = "script.actions[1].distance_m";
  distance.kind = Parameter::Kind::kUniform;
  distance.low = 0.8;
  distance.high = 2.4;
  Parameter side;
  side.key = "script.actions[1].side";
  side.kind = Parameter::Kind::kChoice;
  side.choices = {YAML::Node("left"), YAML::Node("right")};
  side.choice_texts = {"left", "right"};
  space.parameters = {distance, side};
  space.objective.push_back({harness::ParseCriterion("event cross_p5_p3: ids_kept"), 2.0, 0});
  return space;
}

harness::Scenario FailingScenario() { return harness::ParseScenarioYaml(ScenarioText("2", "right"), "failing.yaml"); }

FailureSignature CrossSignature() { return {"event cross_p5_p3: ids_kept", "cross_p5_p3", "cross", {3, 5}, 200}; }

RunRecord FailingRecord() {
  RunRecord r;
  r.verdict = RunVerdict::kFail;
  r.premise_held = true;
  r.robustness = -0.5;
  r.failure = CrossSignature();
  r.frames = kFrames;
  return r;
}

// Frames of a scenario as a run of it would have them.
int FramesOf(const harness::Scenario& s) {
  return s.duration_s > 0 ? static_cast<int>(std::lround(s.duration_s * s.world.frame_rate_hz)) : kFrames;
}

bool HasTheCrossing(const harness::Scenario& s) {
  for (const sim::ScriptedAction& a : s.world.script.actions) {
    if (a.kind == sim::ActionKind::kCross && a.event == "cross_p5_p3" && a.person == 5 && a.with == 3) return true;
  }
  return false;
}

// A fake run: fails the same way whenever the crossing is still there; counts its calls.
struct FakeRuns {
  int calls{0};
  std::vector<harness::Scenario> seen;
  RunRecord operator()(const harness::Scenario& s) {
    ++calls;
    seen.push_back(s);
    RunRecord r;
    r.frames = FramesOf(s);
    if (HasTheCrossing(s)) {
      r.verdict = RunVerdict::kFail;
      r.premise_held = true;
      r.robustness = -0.5;
      r.failure = CrossSignature();
    } else {
      r.verdict = RunVerdict::kPass;
      r.premise_held = true;
      r.robustness = 0.5;
    }
    return r;
  }
};

TEST(ShrinkTest, TheScenariosOfTheTestAreValid) {
  EXPECT_NO_THROW(HandSpace().base_scenario.ValidateOrThrow());
  EXPECT_NO_THROW(FailingScenario().ValidateOrThrow());
  EXPECT_EQ(ActorCount(FailingScenario()), 8);  // six members, two strangers
}

TEST(ShrinkTest, EveryMoveHoldsWhenTheFailureNeedsOnlyTheCrossing) {
  const SearchSpace space = HandSpace();
  const harness::Scenario failing = FailingScenario();
  FakeRuns runs;
  const ShrinkOutcome out = Shrink(space, failing, FailingRecord(), 8, std::ref(runs));
  // 1: the tour ends a second after frame 200 (8 s): 9 s; 2: only the crossing; 3: five members,
  // no strangers; 4: distance 2 -> 1.6, side right -> left, distance 1.6 -> 1.4 -> 1.3 -> 1.25
  EXPECT_EQ(out.runs, 8);
  EXPECT_EQ(runs.calls, 8);
  EXPECT_DOUBLE_EQ(out.scenario.duration_s, 9.0);
  EXPECT_EQ(out.record.frames, 225);
  ASSERT_EQ(out.scenario.world.script.actions.size(), 1u);
  EXPECT_EQ(out.scenario.world.script.actions[0].event, "cross_p5_p3");
  EXPECT_EQ(out.scenario.world.group_size, 5);
  EXPECT_TRUE(out.scenario.world.script.strangers.empty());
  EXPECT_EQ(ActorCount(out.scenario), 5);
  EXPECT_NEAR(out.scenario.world.script.actions[0].distance_m, 1.25, 1e-12);
  EXPECT_EQ(out.scenario.world.script.actions[0].side, sim::Side::kLeft);
  EXPECT_EQ(out.record.verdict, RunVerdict::kFail);
  EXPECT_TRUE(out.record.failure.SameAs(CrossSignature()));
  ASSERT_EQ(out.steps.size(), 8u);
  EXPECT_EQ(out.steps[0], "duration_s 26 -> 9");
  EXPECT_EQ(out.steps[1], "actions 3 -> 1");
  EXPECT_EQ(out.steps[2], "actors 8 -> 5");
  EXPECT_EQ(out.steps[3], "script.actions[0].distance_m 2 -> 1.6");
  EXPECT_EQ(out.steps[4], "script.actions[0].side right -> left");
  EXPECT_EQ(out.steps[5], "script.actions[0].distance_m 1.6 -> 1.4");
  // 1.4 -> 1.3 -> 1.25, as the halving computes them (its text may carry binary noise)
  EXPECT_THAT(out.steps[6], StartsWith("script.actions[0].distance_m 1.4 -> "));
  EXPECT_THAT(out.steps[7], StartsWith("script.actions[0].distance_m "));
}

TEST(ShrinkTest, TheShrunkScenarioIsNeverLongerAndNeverHasMoreActors) {
  const SearchSpace space = HandSpace();
  const harness::Scenario failing = FailingScenario();
  for (int budget : {1, 2, 3, 5, 12}) {
    SCOPED_TRACE(budget);
    FakeRuns runs;
    const ShrinkOutcome out = Shrink(space, failing, FailingRecord(), budget, std::ref(runs));
    EXPECT_LE(out.record.frames, kFrames);
    EXPECT_LE(FramesOf(out.scenario), kFrames);
    EXPECT_LE(ActorCount(out.scenario), ActorCount(failing));
    EXPECT_TRUE(HasTheCrossing(out.scenario));
    EXPECT_EQ(out.runs, runs.calls);
    // the record is the shrunk scenario's run
    EXPECT_EQ(out.record.frames, FramesOf(out.scenario));
  }
}

TEST(ShrinkTest, AMoveThatMakesTheRunLongerIsNotKept) {
  const SearchSpace space = HandSpace();
  const harness::Scenario failing = FailingScenario();
  // fails the same way throughout, but a scenario without strangers runs longer than the original
  FakeRuns inner;
  auto evaluate = [&](const harness::Scenario& s) {
    RunRecord r = inner(s);
    if (s.world.script.strangers.empty()) r.frames = kFrames + 100;
    return r;
  };
  const ShrinkOutcome out = Shrink(space, failing, FailingRecord(), 4, evaluate);
  EXPECT_EQ(out.scenario.world.script.strangers.size(), 2u);
  EXPECT_EQ(out.scenario.world.group_size, 6);
  EXPECT_LE(out.record.frames, kFrames);
  for (const std::string& step : out.steps) EXPECT_EQ(step.rfind("actors", 0), std::string::npos) << step;
}

TEST(ShrinkTest, UnrelatedActionsAreDroppedAndTheCrossingKept) {
  const SearchSpace space = HandSpace();
  const harness::Scenario failing = FailingScenario();
  FakeRuns runs;
  const ShrinkOutcome out = Shrink(space, failing, FailingRecord(), 2, std::ref(runs));
  ASSERT_EQ(out.scenario.world.script.actions.size(), 1u);
  const sim::ScriptedAction& a = out.scenario.world.script.actions[0];
  EXPECT_EQ(a.kind, sim::ActionKind::kCross);
  EXPECT_EQ(a.person, 5);
  EXPECT_EQ(a.with, 3);
  EXPECT_DOUBLE_EQ(a.distance_m, 2.0);  // no budget left for the parameters
}

TEST(ShrinkTest, AParameterMovesTowardTheBasesValue) {
  const SearchSpace space = HandSpace();
  const harness::Scenario failing = FailingScenario();
  FakeRuns runs;
  const ShrinkOutcome out = Shrink(space, failing, FailingRecord(), 20, std::ref(runs));
  const double distance = out.scenario.world.script.actions.at(0).distance_m;
  EXPECT_LT(distance, 2.0);
  EXPECT_GE(distance, 1.2);
  EXPECT_LT(std::abs(distance - 1.2), 0.8 / 8);  // at least three halvings of the way
  EXPECT_EQ(out.scenario.world.script.actions.at(0).side, sim::Side::kLeft);
  EXPECT_LE(out.runs, 20);
}

TEST(ShrinkTest, AParameterMoveThatNoLongerFailsIsNotKept) {
  const SearchSpace space = HandSpace();
  const harness::Scenario failing = FailingScenario();
  // the failure needs a crossing at 1.7 m or further
  FakeRuns inner;
  auto evaluate = [&](const harness::Scenario& s) {
    RunRecord r = inner(s);
    if (HasTheCrossing(s)) {
      for (const sim::ScriptedAction& a : s.world.script.actions) {
        if (a.kind == sim::ActionKind::kCross && a.distance_m < 1.7) {
          r.verdict = RunVerdict::kPass;
          r.failure = {};
        }
      }
    }
    return r;
  };
  const ShrinkOutcome out = Shrink(space, failing, FailingRecord(), 20, evaluate);
  EXPECT_DOUBLE_EQ(out.scenario.world.script.actions.at(0).distance_m, 2.0);  // 1.6 passes: not kept
  EXPECT_EQ(out.record.verdict, RunVerdict::kFail);
}

TEST(ShrinkTest, MaxRunsBoundsTheEvaluations) {
  const SearchSpace space = HandSpace();
  const harness::Scenario failing = FailingScenario();
  for (int budget : {0, 1, 2, 3, 4, 6, 9}) {
    SCOPED_TRACE(budget);
    FakeRuns runs;
    const ShrinkOutcome out = Shrink(space, failing, FailingRecord(), budget, std::ref(runs));
    EXPECT_LE(runs.calls, budget);
    EXPECT_EQ(out.runs, runs.calls);
    EXPECT_LE(static_cast<int>(out.steps.size()), runs.calls);
  }
}

TEST(ShrinkTest, NoBudgetReturnsTheOriginal) {
  const SearchSpace space = HandSpace();
  const harness::Scenario failing = FailingScenario();
  FakeRuns runs;
  const ShrinkOutcome out = Shrink(space, failing, FailingRecord(), 0, std::ref(runs));
  EXPECT_EQ(runs.calls, 0);
  EXPECT_TRUE(out.steps.empty());
  EXPECT_EQ(harness::FormatScenarioYaml(out.scenario), harness::FormatScenarioYaml(failing));
}

TEST(ShrinkTest, WhenEveryCandidatePassesTheOriginalIsReturnedWithNoSteps) {
  const SearchSpace space = HandSpace();
  const harness::Scenario failing = FailingScenario();
  int calls = 0;
  auto passes = [&](const harness::Scenario& s) {
    ++calls;
    RunRecord r;
    r.verdict = RunVerdict::kPass;
    r.premise_held = true;
    r.robustness = 0.5;
    r.frames = FramesOf(s);
    return r;
  };
  const RunRecord failure = FailingRecord();
  const ShrinkOutcome out = Shrink(space, failing, failure, 10, passes);
  EXPECT_GT(calls, 0);
  EXPECT_EQ(out.runs, calls);
  EXPECT_TRUE(out.steps.empty());
  EXPECT_EQ(harness::FormatScenarioYaml(out.scenario), harness::FormatScenarioYaml(failing));
  EXPECT_EQ(out.record.verdict, RunVerdict::kFail);
  EXPECT_EQ(out.record.frames, kFrames);
  EXPECT_TRUE(out.record.failure.SameAs(failure.failure));
}

TEST(ShrinkTest, AFailureOfAnotherSignatureIsNotKept) {
  const SearchSpace space = HandSpace();
  const harness::Scenario failing = FailingScenario();
  // fails, but on other people
  auto other = [&](const harness::Scenario& s) {
    RunRecord r;
    r.verdict = RunVerdict::kFail;
    r.premise_held = true;
    r.robustness = -1.0;
    r.failure = CrossSignature();
    r.failure.people = {2, 5};
    r.frames = FramesOf(s);
    return r;
  };
  const ShrinkOutcome out = Shrink(space, failing, FailingRecord(), 10, other);
  EXPECT_TRUE(out.steps.empty());
  EXPECT_EQ(harness::FormatScenarioYaml(out.scenario), harness::FormatScenarioYaml(failing));
}

TEST(ActorCountTest, CountsTheGroupAndTheStrangers) {
  harness::Scenario s;
  s.world.group_size = 5;
  EXPECT_EQ(ActorCount(s), 5);
  s.world.script.strangers.resize(3);
  EXPECT_EQ(ActorCount(s), 8);
}

}  // namespace shrink_test
}  // namespace tgrsim::search
