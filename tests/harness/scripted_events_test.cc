#include "harness/scripted_events.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tgrsim::harness {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kScriptedEventsFrameS = 0.04;  // 25 fps
constexpr double kScriptedEventsNaN = std::numeric_limits<double>::quiet_NaN();

// The tour time of a 1-based frame (frame 1 at 0 s).
double ScriptedEventsTime(int frame) { return (frame - 1) * kScriptedEventsFrameS; }

// n frames 0.04 s apart; every person of `ids` in view, fully visible, standing at (id, 5) in the
// world, 2 + id m in front of the camera, with a box of its own: [100 id, 100 id + 100] x [100, 300]
// px (neighbours' boxes touch but do not overlap).
std::vector<FrameRecord> ScriptedEventsFrames(int n, const std::vector<int>& ids = {1, 2, 3, 4, 5}) {
  std::vector<FrameRecord> frames;
  for (int k = 1; k <= n; ++k) {
    FrameRecord r;
    r.frame = k;
    r.time_s = ScriptedEventsTime(k);
    for (int id : ids) {
      sim::PersonTruth p;
      p.id = id;
      p.in_view = true;
      p.visibility = 1.0;
      p.p_W = Eigen::Vector3d(id, 5.0, 0.0);
      p.p_C = Eigen::Vector3d(0.0, 0.0, 2.0 + id);
      p.wb_amodal = {100.0 * id, 100.0, 100.0 * id + 100.0, 300.0};
      r.people.push_back(p);
    }
    frames.push_back(r);
  }
  return frames;
}

// The ground truth of person `id` in a 1-based frame.
sim::PersonTruth& ScriptedEventsPerson(std::vector<FrameRecord>& frames, int frame, int id) {
  for (sim::PersonTruth& p : frames.at(static_cast<size_t>(frame - 1)).people) {
    if (p.id == id) return p;
  }
  throw std::logic_error("no person " + std::to_string(id));
}

// Applies `change` to person `id` in frames first..last (1-based, inclusive).
template <class Change>
void ScriptedEventsSet(std::vector<FrameRecord>& frames, int id, int first, int last, Change change) {
  for (int f = first; f <= last; ++f) change(ScriptedEventsPerson(frames, f, id));
}

// A record with the action's start, main window and end at these frames (0: never).
sim::ActionRecord ScriptedEventsRecord(int start, int hold_first, int hold_last, int end) {
  auto time = [](int frame) { return frame == 0 ? kScriptedEventsNaN : ScriptedEventsTime(frame); };
  sim::ActionRecord r;
  r.started_s = time(start);
  r.hold_start_s = time(hold_first);
  r.hold_end_s = time(hold_last);
  r.ended_s = time(end);
  return r;
}

sim::ScriptedAction ScriptedEventsAction(sim::ActionKind kind, int person, const std::string& event) {
  sim::ScriptedAction a;
  a.kind = kind;
  a.person = person;
  a.start_s = 0.0;
  a.event = event;
  return a;
}

// Checks one action (group of 5) and returns its outcome.
EventOutcome ScriptedEventsCheck(const sim::ScriptedAction& action, const sim::ActionRecord& record,
                                 const std::vector<FrameRecord>& frames, double min_visibility = 0.2) {
  sim::ScriptConfig script;
  script.actions = {action};
  const std::vector<EventOutcome> out = CheckEvents(script, {record}, frames, 5, min_visibility);
  if (out.size() != 1) throw std::logic_error("expected one outcome");
  return out[0];
}

// --- CheckEvents: the premises, each rule both ways ---

TEST(ScriptedEventsTest, HideBehindIsRealisedWhenHiddenForAtLeast80PercentOfTheHold) {
  std::vector<FrameRecord> frames = ScriptedEventsFrames(200);
  // hold frames 11..110 (100 frames): 10 visible, 40 out of view, 50 at visibility 0.05 -> 90% hidden
  ScriptedEventsSet(frames, 3, 11, 20, [](sim::PersonTruth& p) { p.visibility = 0.5; });
  ScriptedEventsSet(frames, 3, 21, 60, [](sim::PersonTruth& p) { p.in_view = false; });
  ScriptedEventsSet(frames, 3, 61, 110, [](sim::PersonTruth& p) { p.visibility = 0.05; });
  sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kHideBehind, 3, "hide3");
  a.place = "pillar 1";
  a.line = 12;
  const EventOutcome e = ScriptedEventsCheck(a, ScriptedEventsRecord(5, 11, 110, 110), frames);
  EXPECT_EQ(e.name, "hide3");
  EXPECT_EQ(e.kind, sim::ActionKind::kHideBehind);
  EXPECT_EQ(e.line, 12);
  EXPECT_THAT(e.people, ElementsAre(3));
  EXPECT_EQ(e.start_frame, 5);
  EXPECT_EQ(e.end_frame, 110);
  EXPECT_EQ(e.hold_first, 11);
  EXPECT_EQ(e.hold_last, 110);
  EXPECT_TRUE(e.realised) << e.finding;
  EXPECT_NEAR(e.premise_slack, 0.9 - 0.8, 1e-9);
  EXPECT_THAT(e.finding, HasSubstr("90%"));
}

