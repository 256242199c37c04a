#include "metrics/id_events.h"

#include <cmath>

#include <gtest/gtest.h>

#include "metrics/clear.h"
#include "tests/metrics/test_sequences.h"

namespace tgrsim::metrics {
namespace {

using testing::Box;
using testing::Prepare;

// Person 1 is tracked as 7 (frames 1-10), leaves the view (11-39), comes back at 40, unmatched
// for a frame, then tracked as 9: a re-appearance without its old id, and an id switch at 41.
// Person 2 is tracked as 8, lost in frames 21-30 while in view, then found again as 8.
TEST(IdEventsTest, ScriptedSequenceGivesTheEventsByHand) {
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  for (int f = 1; f <= 50; ++f) {
    if (f <= 10 || f >= 40) gt.push_back(Box(f, 1, 100, 100, 50, 150));
    gt.push_back(Box(f, 2, 400, 100, 50, 150));
    if (f <= 10) tracker.push_back(Box(f, 7, 102, 101, 50, 150));
    if (f >= 41) tracker.push_back(Box(f, 9, 101, 99, 50, 150));
    if (f <= 20 || f > 30) tracker.push_back(Box(f, 8, 401, 100, 50, 150));
  }
  const IdTimeline timeline = ComputeIdTimeline(Prepare(gt, tracker, 50));
  ASSERT_EQ(timeline.gt_ids, (std::vector<int>{1, 2}));
  EXPECT_EQ(timeline.assigned[0][0], 7);
  EXPECT_EQ(timeline.assigned[0][20], -2);
  EXPECT_EQ(timeline.assigned[0][39], -1);
  EXPECT_EQ(timeline.assigned[0][40], 9);
  EXPECT_EQ(timeline.assigned[1][25], -1);
  ASSERT_EQ(timeline.events.size(), 3u);
  const IdEvent& lost = timeline.events[0];
  EXPECT_EQ(lost.kind, IdEventKind::kLost);
  EXPECT_EQ(lost.frame, 21);
  EXPECT_EQ(lost.gt_id, 2);
  EXPECT_EQ(lost.previous_tracker_id, 8);
  const IdEvent& back = timeline.events[1];
  EXPECT_EQ(back.kind, IdEventKind::kReappearance);
  EXPECT_EQ(back.frame, 40);
  EXPECT_EQ(back.absent_frames, 29);
  EXPECT_EQ(back.previous_tracker_id, 7);
  EXPECT_EQ(back.tracker_id, 9);
  EXPECT_FALSE(back.recovered);
  const IdEvent& change = timeline.events[2];
  EXPECT_EQ(change.kind, IdEventKind::kIdSwitch);
  EXPECT_EQ(change.frame, 41);
  EXPECT_EQ(change.previous_tracker_id, 7);
  EXPECT_EQ(change.tracker_id, 9);
  EXPECT_EQ(timeline.reappearances, 1);
  EXPECT_EQ(timeline.ReappearSameIdShare(), 0.0);
  EXPECT_EQ(timeline.id_switches, 1);
  EXPECT_EQ(timeline.lost, 1);
}

TEST(IdEventsTest, AShortGapIsNoReappearanceAndTheOldIdCountsAsRecovered) {
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  for (int f = 1; f <= 100; ++f) {
    if (f <= 10 || (f >= 20 && f <= 30) || f >= 70) gt.push_back(Box(f, 3, 100, 100, 50, 150));
    if (f <= 10 || (f >= 20 && f <= 30) || f >= 75) tracker.push_back(Box(f, 5, 100, 100, 50, 150));
  }
  const IdTimeline timeline = ComputeIdTimeline(Prepare(gt, tracker, 100));
  ASSERT_EQ(timeline.reappearances, 1);  // the 9-frame gap is shorter than 25 frames
  EXPECT_EQ(timeline.events.back().frame, 70);
  EXPECT_TRUE(timeline.events.back().recovered);  // id 5 again 5 frames later, within the grace
  EXPECT_EQ(timeline.ReappearSameIdShare(), 1.0);
  EXPECT_TRUE(std::isnan(ComputeIdTimeline(Prepare(gt, {}, 100)).ReappearSameIdShare()));
}

// Re-entries judged twice: by the first id and by the id held 1 s later; id switches close to an
// entry or exit counted apart from those while the person stays in the ground truth.
TEST(IdEventsTest, ReentriesAreJudgedAfterOneSecondAndBorderSwitchesCountedApart) {
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  // person 1: frames 1-100, out 101-140, back 141-300. Tracker: id 5, then on re-entry id 6 for 10
  // frames (a transient at the border) and id 5 again from frame 151; then at frame 250 id 7 until the
  // end (a switch 51 frames before the end of the sequence: not an exit, the person does not leave).
  // person 2: frames 1-300, out 201-230 (re-entry at 231); tracker id 8, then id 9 from 231 on for
  // good; a switch to 10 at frame 60 and back to 8 at 61 while in view (two settled switches).
  for (int f = 1; f <= 300; ++f) {
    if (f <= 100 || f >= 141) gt.push_back(Box(f, 1, 100, 100, 50, 150));
    if (f <= 200 || f >= 231) gt.push_back(Box(f, 2, 400, 100, 50, 150));
    if (f <= 100) tracker.push_back(Box(f, 5, 100, 100, 50, 150));
    if (f >= 141 && f <= 150) tracker.push_back(Box(f, 6, 100, 100, 50, 150));
    if (f >= 151 && f < 250) tracker.push_back(Box(f, 5, 100, 100, 50, 150));
    if (f >= 250) tracker.push_back(Box(f, 7, 100, 100, 50, 150));
    if (f <= 200 || f >= 231) tracker.push_back(Box(f, f >= 231 ? 9 : f == 60 ? 10 : 8, 400, 100, 50, 150));
  }
  const IdTimeline timeline = ComputeIdTimeline(Prepare(gt, tracker, 300));
  ASSERT_EQ(timeline.reappearances, 2);
  // person 1: first id 6 (wrong), 25 frames after the entry at 141 (frame 166) id 5 (right)
  // person 2: first id 9 (wrong), and still 9 at 1 s
  EXPECT_EQ(timeline.reappearances_recovered, 0);
  EXPECT_EQ(timeline.reappearances_settled_recovered, 1);
  EXPECT_DOUBLE_EQ(timeline.ReappearSettledSameIdShare(), 0.5);
  // switches: p1 at 141 (5 -> 6, entry), 151 (6 -> 5, 10 frames after the entry), 250 (5 -> 7,
  // 109 frames after it, no exit follows); p2 at 60 and 61 (settled), 231 (8 -> 9, entry), and the
  // exit at 200 is 139 frames after frame 61
  EXPECT_EQ(timeline.id_switches, 6);
  EXPECT_EQ(timeline.id_switches_near_entry_exit, 3);
  for (const IdEvent& e : timeline.events) {
    if (e.kind != IdEventKind::kIdSwitch) continue;
    const bool expected = e.frame == 141 || e.frame == 151 || e.frame == 231;
    EXPECT_EQ(e.near_entry_exit, expected) << "switch at frame " << e.frame;
  }
}

TEST(IdEventsTest, ASwitchJustBeforeAnExitIsABorderTransient) {
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  for (int f = 1; f <= 200; ++f) {
    if (f <= 100 || f >= 160) gt.push_back(Box(f, 1, 100, 100, 50, 150));
    if (f <= 100 || f >= 160) tracker.push_back(Box(f, f >= 90 && f <= 100 ? 4 : 3, 100, 100, 50, 150));
  }
  IdEventConfig config;
  const IdTimeline timeline = ComputeIdTimeline(Prepare(gt, tracker, 200), config);
  // 3 -> 4 at frame 90, 10 frames before the exit at 100; 4 -> 3 at the re-entry at 160
  EXPECT_EQ(timeline.id_switches, 2);
  EXPECT_EQ(timeline.id_switches_near_entry_exit, 2);
  config.entry_exit_frames = 5;
  EXPECT_EQ(ComputeIdTimeline(Prepare(gt, tracker, 200), config).id_switches_near_entry_exit, 1);
  // the re-appearance's first id is 3, not the 4 the person had when it left: not recovered
  ASSERT_EQ(timeline.reappearances, 1);
  EXPECT_EQ(timeline.reappearances_recovered, 0);
  EXPECT_EQ(timeline.events.back().kind, IdEventKind::kIdSwitch);
}

// The timeline's id switches are CLEAR's IDSW: same matching, same rule.
TEST(IdEventsTest, IdSwitchesAreClearsOnRandomCases) {
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const testing::RandomCase c = testing::MakeRandomCase(seed, 6, 300);
    const EvalSequence sequence = Prepare(c.gt, c.tracker, c.seq_length);
    EXPECT_EQ(ComputeIdTimeline(sequence).id_switches, ComputeClear(sequence).idsw) << "seed " << seed;
  }
}

}  // namespace
}  // namespace tgrsim::metrics
