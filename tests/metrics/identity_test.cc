#include "metrics/identity.h"

#include <algorithm>
#include <functional>
#include <map>

#include <gtest/gtest.h>

#include "assignment/linear_assignment.h"
#include "metrics/box_iou.h"
#include "test_sequences.h"

namespace tgrsim::metrics {

using assignment::Assignment;
using assignment::SolveLinearSumAssignment;
namespace {

using testing::Box;

// Frames with IoU >= 0.5 per (gt id, tracker id), counted straight from the rows.
std::map<std::pair<int, int>, int> PairCounts(const testing::RandomCase& c) {
  std::map<std::pair<int, int>, int> counts;
  for (const auto& g : c.gt) {
    for (const auto& p : c.tracker) {
      if (g.frame_index == p.frame_index && BoxIou(g, p) >= 0.5) ++counts[{g.id, p.id}];
    }
  }
  return counts;
}

// IDTP by trying every matching of gt ids to tracker ids.
int BruteForceIdtp(const testing::RandomCase& c) {
  std::vector<int> gt_ids;
  std::vector<int> tracker_ids;
  for (const auto& row : c.gt) gt_ids.push_back(row.id);
  for (const auto& row : c.tracker) tracker_ids.push_back(row.id);
  std::sort(gt_ids.begin(), gt_ids.end());
  gt_ids.erase(std::unique(gt_ids.begin(), gt_ids.end()), gt_ids.end());
  std::sort(tracker_ids.begin(), tracker_ids.end());
  tracker_ids.erase(std::unique(tracker_ids.begin(), tracker_ids.end()), tracker_ids.end());
  const auto counts = PairCounts(c);
  std::vector<char> used(tracker_ids.size(), 0);
  std::function<int(size_t)> best = [&](size_t g) -> int {
    if (g == gt_ids.size()) return 0;
    int result = best(g + 1);  // gt id left unmatched
    for (size_t p = 0; p < tracker_ids.size(); ++p) {
      if (used[p]) continue;
      const auto it = counts.find({gt_ids[g], tracker_ids[p]});
      if (it == counts.end()) continue;
      used[p] = 1;
      result = std::max(result, it->second + best(g + 1));
      used[p] = 0;
    }
    return result;
  };
  return best(0);
}

// IDFN and IDFP from TrackEval's own (G+T) x (G+T) construction.
std::pair<double, double> TrackEvalConstruction(const EvalSequence& s) {
  const int g = s.num_gt_ids;
  const int t = s.num_tracker_ids;
  const int n = g + t;
  std::vector<double> gt_count(static_cast<size_t>(g), 0.0);
  std::vector<double> tracker_count(static_cast<size_t>(t), 0.0);
  std::vector<double> potential(static_cast<size_t>(g * t), 0.0);
  for (int f = 0; f < s.NumStoredFrames(); ++f) {
    const FrameView frame = s.Frame(f);
    for (const int id : frame.gt_ids) gt_count[static_cast<size_t>(id)] += 1;
    for (const int id : frame.tracker_ids) tracker_count[static_cast<size_t>(id)] += 1;
    for (size_t i = 0; i < frame.gt_ids.size(); ++i) {
      for (size_t j = 0; j < frame.tracker_ids.size(); ++j) {
        if (frame.Similarity(i, j) >= 0.5) potential[static_cast<size_t>(frame.gt_ids[i] * t + frame.tracker_ids[j])] += 1;
      }
    }
  }
  std::vector<double> fn(static_cast<size_t>(n * n), 0.0);
  std::vector<double> fp(static_cast<size_t>(n * n), 0.0);
  auto at = [n](std::vector<double>& m, int r, int c) -> double& { return m[static_cast<size_t>(r * n + c)]; };
  for (int r = g; r < n; ++r)
    for (int c = 0; c < t; ++c) at(fp, r, c) = 1e10;
  for (int r = 0; r < g; ++r)
    for (int c = t; c < n; ++c) at(fn, r, c) = 1e10;
  for (int r = 0; r < g; ++r) {
    for (int c = 0; c < t; ++c) at(fn, r, c) = gt_count[static_cast<size_t>(r)];
    at(fn, r, t + r) = gt_count[static_cast<size_t>(r)];
  }
  for (int c = 0; c < t; ++c) {
    for (int r = 0; r < g; ++r) at(fp, r, c) = tracker_count[static_cast<size_t>(c)];
    at(fp, c + g, c) = tracker_count[static_cast<size_t>(c)];
  }
  for (int r = 0; r < g; ++r) {
    for (int c = 0; c < t; ++c) {
      at(fn, r, c) -= potential[static_cast<size_t>(r * t + c)];
      at(fp, r, c) -= potential[static_cast<size_t>(r * t + c)];
    }
  }
  std::vector<double> total(fn.size());
  for (size_t k = 0; k < total.size(); ++k) total[k] = fn[k] + fp[k];
  const Assignment a = SolveLinearSumAssignment(total, n, n);
  double idfn = 0.0;
  double idfp = 0.0;
  for (size_t k = 0; k < a.row_indices.size(); ++k) {
    idfn += at(fn, a.row_indices[k], a.col_indices[k]);
    idfp += at(fp, a.row_indices[k], a.col_indices[k]);
  }
  return {idfn, idfp};
}

TEST(IdentityTest, MatchesBruteForceMatchingOnSmallCases) {
  for (uint64_t seed = 0; seed < 40; ++seed) {
    const testing::RandomCase c = testing::MakeRandomCase(100 + seed, 3, 60);
    const IdentityResult r = ComputeIdentity(testing::Prepare(c.gt, c.tracker, c.seq_length));
    const int idtp = BruteForceIdtp(c);
    EXPECT_EQ(r.idtp, idtp) << "seed " << seed;
    EXPECT_EQ(r.idfn, static_cast<int>(c.gt.size()) - idtp);
    EXPECT_EQ(r.idfp, static_cast<int>(c.tracker.size()) - idtp);
  }
}

TEST(IdentityTest, MatchesTrackEvalsFullConstruction) {
  for (uint64_t seed = 0; seed < 15; ++seed) {
    const testing::RandomCase c = testing::MakeRandomCase(200 + seed, 6, 300);
    const EvalSequence s = testing::Prepare(c.gt, c.tracker, c.seq_length);
    const IdentityResult r = ComputeIdentity(s);
    const auto [idfn, idfp] = TrackEvalConstruction(s);
    EXPECT_EQ(r.idfn, static_cast<int>(idfn)) << "seed " << seed;
    EXPECT_EQ(r.idfp, static_cast<int>(idfp)) << "seed " << seed;
  }
}

TEST(IdentityTest, IdSwitchByHand) {
  std::vector<dataset::MotRow> gt;
  std::vector<dataset::MotRow> tracker;
  for (int t = 1; t <= 4; ++t) {
    gt.push_back(Box(t, 1, 0, 0, 10, 10));
    tracker.push_back(Box(t, t <= 2 ? 1 : 2, 0, 0, 10, 10));
  }
  const IdentityResult r = ComputeIdentity(testing::Prepare(gt, tracker, 4));
  EXPECT_EQ(r.idtp, 2);
  EXPECT_EQ(r.idfn, 2);
  EXPECT_EQ(r.idfp, 2);
  EXPECT_DOUBLE_EQ(r.idf1, 0.5);
}

TEST(IdentityTest, EmptyTrackerCountsEveryGtBoxAsMissed) {
  const std::vector<dataset::MotRow> gt = {Box(1, 1, 0, 0, 10, 10)};
  const IdentityResult r = ComputeIdentity(testing::Prepare(gt, {}, 1));
  EXPECT_EQ(r.idfn, 1);
  EXPECT_DOUBLE_EQ(r.idf1, 0.0);
}

}  // namespace
}  // namespace tgrsim::metrics