TEST(ScriptedEventsTest, HideBehindVisibleFor46PercentIsNotRealised) {
  std::vector<FrameRecord> frames = ScriptedEventsFrames(200);
  // hold frames 11..110: 40 at visibility 0.5, 6 at exactly 0.1 (not hidden: hidden is < 0.1), 54 at 0
  ScriptedEventsSet(frames, 3, 11, 50, [](sim::PersonTruth& p) { p.visibility = 0.5; });
  ScriptedEventsSet(frames, 3, 51, 56, [](sim::PersonTruth& p) { p.visibility = 0.1; });
  ScriptedEventsSet(frames, 3, 57, 110, [](sim::PersonTruth& p) { p.visibility = 0.0; });
  // hidden outside the hold: does not count
  ScriptedEventsSet(frames, 3, 111, 200, [](sim::PersonTruth& p) { p.in_view = false; });
  sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kHideBehind, 3, "hide3");
  a.place = "pillar 1";
  const EventOutcome e = ScriptedEventsCheck(a, ScriptedEventsRecord(5, 11, 110, 110), frames);
  EXPECT_FALSE(e.realised);
  EXPECT_NEAR(e.premise_slack, 0.54 - 0.8, 1e-9);
  EXPECT_THAT(e.finding, HasSubstr("person 3"));
  EXPECT_THAT(e.finding, HasSubstr("visible for 46%"));
  EXPECT_THAT(e.finding, HasSubstr("20%"));  // allowed
}

// A swap of persons 2 and 3 from (4, 5) and (6, 5), ending at frame 100; both hidden at once in
// frames both_first..both_last; person 3 ends at p3_end.
std::vector<FrameRecord> ScriptedEventsSwapFrames(int both_first, int both_last, const Eigen::Vector3d& p3_end) {
  std::vector<FrameRecord> frames = ScriptedEventsFrames(200);
  // person 2 hidden from 10 frames earlier, person 3 until 10 frames later: alone does not count
  ScriptedEventsSet(frames, 2, both_first - 10, both_last, [](sim::PersonTruth& p) { p.in_view = false; });
  ScriptedEventsSet(frames, 3, both_first, both_last + 10, [](sim::PersonTruth& p) { p.visibility = 0.02; });
  // both hidden after the action's end: does not count either
  ScriptedEventsSet(frames, 2, 150, 189, [](sim::PersonTruth& p) { p.in_view = false; });
  ScriptedEventsSet(frames, 3, 150, 189, [](sim::PersonTruth& p) { p.in_view = false; });
  ScriptedEventsSet(frames, 2, 100, 200, [](sim::PersonTruth& p) { p.p_W = Eigen::Vector3d(6.3, 5.0, 0.0); });
  ScriptedEventsSet(frames, 3, 100, 200, [&](sim::PersonTruth& p) { p.p_W = p3_end; });
  return frames;
}

sim::ActionRecord ScriptedEventsSwapRecord(int start, int hold_first, int hold_last, int end) {
  sim::ActionRecord r = ScriptedEventsRecord(start, hold_first, hold_last, end);
  r.start_W = {Eigen::Vector2d(4.0, 5.0), Eigen::Vector2d(6.0, 5.0)};
  return r;
}

TEST(ScriptedEventsTest, SwapBehindAnObstacleNeedsBothHiddenHalfASecondAndEachAtTheOthersPlace) {
  sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kSwap, 2, "swap_p2_p3");
  a.with = 3;
  a.place = "case 1";
  const sim::ActionRecord record = ScriptedEventsSwapRecord(10, 40, 60, 100);
  {
    // both hidden frames 40..59: 20 frames = 0.8 s; ends 0.3 m (person 2) and 0.2 m (person 3) off
    const EventOutcome e = ScriptedEventsCheck(a, record, ScriptedEventsSwapFrames(40, 59, Eigen::Vector3d(4.0, 5.2, 0.0)));
    EXPECT_THAT(e.people, ElementsAre(2, 3));
    EXPECT_TRUE(e.realised) << e.finding;
    // min(place: (0.6 - 0.3) / 0.6, hidden: 0.8 / 0.5 - 1)
    EXPECT_NEAR(e.premise_slack, 0.5, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("0.8 s"));
    EXPECT_THAT(e.finding, HasSubstr("0.30 m"));
  }
  {
    // both hidden frames 40..49 only: 0.4 s
    const EventOutcome e = ScriptedEventsCheck(a, record, ScriptedEventsSwapFrames(40, 49, Eigen::Vector3d(4.0, 5.2, 0.0)));
    EXPECT_FALSE(e.realised);
    EXPECT_NEAR(e.premise_slack, 0.4 / 0.5 - 1.0, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("0.4 s"));
  }
  {
    // hidden long enough, but person 3 ends 1 m from where person 2 started
    const EventOutcome e = ScriptedEventsCheck(a, record, ScriptedEventsSwapFrames(40, 59, Eigen::Vector3d(4.0, 6.0, 0.0)));
    EXPECT_FALSE(e.realised);
    EXPECT_NEAR(e.premise_slack, (0.6 - 1.0) / 0.6, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("1.00 m"));
  }
}

