#include "metrics/clear.h"

#include <gtest/gtest.h>

#include "test_sequences.h"

namespace tgrsim::metrics {
namespace {

using testing::Box;

ClearResult Clear(const std::vector<dataset::MotRow>& gt, const std::vector<dataset::MotRow>& tracker, int length) {
  return ComputeClear(testing::Prepare(gt, tracker, length));
}

TEST(ClearTest, PerfectTrackerHasMotaOne) {
  const testing::RandomCase c = testing::MakeRandomCase(3, 6, 150);
  const ClearResult r = Clear(c.gt, c.gt, c.seq_length);
  EXPECT_DOUBLE_EQ(r.mota, 1.0);
  EXPECT_DOUBLE_EQ(r.motp, 1.0);
  EXPECT_EQ(r.idsw, 0);
  EXPECT_EQ(r.clr_fp, 0);
  EXPECT_EQ(r.clr_fn, 0);
}

TEST(ClearTest, IdSwitchByHand) {
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  for (int t = 1; t <= 4; ++t) {
    gt.push_back(Box(t, 1, 0, 0, 10, 10));
    tracker.push_back(Box(t, t <= 2 ? 1 : 2, 0, 0, 10, 10));
  }
  const ClearResult r = Clear(gt, tracker, 4);
  EXPECT_EQ(r.idsw, 1);
  EXPECT_EQ(r.clr_tp, 4);
  EXPECT_DOUBLE_EQ(r.mota, (4.0 - 0.0 - 1.0) / 4.0);
  EXPECT_EQ(r.mt, 1);
}

TEST(ClearTest, ContinuityBonusKeepsThePreviousPair) {
  // frame 2: tracker 2 overlaps gt better, but tracker 1 (matched in frame 1) still passes 0.5
  const std::vector<dataset::MotRow> gt = {Box(1, 1, 0, 0, 10, 10), Box(2, 1, 0, 0, 10, 10)};
  const std::vector<dataset::MotRow> tracker = {Box(1, 1, 0, 0, 10, 10), Box(2, 1, 0, 0, 10, 15), Box(2, 2, 0, 0, 10, 10)};
  const ClearResult r = Clear(gt, tracker, 2);
  EXPECT_EQ(r.idsw, 0);
  EXPECT_EQ(r.clr_fp, 1);
  EXPECT_DOUBLE_EQ(r.motp_sum, 1.0 + 100.0 / 150.0);
}

TEST(ClearTest, FrameWithoutTrackerBoxesDoesNotFragment) {
  // TrackEval's quirk: frame 3 has no tracker boxes at all, so the last update stays frame 2's
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  for (int t = 1; t <= 5; ++t) {
    gt.push_back(Box(t, 1, 0, 0, 10, 10));
    if (t != 3) tracker.push_back(Box(t, 1, 0, 0, 10, 10));
  }
  ClearResult r = Clear(gt, tracker, 5);
  EXPECT_EQ(r.frag, 0);
  EXPECT_EQ(r.clr_fn, 1);
  EXPECT_EQ(r.mt, 0);  // tracked ratio 4/5 = 0.8 is not > 0.8
  EXPECT_EQ(r.pt, 1);

  // with a far-away box in frame 3 the frame is updated, the gt is lost, and it fragments
  tracker.push_back(Box(3, 2, 500, 0, 10, 10));
  r = Clear(gt, tracker, 5);
  EXPECT_EQ(r.frag, 1);
  EXPECT_EQ(r.clr_fp, 1);
}

TEST(ClearTest, EmptyTrackerReturnsEarlyAsTrackEval) {
  const std::vector<dataset::MotRow> gt = {Box(1, 1, 0, 0, 10, 10), Box(2, 2, 0, 0, 10, 10)};
  const ClearResult r = Clear(gt, {}, 2);
  EXPECT_EQ(r.clr_fn, 2);
  EXPECT_EQ(r.ml, 2);
  EXPECT_DOUBLE_EQ(r.mlr, 1.0);
  EXPECT_DOUBLE_EQ(r.mota, 0.0);
}

TEST(CombineClearTest, SumsCountsAndRecomputesRatios) {
  ClearResult a;
  ClearResult b;
  a.clr_tp = 8;
  a.clr_fn = 2;
  a.clr_fp = 1;
  a.idsw = 1;
  b.clr_tp = 2;
  b.clr_fn = 8;
  const std::vector<ClearResult> both = {a, b};
  const ClearResult c = CombineClear(both);
  EXPECT_DOUBLE_EQ(c.mota, (10.0 - 1.0 - 1.0) / 20.0);
  EXPECT_DOUBLE_EQ(c.clr_re, 0.5);
}

}  // namespace
}  // namespace tgrsim::metrics
