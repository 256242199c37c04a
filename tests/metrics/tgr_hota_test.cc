#include "metrics/tgr_hota.h"

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "test_sequences.h"

namespace tgrsim::metrics {
namespace {

using testing::Box;

double Mean(const AlphaArray& values) { return std::accumulate(values.begin(), values.end(), 0.0) / kNumAlphas; }

struct AllThree {
  HotaResult hota;
  HotaResult tgr;
  HotaResult tgrp;
};

AllThree Score(const std::vector<dataset::MotRow>& gt, const std::vector<dataset::MotRow>& tracker, int length) {
  const EvalSequence s = testing::Prepare(gt, tracker, length);
  const HotaMatching matching = ComputeHotaMatching(s);
  AllThree r;
  r.hota = ScoreHota(matching);
  r.tgr = ScoreTgrHota(s, matching, r.hota);
  r.tgrp = ScoreTgrpHota(matching, r.hota);
  return r;
}

TEST(TgrHotaTest, FirstPairingAtZeroIouLocksTheGt) {
  // frame 1: the gt's only candidate is far away (IoU 0); the authors' evaluator binds them anyway
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker = {Box(1, 9, 500, 0, 10, 10)};
  for (int t = 1; t <= 4; ++t) gt.push_back(Box(t, 1, 0, 0, 10, 10));
  for (int t = 2; t <= 4; ++t) tracker.push_back(Box(t, 1, 0, 0, 10, 10));
  const AllThree r = Score(gt, tracker, 4);
  EXPECT_DOUBLE_EQ(Mean(r.hota.hota), std::sqrt(0.6 * 0.75));
  EXPECT_DOUBLE_EQ(Mean(r.tgr.ass_a), 0.0);
  EXPECT_DOUBLE_EQ(Mean(r.tgr.hota), 0.0);
  EXPECT_DOUBLE_EQ(Mean(r.tgr.det_a), 0.6);  // the detection part stays HOTA's
  EXPECT_DOUBLE_EQ(r.tgr.assoc_tp[0], 0.0);
  // the paper's reading never locks below alpha: same as HOTA here
  EXPECT_DOUBLE_EQ(Mean(r.tgrp.ass_a), 0.75);
  EXPECT_DOUBLE_EQ(Mean(r.tgrp.hota), Mean(r.hota.hota));
}

TEST(TgrHotaTest, ReturningToTheFirstIdCountsOnlyForTheAuthorsReading) {
  // tracker ids over six frames: 1 1 2 2 1 1
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  const int ids[] = {1, 1, 2, 2, 1, 1};
  for (int t = 1; t <= 6; ++t) {
    gt.push_back(Box(t, 1, 0, 0, 10, 10));
    tracker.push_back(Box(t, ids[t - 1], 0, 0, 10, 10));
  }
  const AllThree r = Score(gt, tracker, 6);
  // HOTA: (g,1) c=4, |t|=4 -> 4/6; (g,2) c=2, |t|=2 -> 2/6; AssA = (4*4/6 + 2*2/6) / 6 = 5/9
  EXPECT_DOUBLE_EQ(Mean(r.hota.ass_a), 5.0 / 9.0);
  // authors: bound to 1 in frame 1, frames 5-6 count again: c' = 4 -> (4 * 4/6) / 4 = 2/3
  EXPECT_DOUBLE_EQ(r.tgr.assoc_tp[0], 4.0);
  EXPECT_DOUBLE_EQ(Mean(r.tgr.ass_a), 2.0 / 3.0);
  // paper: frames 3-6 each follow a TP that shares only the gt id: c' = 2 -> (2 * 2/8) / 2 = 1/4
  EXPECT_DOUBLE_EQ(r.tgrp.assoc_tp[0], 2.0);
  EXPECT_DOUBLE_EQ(Mean(r.tgrp.ass_a), 0.25);
  EXPECT_DOUBLE_EQ(Mean(r.tgrp.det_a), 1.0);
}

TEST(TgrHotaTest, TrackerIdBoundToAnotherGtDoesNotCount) {
  // tracker 1 follows gt 1 in frame 1, then jumps to gt 2 (gt 1 leaves)
  const std::vector<dataset::MotRow> gt = {Box(1, 1, 0, 0, 10, 10), Box(2, 2, 100, 0, 10, 10), Box(3, 2, 100, 0, 10, 10)};
  const std::vector<dataset::MotRow> tracker = {Box(1, 1, 0, 0, 10, 10), Box(2, 1, 100, 0, 10, 10), Box(3, 1, 100, 0, 10, 10)};
  const AllThree r = Score(gt, tracker, 3);
  EXPECT_DOUBLE_EQ(r.tgr.assoc_tp[0], 1.0);
  EXPECT_DOUBLE_EQ(r.tgrp.assoc_tp[0], 1.0);
  EXPECT_DOUBLE_EQ(r.hota.assoc_tp[0], 3.0);
}

TEST(TgrHotaTest, PerfectTrackerScoresOneInBothReadings) {
  const testing::RandomCase c = testing::MakeRandomCase(11, 6, 200);
  std::vector<dataset::MotRow> perfect = c.gt;
  for (auto& row : perfect) row.id += 77;
  const AllThree r = Score(c.gt, perfect, c.seq_length);
  EXPECT_DOUBLE_EQ(Mean(r.tgr.hota), 1.0);
  EXPECT_DOUBLE_EQ(Mean(r.tgrp.hota), 1.0);
}

TEST(TgrHotaTest, NeverAboveHotaForThePapersReading) {
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const testing::RandomCase c = testing::MakeRandomCase(300 + seed, 5, 150);
    const AllThree r = Score(c.gt, c.tracker, c.seq_length);
    for (size_t a = 0; a < kNumAlphas; ++a) EXPECT_LE(r.tgrp.assoc_tp[a], r.hota.hota_tp[a]);
  }
}

}  // namespace
}  // namespace tgrsim::metrics