TEST(ScriptedEventsTest, SwapInTheOpenNeedsEachWithin60CentimetresOfTheOthersStart) {
  sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kSwap, 2, "swap_open");
  a.with = 3;
  // a swap in the open: its window is the walk (frames 10..60)
  const sim::ActionRecord record = ScriptedEventsSwapRecord(10, 10, 60, 60);
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(100);
    ScriptedEventsSet(frames, 2, 60, 100, [](sim::PersonTruth& p) { p.p_W = Eigen::Vector3d(6.0, 5.25, 0.0); });
    ScriptedEventsSet(frames, 3, 60, 100, [](sim::PersonTruth& p) { p.p_W = Eigen::Vector3d(4.2, 5.0, 0.0); });
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_TRUE(e.realised) << e.finding;
    EXPECT_NEAR(e.premise_slack, (0.6 - 0.25) / 0.6, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("0.25 m"));
  }
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(100);
    ScriptedEventsSet(frames, 2, 60, 100, [](sim::PersonTruth& p) { p.p_W = Eigen::Vector3d(6.9, 5.0, 0.0); });
    ScriptedEventsSet(frames, 3, 60, 100, [](sim::PersonTruth& p) { p.p_W = Eigen::Vector3d(4.0, 5.0, 0.0); });
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_FALSE(e.realised);
    EXPECT_NEAR(e.premise_slack, (0.6 - 0.9) / 0.6, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("0.90 m"));
  }
}

TEST(ScriptedEventsTest, CrossInFrontOfAnotherNeedsTheBoxCoveredNearerForAThirdOfASecond) {
  sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kCross, 1, "cross_p1_p4");
  a.with = 4;
  const sim::ActionRecord record = ScriptedEventsRecord(10, 10, 50, 50);  // the walk across: frames 10..50
  // person 4's box is [400, 500] x [100, 300] at 6 m; person 1 at 3 m
  auto covering = [](sim::PersonTruth& p) { p.wb_amodal = {420.0, 100.0, 520.0, 300.0}; };  // 80% of person 4's box
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(100);
    ScriptedEventsSet(frames, 1, 20, 29, covering);  // 10 frames counted: 0.4 s
    ScriptedEventsSet(frames, 1, 30, 34, covering);  // covering, but farther than person 4
    ScriptedEventsSet(frames, 1, 30, 34, [](sim::PersonTruth& p) { p.p_C = Eigen::Vector3d(0.0, 0.0, 8.0); });
    ScriptedEventsSet(frames, 1, 35, 39, [](sim::PersonTruth& p) { p.wb_amodal = {480.0, 100.0, 580.0, 300.0}; });  // 20%
    ScriptedEventsSet(frames, 1, 40, 44, covering);  // covering, but person 4 is out of view
    ScriptedEventsSet(frames, 4, 40, 44, [](sim::PersonTruth& p) { p.in_view = false; });
    ScriptedEventsSet(frames, 1, 55, 70, covering);  // after the walk
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_THAT(e.people, ElementsAre(1, 4));
    EXPECT_TRUE(e.realised) << e.finding;
    EXPECT_NEAR(e.premise_slack, 0.4 / 0.3 - 1.0, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("0.40 s"));
  }
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(100);
    ScriptedEventsSet(frames, 1, 20, 24, covering);  // 5 frames: 0.2 s
    ScriptedEventsSet(frames, 1, 25, 34, covering);
    ScriptedEventsSet(frames, 1, 25, 34, [](sim::PersonTruth& p) { p.p_C = Eigen::Vector3d(0.0, 0.0, 8.0); });
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_FALSE(e.realised);
    EXPECT_NEAR(e.premise_slack, 0.2 / 0.3 - 1.0, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("0.20 s"));
  }
}

// (Working-tree change to CheckEvents, not yet committed: the covered person must be in the
// considered ground truth when the walk across begins.)
TEST(ScriptedEventsTest, CrossInFrontOfSomeoneNotInTheConsideredGroundTruthIsNotRealised) {
  sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kCross, 1, "cross_p1_p4");
  a.with = 4;
  std::vector<FrameRecord> frames = ScriptedEventsFrames(100);
  ScriptedEventsSet(frames, 1, 20, 39, [](sim::PersonTruth& p) { p.wb_amodal = {420.0, 100.0, 520.0, 300.0}; });
  ScriptedEventsPerson(frames, 10, 4).visibility = 0.1;  // below min_visibility 0.2 as the walk begins
  const EventOutcome e = ScriptedEventsCheck(a, ScriptedEventsRecord(10, 10, 50, 50), frames);
  EXPECT_FALSE(e.realised);
  EXPECT_LT(e.premise_slack, 0.0);
  EXPECT_THAT(e.finding, HasSubstr("person 4 was not in the considered ground truth"));
}

TEST(ScriptedEventsTest, CrossAloneNeedsTheCrosserInViewFor80PercentOfTheWalk) {
  const sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kCross, 1, "cross_p1");
  std::vector<FrameRecord> frames = ScriptedEventsFrames(100);
  // walk frames 10..59 (50): 15 out of view -> 70% in view
  ScriptedEventsSet(frames, 1, 10, 24, [](sim::PersonTruth& p) { p.in_view = false; });
  const EventOutcome e = ScriptedEventsCheck(a, ScriptedEventsRecord(10, 10, 59, 59), frames);
  EXPECT_THAT(e.people, ElementsAre(1));
  EXPECT_FALSE(e.realised);
  EXPECT_NEAR(e.premise_slack, 0.7 - 0.8, 1e-9);
  EXPECT_THAT(e.finding, HasSubstr("70%"));
}

