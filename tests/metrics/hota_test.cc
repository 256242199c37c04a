#include "metrics/hota.h"

#include <cmath>
#include <numeric>

#include <gtest/gtest.h>

#include "test_sequences.h"

namespace tgrsim::metrics {
namespace {

using testing::Box;

double Mean(const AlphaArray& values) { return std::accumulate(values.begin(), values.end(), 0.0) / kNumAlphas; }

HotaResult Hota(const std::vector<dataset::MotRow>& gt, const std::vector<dataset::MotRow>& tracker, int length) {
  return ScoreHota(ComputeHotaMatching(testing::Prepare(gt, tracker, length)));
}

TEST(HotaAlphasTest, MatchNumpyArange) {
  const AlphaArray& alphas = HotaAlphas();
  EXPECT_EQ(alphas[0], 0.05);
  EXPECT_EQ(alphas[18], 0.05 + 18 * 0.05);
  EXPECT_NEAR(alphas[18], 0.95, 1e-15);
  EXPECT_EQ(NumAlphasMatched(0.0), 0);
  EXPECT_EQ(NumAlphasMatched(0.5), 10);
  EXPECT_EQ(NumAlphasMatched(1.0), 19);
}

TEST(HotaTest, PerfectTrackerScoresOne) {
  const testing::RandomCase c = testing::MakeRandomCase(1, 6, 200);
  std::vector<dataset::MotRow> perfect = c.gt;
  for (auto& row : perfect) row.id += 1000;
  const HotaResult r = Hota(c.gt, perfect, c.seq_length);
  for (size_t a = 0; a < kNumAlphas; ++a) {
    EXPECT_DOUBLE_EQ(r.hota[a], 1.0);
    EXPECT_DOUBLE_EQ(r.det_a[a], 1.0);
    EXPECT_DOUBLE_EQ(r.ass_a[a], 1.0);
    EXPECT_DOUBLE_EQ(r.loc_a[a], 1.0);
  }
}

TEST(HotaTest, HalfOverlapCountsAtTenAlphas) {
  // gt (0,0,10,10) and tracker (0,0,10,20): IoU exactly 0.5, a TP for alpha 0.05..0.50
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  for (int t = 1; t <= 4; ++t) {
    gt.push_back(Box(t, 1, 0, 0, 10, 10));
    tracker.push_back(Box(t, 1, 0, 0, 10, 20));
  }
  const HotaResult r = Hota(gt, tracker, 4);
  EXPECT_DOUBLE_EQ(Mean(r.det_a), 10.0 / 19.0);
  EXPECT_DOUBLE_EQ(Mean(r.ass_a), 10.0 / 19.0);
  EXPECT_DOUBLE_EQ(Mean(r.hota), 10.0 / 19.0);
  // LocA is 0.5 where matched and 1 (TrackEval's 1e-10 / 1e-10) where not
  EXPECT_NEAR(Mean(r.loc_a), (10 * 0.5 + 9 * 1.0) / 19.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.hota_0, 1.0);
}

TEST(HotaTest, IdSwitchHalvesAssociation) {
  // one person, tracked as id 1 for two frames and as id 2 for two frames
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  for (int t = 1; t <= 4; ++t) {
    gt.push_back(Box(t, 1, 0, 0, 10, 10));
    tracker.push_back(Box(t, t <= 2 ? 1 : 2, 0, 0, 10, 10));
  }
  const HotaResult r = Hota(gt, tracker, 4);
  // each pair: c = 2, |g| = 4, |t| = 2 -> A = 2 / (4 + 2 - 2) = 0.5
  EXPECT_DOUBLE_EQ(Mean(r.det_a), 1.0);
  EXPECT_DOUBLE_EQ(Mean(r.ass_a), 0.5);
  EXPECT_DOUBLE_EQ(Mean(r.ass_re), 0.5);
  EXPECT_DOUBLE_EQ(Mean(r.ass_pr), 1.0);
  EXPECT_DOUBLE_EQ(Mean(r.hota), std::sqrt(0.5));
}

TEST(HotaTest, MissAndFalsePositiveByHand) {
  // frame 1: the only tracker box is elsewhere (IoU 0); frames 2-4: perfect
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker = {Box(1, 9, 500, 0, 10, 10)};
  for (int t = 1; t <= 4; ++t) gt.push_back(Box(t, 1, 0, 0, 10, 10));
  for (int t = 2; t <= 4; ++t) tracker.push_back(Box(t, 1, 0, 0, 10, 10));
  const HotaResult r = Hota(gt, tracker, 4);
  EXPECT_DOUBLE_EQ(r.hota_tp[0], 3.0);
  EXPECT_DOUBLE_EQ(r.hota_fn[0], 1.0);
  EXPECT_DOUBLE_EQ(r.hota_fp[0], 1.0);
  EXPECT_DOUBLE_EQ(Mean(r.det_a), 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(Mean(r.ass_a), 3.0 / 4.0);  // c = 3, |g| = 4, |t| = 3
  EXPECT_DOUBLE_EQ(Mean(r.hota), std::sqrt(0.6 * 0.75));
}

TEST(HotaTest, EmptyTrackerScoresZeroWithoutFailing) {
  const testing::RandomCase c = testing::MakeRandomCase(2, 5, 50);
  const HotaResult r = Hota(c.gt, {}, c.seq_length);
  EXPECT_DOUBLE_EQ(Mean(r.hota), 0.0);
  EXPECT_DOUBLE_EQ(r.hota_fn[0], static_cast<double>(c.gt.size()));
  EXPECT_DOUBLE_EQ(r.loc_a_0, 1.0);
}

TEST(CombineHotaTest, WeightsAssociationByTruePositives) {
  HotaResult a;
  HotaResult b;
  a.hota_tp.fill(30.0);
  b.hota_tp.fill(10.0);
  a.ass_a.fill(0.9);
  b.ass_a.fill(0.5);
  a.loc_a.fill(0.8);
  b.loc_a.fill(0.4);
  const std::vector<HotaResult> both = {a, b};
  const HotaResult c = CombineHota(both);
  EXPECT_DOUBLE_EQ(c.ass_a[3], (30 * 0.9 + 10 * 0.5) / 40.0);
  EXPECT_DOUBLE_EQ(c.loc_a[3], (30 * 0.8 + 10 * 0.4) / 40.0);
  EXPECT_DOUBLE_EQ(c.det_a[3], 1.0);
}

}  // namespace
}  // namespace tgrsim::metrics
