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