TEST(ScriptedEventsTest, LeaveViewNeedsOutOfViewFor90PercentAndBackInViewAtTheEnd) {
  const sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kLeaveView, 2, "away2");
  const sim::ActionRecord record = ScriptedEventsRecord(10, 30, 79, 100);  // absence frames 30..79 (50)
  auto out = [](sim::PersonTruth& p) { p.in_view = false; };
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(200);
    ScriptedEventsSet(frames, 2, 33, 79, out);  // 47 of 50
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_TRUE(e.realised) << e.finding;
    EXPECT_NEAR(e.premise_slack, 0.94 - 0.9, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("94%"));
  }
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(200);
    ScriptedEventsSet(frames, 2, 40, 79, out);  // 40 of 50
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_FALSE(e.realised);
    EXPECT_NEAR(e.premise_slack, 0.8 - 0.9, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("80%"));
  }
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(200);
    ScriptedEventsSet(frames, 2, 30, 79, out);
    ScriptedEventsSet(frames, 2, 95, 200, out);  // still out of view when the action ended (frame 100)
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_FALSE(e.realised);
    EXPECT_THAT(e.finding, HasSubstr("not back in view"));
  }
}

TEST(ScriptedEventsTest, LeaveGroupNeedsOutOfTheConsideredGroundTruthFor90Percent) {
  const sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kLeaveGroup, 5, "gone5");
  const sim::ActionRecord record = ScriptedEventsRecord(10, 30, 129, 150);  // away frames 30..129 (100)
  const double min_visibility = 0.25;
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(200);
    ScriptedEventsSet(frames, 5, 30, 79, [](sim::PersonTruth& p) { p.in_view = false; });      // 50
    ScriptedEventsSet(frames, 5, 80, 121, [](sim::PersonTruth& p) { p.visibility = 0.2; });    // 42 below 0.25
    ScriptedEventsSet(frames, 5, 122, 129, [](sim::PersonTruth& p) { p.visibility = 0.25; });  // 8 considered
    const EventOutcome e = ScriptedEventsCheck(a, record, frames, min_visibility);
    EXPECT_TRUE(e.realised) << e.finding;
    EXPECT_NEAR(e.premise_slack, 0.92 - 0.9, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("92%"));
  }
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(200);
    ScriptedEventsSet(frames, 5, 30, 79, [](sim::PersonTruth& p) { p.in_view = false; });
    ScriptedEventsSet(frames, 5, 80, 114, [](sim::PersonTruth& p) { p.visibility = 0.2; });  // 35
    const EventOutcome e = ScriptedEventsCheck(a, record, frames, min_visibility);
    EXPECT_FALSE(e.realised);
    EXPECT_NEAR(e.premise_slack, 0.85 - 0.9, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("85%"));
  }
}

TEST(ScriptedEventsTest, AtViewBorderNeedsVisibilityBetween20And80PercentFor80PercentOfTheHold) {
  const sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kAtViewBorder, 1, "border1");
  const sim::ActionRecord record = ScriptedEventsRecord(10, 20, 69, 70);  // hold frames 20..69 (50)
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(100);
    ScriptedEventsSet(frames, 1, 20, 29, [](sim::PersonTruth& p) { p.visibility = 0.2; });  // the bounds count
    ScriptedEventsSet(frames, 1, 30, 39, [](sim::PersonTruth& p) { p.visibility = 0.8; });
    ScriptedEventsSet(frames, 1, 40, 61, [](sim::PersonTruth& p) { p.visibility = 0.5; });
    ScriptedEventsSet(frames, 1, 62, 69, [](sim::PersonTruth& p) { p.visibility = 0.9; });  // 8 too visible
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_TRUE(e.realised) << e.finding;
    EXPECT_NEAR(e.premise_slack, 0.84 - 0.8, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("84%"));
  }
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(100);
    ScriptedEventsSet(frames, 1, 20, 59, [](sim::PersonTruth& p) { p.visibility = 0.5; });
    ScriptedEventsSet(frames, 1, 55, 59, [](sim::PersonTruth& p) { p.in_view = false; });   // 5 out of view
    ScriptedEventsSet(frames, 1, 60, 69, [](sim::PersonTruth& p) { p.visibility = 0.1; });  // 10 too little
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_FALSE(e.realised);
    EXPECT_NEAR(e.premise_slack, 0.7 - 0.8, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("70%"));
  }
}

// Person 4 moves by step_m (x) from frame f - 1 to f for every f in first..last, and stands otherwise.
std::vector<FrameRecord> ScriptedEventsWalkingFrames(int first, int last, double step_m, int slow_first = 0, int slow_last = -1) {
  std::vector<FrameRecord> frames = ScriptedEventsFrames(100);
  double x = 4.0;
  for (int f = 1; f <= 100; ++f) {
    if (f >= first && f <= last) x += step_m;
    if (f >= slow_first && f <= slow_last) x += 0.004;  // 0.1 m/s: standing
    ScriptedEventsPerson(frames, f, 4).p_W.x() = x;
  }
  return frames;
}

TEST(ScriptedEventsTest, HoldNeedsSlowerThanAFifthMetrePerSecondFor90Percent) {
  const sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kHold, 4, "stand4");
  // hold frames 20..70: 51 steps (frame 19 -> 20 ... 69 -> 70)
  const sim::ActionRecord record = ScriptedEventsRecord(20, 20, 70, 70);
  {
    // 3 steps at 0.25 m/s
    const EventOutcome e = ScriptedEventsCheck(a, record, ScriptedEventsWalkingFrames(30, 32, 0.01, 50, 59));
    EXPECT_TRUE(e.realised) << e.finding;
    EXPECT_NEAR(e.premise_slack, 48.0 / 51.0 - 0.9, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("94%"));
  }
  {
    // 10 steps at 0.5 m/s
    const EventOutcome e = ScriptedEventsCheck(a, record, ScriptedEventsWalkingFrames(30, 39, 0.02, 50, 59));
    EXPECT_FALSE(e.realised);
    EXPECT_NEAR(e.premise_slack, 41.0 / 51.0 - 0.9, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("80%"));
  }
}

TEST(ScriptedEventsTest, WalkToWithAHoldNeedsTheArrivalWithin60CentimetresOfTheTarget) {
  sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kWalkTo, 3, "walk3");
  a.for_s = 2.0;
  sim::ActionRecord record = ScriptedEventsRecord(10, 60, 110, 110);  // arrives at frame 60, stands 2 s
  record.target_W = {Eigen::Vector2d(8.0, 4.0)};
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(200);
    ScriptedEventsSet(frames, 3, 60, 110, [](sim::PersonTruth& p) { p.p_W = Eigen::Vector3d(8.3, 4.4, 0.0); });
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_TRUE(e.realised) << e.finding;
    EXPECT_NEAR(e.premise_slack, (0.6 - 0.5) / 0.6, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("0.50 m"));
  }
  {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(200);
    ScriptedEventsSet(frames, 3, 60, 110, [](sim::PersonTruth& p) { p.p_W = Eigen::Vector3d(9.0, 4.0, 0.0); });
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_FALSE(e.realised);
    EXPECT_NEAR(e.premise_slack, (0.6 - 1.0) / 0.6, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("1.00 m"));
  }
}

// A walk_to without a hold: the ScriptRunner records the main window from the walk's start
// (hold_start_s = started_s) to the arrival (hold_end_s = ended_s), see tests/sim/script_test.cc.
// The rule (RealisationRules::place_error_m: "ends this close to the place it went for") is about
// where the walk ends.
TEST(ScriptedEventsTest, WalkToWithoutAHoldIsJudgedWhereTheWalkEnds) {
  sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kWalkTo, 3, "walk3");
  sim::ActionRecord record = ScriptedEventsRecord(10, 10, 60, 60);
  record.target_W = {Eigen::Vector2d(8.0, 4.0)};
  std::vector<FrameRecord> frames = ScriptedEventsFrames(100);
  for (int f = 1; f <= 100; ++f) {
    // from (3, 4) at frame 10 straight to (8.1, 4) at frame 60, then standing there
    const double s = std::clamp((f - 10) / 50.0, 0.0, 1.0);
    ScriptedEventsPerson(frames, f, 3).p_W = Eigen::Vector3d(3.0 + s * 5.1, 4.0, 0.0);
  }
  const EventOutcome e = ScriptedEventsCheck(a, record, frames);
  EXPECT_TRUE(e.realised) << e.finding;
  EXPECT_NEAR(e.premise_slack, (0.6 - 0.1) / 0.6, 1e-9);
  EXPECT_THAT(e.finding, HasSubstr("0.10 m"));
}

// Pans the head linearly through (frame, pan) points; other frames keep pan 0.
void ScriptedEventsPan(std::vector<FrameRecord>& frames, const std::vector<std::pair<int, double>>& points_deg) {
  for (size_t k = 1; k < points_deg.size(); ++k) {
    const auto [f0, a0] = points_deg[k - 1];
    const auto [f1, a1] = points_deg[k];
    for (int f = f0; f <= f1; ++f) {
      frames[static_cast<size_t>(f - 1)].pan_rad = (a0 + (a1 - a0) * (f - f0) / (f1 - f0)) * std::numbers::pi / 180.0;
    }
  }
}

TEST(ScriptedEventsTest, HeadSweepNeedsBothSidesReached90PercentWithGroupMembersInView) {
  sim::ScriptedAction a = ScriptedEventsAction(sim::ActionKind::kHeadSweep, 0, "sweep");
  a.amplitude_deg = 60.0;
  const sim::ActionRecord record = ScriptedEventsRecord(10, 10, 70, 70);
  auto frames_with = [](double high_deg, double low_deg) {
    std::vector<FrameRecord> frames = ScriptedEventsFrames(100, {1, 2, 3, 4, 5, 101});
    ScriptedEventsPan(frames, {{10, 0.0}, {30, high_deg}, {55, low_deg}, {70, 0.0}});
    frames[4].pan_rad = 1.5;    // frame 5, before the sweep: does not count
    frames[79].pan_rad = -1.5;  // frame 80, after it
    // at the start (frame 10): person 4 out of view, person 5 below min_visibility 0.2
    ScriptedEventsPerson(frames, 10, 4).in_view = false;
    ScriptedEventsPerson(frames, 10, 5).visibility = 0.1;
    return frames;
  };
  {
    const EventOutcome e = ScriptedEventsCheck(a, record, frames_with(58.0, -56.0));
    EXPECT_THAT(e.people, ElementsAre(1, 2, 3));  // group members considered at the start; not the stranger
    EXPECT_TRUE(e.realised) << e.finding;
    EXPECT_NEAR(e.premise_slack, 56.0 / 60.0 - 0.9, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("+-56 deg"));
    EXPECT_THAT(e.finding, HasSubstr("54 deg"));  // needed
  }
  {
    const EventOutcome e = ScriptedEventsCheck(a, record, frames_with(45.0, -58.0));
    EXPECT_FALSE(e.realised);
    EXPECT_NEAR(e.premise_slack, 45.0 / 60.0 - 0.9, 1e-9);
    EXPECT_THAT(e.finding, HasSubstr("+-45 deg"));
  }
  {
    std::vector<FrameRecord> frames = frames_with(58.0, -56.0);
    for (int id = 1; id <= 3; ++id) ScriptedEventsPerson(frames, 10, id).in_view = false;
    const EventOutcome e = ScriptedEventsCheck(a, record, frames);
    EXPECT_TRUE(e.people.empty());
    EXPECT_FALSE(e.realised);
    EXPECT_THAT(e.finding, HasSubstr("no group member was in view"));
  }
}

TEST(ScriptedEventsTest, AnActionThatNeverStartedOrDidNotEndIsNotRealised) {
  sim::ScriptConfig script;
  script.actions = {ScriptedEventsAction(sim::ActionKind::kHold, 1, "never"),
                    ScriptedEventsAction(sim::ActionKind::kHold, 2, ""),  // no event: not checked
                    ScriptedEventsAction(sim::ActionKind::kHold, 3, "unfinished"),
                    ScriptedEventsAction(sim::ActionKind::kHold, 4, "no_record")};
  const std::vector<sim::ActionRecord> records = {sim::ActionRecord{}, ScriptedEventsRecord(5, 5, 20, 20),
                                                  ScriptedEventsRecord(10, 12, 0, 0)};  // none for the last
  const std::vector<EventOutcome> out = CheckEvents(script, records, ScriptedEventsFrames(50), 5, 0.2);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].name, "never");
  EXPECT_EQ(out[0].start_frame, 0);
  EXPECT_EQ(out[0].end_frame, 0);
  EXPECT_FALSE(out[0].realised);
  EXPECT_THAT(out[0].finding, HasSubstr("never started"));
  EXPECT_EQ(out[1].name, "unfinished");
  EXPECT_EQ(out[1].start_frame, 10);
  EXPECT_EQ(out[1].end_frame, 0);
  EXPECT_FALSE(out[1].realised);
  EXPECT_THAT(out[1].finding, HasSubstr("did not end"));
  EXPECT_THAT(out[1].finding, HasSubstr("frame 10"));
  EXPECT_EQ(out[2].name, "no_record");
  EXPECT_FALSE(out[2].realised);
  EXPECT_THAT(out[2].finding, HasSubstr("never started"));
}

// --- JudgeEvents: the criteria on hand-built id timelines ---

// A timeline of `frames` frames in which nobody is in the considered ground truth (-2).
metrics::IdTimeline ScriptedEventsTimeline(const std::vector<int>& gt_ids, int frames) {
  metrics::IdTimeline t;
  t.gt_ids = gt_ids;
  t.assigned.assign(gt_ids.size(), std::vector<int>(static_cast<size_t>(frames), -2));
  return t;
}

// Sets person gt_id's entry in frames first..last (1-based, inclusive).
void ScriptedEventsAssign(metrics::IdTimeline& t, int gt_id, int first, int last, int value) {
  for (size_t r = 0; r < t.gt_ids.size(); ++r) {
    if (t.gt_ids[r] != gt_id) continue;
    for (int f = first; f <= last; ++f) t.assigned[r].at(static_cast<size_t>(f - 1)) = value;
  }
}

EventOutcome ScriptedEventsOutcome(const std::string& name, std::vector<int> people, int start, int hold_first, int hold_last,
                                   int end, bool realised = true) {
  EventOutcome e;
  e.name = name;
  e.people = std::move(people);
  e.start_frame = start;
  e.hold_first = hold_first;
  e.hold_last = hold_last;
  e.end_frame = end;
  e.realised = realised;
  return e;
}

constexpr double kScriptedEventsFps = 25.0;
constexpr double kScriptedEventsWindowS = 1.0;  // grace_s + settle_s: 25 frames

Verdict ScriptedEventsJudge(const std::string& criterion, const EventOutcome& event, const metrics::IdTimeline& timeline) {
  const std::vector<Verdict> out =
      JudgeEvents({ParseCriterion(criterion)}, {event}, timeline, kScriptedEventsFps, kScriptedEventsWindowS, 5);
  if (out.size() != 1) throw std::logic_error("expected one verdict");
  return out[0];
}

// Person 2 hides (event frames 30..60): id 7 in frames 1..40, out of the considered ground truth
// 41..64, unmatched 65..66, then matched again from 67.
metrics::IdTimeline ScriptedEventsHideTimeline() {
  metrics::IdTimeline t = ScriptedEventsTimeline({1, 2}, 120);
  ScriptedEventsAssign(t, 1, 1, 120, 3);
  ScriptedEventsAssign(t, 2, 1, 40, 7);
  ScriptedEventsAssign(t, 2, 65, 66, -1);
  ScriptedEventsAssign(t, 2, 67, 120, 7);
  return t;
}

TEST(ScriptedEventsTest, IdsKeptPassesWhenTheIdAfterTheReturnIsTheOneBefore) {
  const EventOutcome e = ScriptedEventsOutcome("hide2", {2}, 30, 35, 60, 60);
  const Verdict v = ScriptedEventsJudge("event hide2: ids_kept", e, ScriptedEventsHideTimeline());
  EXPECT_EQ(v.status, Verdict::Status::kPass);
  EXPECT_TRUE(v.passed);
  EXPECT_EQ(v.value, 1.0);
  // before: from start - 25 = 5; after: from the return (frame 65) to 65 + 25 = 90
  EXPECT_EQ(v.first_frame, 5);
  EXPECT_EQ(v.last_frame, 90);
  EXPECT_EQ(v.frames_judged, 24);              // matched frames 67..90
  EXPECT_NEAR(v.margin_s, 24.0 / 25.0, 1e-9);  // id 7 held frames 67..90
  EXPECT_THAT(v.detail, HasSubstr("P2 7 -> 7"));
}

TEST(ScriptedEventsTest, IdsKeptFailsWhenTheIdChangedAfterTheEvent) {
  metrics::IdTimeline t = ScriptedEventsHideTimeline();
  ScriptedEventsAssign(t, 2, 75, 120, 9);  // 7 for 67..74, then 9
  const EventOutcome e = ScriptedEventsOutcome("hide2", {2}, 30, 35, 60, 60);
  const Verdict v = ScriptedEventsJudge("event hide2: ids_kept", e, t);
  EXPECT_EQ(v.status, Verdict::Status::kFail);
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.value, 0.0);
  EXPECT_EQ(v.first_frame, 5);
  EXPECT_EQ(v.last_frame, 90);
  EXPECT_EQ(v.frames_judged, 24);
  EXPECT_NEAR(v.margin_s, -16.0 / 25.0, 1e-9);  // the wrong id held frames 75..90
  EXPECT_THAT(v.detail, HasSubstr("P2 7 -> 9"));
}

TEST(ScriptedEventsTest, IdsKeptIsInconclusiveWhenThePersonIsNeverMatchedAfterTheEvent) {
  metrics::IdTimeline t = ScriptedEventsTimeline({1, 2}, 120);
  ScriptedEventsAssign(t, 2, 1, 40, 7);
  ScriptedEventsAssign(t, 2, 101, 120, -1);  // back in the ground truth at 101, never matched
  const EventOutcome e = ScriptedEventsOutcome("hide2", {2}, 30, 35, 60, 60);
  const Verdict v = ScriptedEventsJudge("event hide2: ids_kept", e, t);
  EXPECT_EQ(v.status, Verdict::Status::kInconclusive);
  EXPECT_FALSE(v.passed);
  EXPECT_TRUE(std::isnan(v.value));
  EXPECT_TRUE(std::isnan(v.margin_s));
  EXPECT_EQ(v.first_frame, 5);
  EXPECT_EQ(v.last_frame, 120);  // 101 + 25, cut at the sequence's end
  EXPECT_EQ(v.frames_judged, 0);
}

TEST(ScriptedEventsTest, IdsKeptIsNotJudgedWhenTheEventWasNotRealised) {
  const EventOutcome e = ScriptedEventsOutcome("hide2", {2}, 30, 35, 60, 60, /*realised=*/false);
  const Verdict v = ScriptedEventsJudge("event hide2: ids_kept", e, ScriptedEventsHideTimeline());
  EXPECT_EQ(v.status, Verdict::Status::kNotJudged);
  EXPECT_FALSE(v.passed);
  EXPECT_TRUE(std::isnan(v.value));
  EXPECT_EQ(v.frames_judged, 0);
  EXPECT_THAT(v.detail, HasSubstr("not realised"));
}

// Documented: INCONCLUSIVE is "it judged no frame" (criteria.h, Verdict::Status) / "found no
// frame to judge" (scripted_events.h). A swap where one actor was judged and lost its id is a FAIL
// even when the other actor was not matched again.
TEST(ScriptedEventsTest, IdsKeptFailsWhenOneActorFailedAndTheOtherWasNotMatchedAgain) {
  metrics::IdTimeline t = ScriptedEventsTimeline({1, 2, 3}, 120);
  ScriptedEventsAssign(t, 2, 1, 120, 7);
  ScriptedEventsAssign(t, 2, 61, 120, 9);  // person 2: 7 before, 9 after
  ScriptedEventsAssign(t, 3, 1, 40, 8);
  ScriptedEventsAssign(t, 3, 41, 120, -1);  // person 3: never matched after
  const EventOutcome e = ScriptedEventsOutcome("swap_p2_p3", {2, 3}, 30, 40, 50, 60);
  const Verdict v = ScriptedEventsJudge("event swap_p2_p3: ids_kept", e, t);
  EXPECT_EQ(v.frames_judged, 26);  // person 2, frames 60..85
  EXPECT_EQ(v.status, Verdict::Status::kFail) << NamesOf(v.status).Name(v.status);
}

// Person 1 leaves the view (event frames 20..100, absence 40..80): id 5 in frames 1..35, out of the
// considered ground truth 36..84, back (unmatched) at 85, id 8 in 87..89, id 5 from 90 on.
metrics::IdTimeline ScriptedEventsAbsenceTimeline(int frames = 150) {
  metrics::IdTimeline t = ScriptedEventsTimeline({1, 2}, frames);
  ScriptedEventsAssign(t, 2, 1, frames, 3);
  ScriptedEventsAssign(t, 1, 1, 35, 5);
  ScriptedEventsAssign(t, 1, 85, 86, -1);
  ScriptedEventsAssign(t, 1, 87, 89, 8);
  ScriptedEventsAssign(t, 1, 90, frames, 5);
  return t;
}

TEST(ScriptedEventsTest, SameIdWithinPassesWithTheTimeToSpare) {
  const EventOutcome e = ScriptedEventsOutcome("away1", {1}, 20, 40, 80, 100);
  const Verdict v = ScriptedEventsJudge("event away1: same_id_within 1", e, ScriptedEventsAbsenceTimeline());
  EXPECT_EQ(v.status, Verdict::Status::kPass);
  EXPECT_TRUE(v.passed);
  // the window: from the return (85) for 1 s = 25 frames
  EXPECT_EQ(v.first_frame, 85);
  EXPECT_EQ(v.last_frame, 109);
  EXPECT_EQ(v.frames_judged, 23);  // matched frames 87..109
  // id 5 back and held from frame 90: 5 frames (0.2 s) after the return, 1 s allowed
  EXPECT_NEAR(v.margin_s, 1.0 - 5.0 / 25.0, 1e-9);
  EXPECT_THAT(v.detail, HasSubstr("frame 90"));
}

TEST(ScriptedEventsTest, SameIdWithinFailsWhenTheIdComesBackTooLate) {
  metrics::IdTimeline t = ScriptedEventsAbsenceTimeline();
  ScriptedEventsAssign(t, 1, 87, 119, 8);  // id 5 only from frame 120
  const EventOutcome e = ScriptedEventsOutcome("away1", {1}, 20, 40, 80, 100);
  const Verdict v = ScriptedEventsJudge("event away1: same_id_within 1", e, t);
  EXPECT_EQ(v.status, Verdict::Status::kFail);
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.first_frame, 85);
  EXPECT_EQ(v.last_frame, 109);
  EXPECT_EQ(v.frames_judged, 23);
  // back at 120, 11 frames after the window's last frame (109)
  EXPECT_NEAR(v.margin_s, -11.0 / 25.0, 1e-9);
  EXPECT_LT(v.margin_s, 0.0);
}

TEST(ScriptedEventsTest, SameIdWithinIsInconclusiveWithoutAMatchOrAWholeWindow) {
  const EventOutcome e = ScriptedEventsOutcome("away1", {1}, 20, 40, 80, 100);
  {
    metrics::IdTimeline t = ScriptedEventsAbsenceTimeline();
    ScriptedEventsAssign(t, 1, 85, 150, -1);  // back in the ground truth, never matched
    const Verdict v = ScriptedEventsJudge("event away1: same_id_within 1", e, t);
    EXPECT_EQ(v.status, Verdict::Status::kInconclusive);
    EXPECT_EQ(v.frames_judged, 0);
    EXPECT_TRUE(std::isnan(v.margin_s));
  }
  {
    // the sequence ends at frame 100, inside the 1 s window after the return
    const Verdict v = ScriptedEventsJudge("event away1: same_id_within 1", e, ScriptedEventsAbsenceTimeline(100));
    EXPECT_EQ(v.status, Verdict::Status::kInconclusive);
    EXPECT_EQ(v.first_frame, 85);
    EXPECT_EQ(v.last_frame, 100);
  }
}

// A stranger (101) with id 9 in frames 10..50, unmatched 51..60; group members 1 and 2 hold ids 3
// and 4; another stranger (102) holds id 12.
metrics::IdTimeline ScriptedEventsStrangerTimeline() {
  metrics::IdTimeline t = ScriptedEventsTimeline({1, 2, 101, 102}, 60);
  ScriptedEventsAssign(t, 1, 1, 60, 3);
  ScriptedEventsAssign(t, 2, 1, 60, 4);
  ScriptedEventsAssign(t, 101, 10, 50, 9);
  ScriptedEventsAssign(t, 101, 51, 60, -1);
  ScriptedEventsAssign(t, 102, 1, 60, 12);
  return t;
}

TEST(ScriptedEventsTest, NoGroupIdPassesWhenTheStrangerKeepsToIdsOfItsOwn) {
  metrics::IdTimeline t = ScriptedEventsStrangerTimeline();
  ScriptedEventsAssign(t, 101, 48, 50, 12);  // another stranger's id: not a group member's
  const EventOutcome e = ScriptedEventsOutcome("s1", {101}, 10, 10, 50, 50);
  const Verdict v = ScriptedEventsJudge("event s1: no_group_id", e, t);
  EXPECT_EQ(v.status, Verdict::Status::kPass);
  EXPECT_EQ(v.first_frame, 1);
  EXPECT_EQ(v.last_frame, 60);
  EXPECT_EQ(v.frames_judged, 41);  // matched frames 10..50
  EXPECT_THAT(v.detail, HasSubstr("{9 12}"));
}

TEST(ScriptedEventsTest, NoGroupIdFailsWhenTheStrangerGetsAGroupMembersId) {
  metrics::IdTimeline t = ScriptedEventsStrangerTimeline();
  ScriptedEventsAssign(t, 101, 51, 55, 3);  // person 1's id
  const EventOutcome e = ScriptedEventsOutcome("s1", {101}, 10, 10, 50, 50);
  const Verdict v = ScriptedEventsJudge("event s1: no_group_id", e, t);
  EXPECT_EQ(v.status, Verdict::Status::kFail);
  EXPECT_FALSE(v.passed);
  EXPECT_EQ(v.frames_judged, 46);
  EXPECT_THAT(v.detail, HasSubstr("{3} that group members held"));
}

TEST(ScriptedEventsTest, JudgeEventsLeavesFigureCriteriaAlone) {
  const EventOutcome e = ScriptedEventsOutcome("hide2", {2}, 30, 35, 60, 60);
  const std::vector<Verdict> out = JudgeEvents({ParseCriterion("HOTA >= 0.5"), ParseCriterion("event hide2: ids_kept")}, {e},
                                               ScriptedEventsHideTimeline(), kScriptedEventsFps, kScriptedEventsWindowS, 5);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].criterion.event, "hide2");
}

}  // namespace
}  // namespace tgrsim::harness
