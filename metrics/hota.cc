#include "metrics/hota.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "assignment/linear_assignment.h"
#include "metrics/numpy_sum.h"

namespace tgrsim::metrics {

using assignment::Assignment;
using assignment::LinearAssignmentSolver;
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();  // numpy.finfo(float).eps
constexpr double kLocAFloor = 1e-10;                             // TrackEval: max(1e-10, ...) in LocA

}  // namespace

PairTable::PairTable(int num_gt_ids, int num_tracker_ids)
    : num_tracker_ids_(num_tracker_ids), slot_(static_cast<size_t>(num_gt_ids) * static_cast<size_t>(num_tracker_ids), -1) {}

PairTpCounts& PairTable::Slot(int gt_id, int tracker_id) {
  int& slot = slot_[static_cast<size_t>(gt_id) * static_cast<size_t>(num_tracker_ids_) + static_cast<size_t>(tracker_id)];
  if (slot < 0) {
    slot = static_cast<int>(pairs_.size());
    pairs_.push_back(PairTpCounts{gt_id, tracker_id, {}});
  }
  return pairs_[static_cast<size_t>(slot)];
}

void PairTable::AddUpTo(int gt_id, int tracker_id, int num_alphas) {
  PairTpCounts& counts = Slot(gt_id, tracker_id);
  for (int a = 0; a < num_alphas; ++a) ++counts.tp[static_cast<size_t>(a)];
}

void PairTable::AddAt(int gt_id, int tracker_id, int alpha) { ++Slot(gt_id, tracker_id).tp[static_cast<size_t>(alpha)]; }

const AlphaArray& HotaAlphas() {
  static const AlphaArray alphas = [] {
    AlphaArray values{};
    for (int i = 0; i < kNumAlphas; ++i) values[static_cast<size_t>(i)] = 0.05 + static_cast<double>(i) * 0.05;
    return values;
  }();
  return alphas;
}

int NumAlphasMatched(double similarity) {
  const AlphaArray& alphas = HotaAlphas();
  int count = 0;
  while (count < kNumAlphas && similarity >= alphas[static_cast<size_t>(count)] - kEps) ++count;
  return count;
}

HotaResult EmptyHotaResult(int num_gt_dets, int num_tracker_dets) {
  HotaResult result;
  result.hota_fn.fill(static_cast<double>(num_gt_dets));
  result.hota_fp.fill(static_cast<double>(num_tracker_dets));
  result.assoc_fn = result.hota_fn;
  result.assoc_fp = result.hota_fp;
  result.loc_a.fill(1.0);
  result.loc_a_0 = 1.0;
  return result;
}

HotaMatching ComputeHotaMatching(const EvalSequence& sequence) {
  HotaMatching matching;
  matching.num_gt_dets = sequence.NumGtDets();
  matching.num_tracker_dets = sequence.NumTrackerDets();
  matching.gt_id_count.assign(static_cast<size_t>(sequence.num_gt_ids), 0.0);
  matching.tracker_id_count.assign(static_cast<size_t>(sequence.num_tracker_ids), 0.0);
  for (const int id : sequence.gt_ids) matching.gt_id_count[static_cast<size_t>(id)] += 1.0;
  for (const int id : sequence.tracker_ids) matching.tracker_id_count[static_cast<size_t>(id)] += 1.0;
  if (matching.num_gt_dets == 0 || matching.num_tracker_dets == 0) return matching;

  const auto num_tracker_ids = static_cast<size_t>(sequence.num_tracker_ids);
  // global alignment: similarity normalised within the frame, accumulated per id pair
  std::vector<double> potential(static_cast<size_t>(sequence.num_gt_ids) * num_tracker_ids, 0.0);
  std::vector<double> row_sum;
  std::vector<double> col_sum;
  for (int t = 0; t < sequence.NumStoredFrames(); ++t) {
    const FrameView frame = sequence.Frame(t);
    const size_t num_gt = frame.gt_ids.size();
    const size_t num_tracker = frame.tracker_ids.size();
    if (num_gt == 0 || num_tracker == 0) continue;
    // numpy's order: similarity.sum(1) pairwise along a row, sum(0) row after row
    row_sum.resize(num_gt);
    col_sum.assign(num_tracker, 0.0);
    for (size_t i = 0; i < num_gt; ++i) {
      row_sum[i] = NumpyPairwiseSum(&frame.similarity[i * num_tracker], num_tracker);
      for (size_t j = 0; j < num_tracker; ++j) col_sum[j] += frame.Similarity(i, j);
    }
    for (size_t i = 0; i < num_gt; ++i) {
      double* potential_row = &potential[static_cast<size_t>(frame.gt_ids[i]) * num_tracker_ids];
      for (size_t j = 0; j < num_tracker; ++j) {
        const double similarity = frame.Similarity(i, j);
        const double denominator = col_sum[j] + row_sum[i] - similarity;
        if (denominator > 0.0 + kEps) potential_row[frame.tracker_ids[j]] += similarity / denominator;
      }
    }
  }
  // potential <= min(count_gt, count_tracker) keeps the denominator >= 1
  std::vector<double>& alignment = potential;
  for (size_t g = 0; g < matching.gt_id_count.size(); ++g) {
    for (size_t p = 0; p < num_tracker_ids; ++p) {
      double& value = alignment[g * num_tracker_ids + p];
      value = value / (matching.gt_id_count[g] + matching.tracker_id_count[p] - value);
    }
  }

  LinearAssignmentSolver solver;
  std::vector<double> cost;
  for (int t = 0; t < sequence.NumStoredFrames(); ++t) {
    const FrameView frame = sequence.Frame(t);
    const size_t num_gt = frame.gt_ids.size();
    const size_t num_tracker = frame.tracker_ids.size();
    if (num_gt == 0 || num_tracker == 0) continue;
    cost.resize(num_gt * num_tracker);
    for (size_t i = 0; i < num_gt; ++i) {
      const double* alignment_row = &alignment[static_cast<size_t>(frame.gt_ids[i]) * num_tracker_ids];
      for (size_t j = 0; j < num_tracker; ++j) {
        cost[i * num_tracker + j] = -(alignment_row[frame.tracker_ids[j]] * frame.Similarity(i, j));
      }
    }
    const Assignment& assignment = solver.Solve(cost, static_cast<int>(num_gt), static_cast<int>(num_tracker));
    for (size_t k = 0; k < assignment.row_indices.size(); ++k) {
      const auto i = static_cast<size_t>(assignment.row_indices[k]);
      const auto j = static_cast<size_t>(assignment.col_indices[k]);
      const double similarity = frame.Similarity(i, j);
      const int num_alphas = NumAlphasMatched(similarity);
      if (num_alphas == 0) continue;
      matching.pairs.push_back(MatchedPair{t, frame.gt_ids[i], frame.tracker_ids[j], similarity, num_alphas});
    }
  }
  return matching;
}

void FillAssociation(std::span<const PairTpCounts> pairs, const HotaMatching& matching, HotaResult& result) {
  // TrackEval sums each (gt id x tracker id) matrix with numpy.sum: same tree here, over the
  // non-zero entries in row-major order
  const size_t num_tracker_ids = matching.tracker_id_count.size();
  const size_t size = matching.gt_id_count.size() * num_tracker_ids;
  std::vector<const PairTpCounts*> ordered;
  ordered.reserve(pairs.size());
  for (const PairTpCounts& pair : pairs) ordered.push_back(&pair);
  std::sort(ordered.begin(), ordered.end(), [](const PairTpCounts* a, const PairTpCounts* b) {
    return a->gt_id != b->gt_id ? a->gt_id < b->gt_id : a->tracker_id < b->tracker_id;
  });
  std::vector<SparseEntry> ass_a;
  std::vector<SparseEntry> ass_re;
  std::vector<SparseEntry> ass_pr;
  for (size_t a = 0; a < kNumAlphas; ++a) {
    ass_a.clear();
    ass_re.clear();
    ass_pr.clear();
    for (const PairTpCounts* pair : ordered) {
      const auto matches = static_cast<double>(pair->tp[a]);
      if (matches == 0.0) continue;
      const double gt_count = matching.gt_id_count[static_cast<size_t>(pair->gt_id)];
      const double tracker_count = matching.tracker_id_count[static_cast<size_t>(pair->tracker_id)];
      const size_t index = static_cast<size_t>(pair->gt_id) * num_tracker_ids + static_cast<size_t>(pair->tracker_id);
      ass_a.push_back({index, matches * (matches / std::max(1.0, gt_count + tracker_count - matches))});
      ass_re.push_back({index, matches * (matches / std::max(1.0, gt_count))});
      ass_pr.push_back({index, matches * (matches / std::max(1.0, tracker_count))});
    }
    const double denominator = std::max(1.0, result.assoc_tp[a]);
    result.ass_a[a] = NumpyPairwiseSumSparse(ass_a, size) / denominator;
    result.ass_re[a] = NumpyPairwiseSumSparse(ass_re, size) / denominator;
    result.ass_pr[a] = NumpyPairwiseSumSparse(ass_pr, size) / denominator;
  }
}

void FinalizeHota(HotaResult& result) {
  for (size_t a = 0; a < kNumAlphas; ++a) {
    const double tp = result.hota_tp[a];
    result.det_re[a] = tp / std::max(1.0, tp + result.hota_fn[a]);
    result.det_pr[a] = tp / std::max(1.0, tp + result.hota_fp[a]);
    result.det_a[a] = tp / std::max(1.0, tp + result.hota_fn[a] + result.hota_fp[a]);
    result.hota[a] = std::sqrt(result.det_a[a] * result.ass_a[a]);
    result.owta[a] = std::sqrt(result.det_re[a] * result.ass_a[a]);
  }
  result.hota_0 = result.hota[0];
  result.loc_a_0 = result.loc_a[0];
  result.hota_loc_a_0 = result.hota_0 * result.loc_a_0;
}

HotaResult ScoreHota(const HotaMatching& matching) {
  if (matching.num_gt_dets == 0 || matching.num_tracker_dets == 0) {
    return EmptyHotaResult(matching.num_gt_dets, matching.num_tracker_dets);
  }
  HotaResult result;
  PairTable table(static_cast<int>(matching.gt_id_count.size()), static_cast<int>(matching.tracker_id_count.size()));
  // TrackEval adds each frame's IoU sum (Python's sum) to LocA: the same order here
  AlphaArray loc_sum{};
  AlphaArray frame_sum{};
  int frame = -1;
  for (const MatchedPair& pair : matching.pairs) {
    if (pair.frame_index != frame) {
      for (size_t a = 0; a < kNumAlphas; ++a) loc_sum[a] += std::exchange(frame_sum[a], 0.0);
      frame = pair.frame_index;
    }
    table.AddUpTo(pair.gt_id, pair.tracker_id, pair.num_alphas);
    for (int a = 0; a < pair.num_alphas; ++a) {
      result.hota_tp[static_cast<size_t>(a)] += 1.0;
      frame_sum[static_cast<size_t>(a)] += pair.similarity;
    }
  }
  for (size_t a = 0; a < kNumAlphas; ++a) loc_sum[a] += frame_sum[a];
  for (size_t a = 0; a < kNumAlphas; ++a) {
    result.hota_fn[a] = matching.num_gt_dets - result.hota_tp[a];
    result.hota_fp[a] = matching.num_tracker_dets - result.hota_tp[a];
    result.loc_a[a] = std::max(kLocAFloor, loc_sum[a]) / std::max(kLocAFloor, result.hota_tp[a]);
  }
  result.assoc_tp = result.hota_tp;
  result.assoc_fn = result.hota_fn;
  result.assoc_fp = result.hota_fp;
  FillAssociation(table.pairs(), matching, result);
  FinalizeHota(result);
  return result;
}

HotaResult CombineHota(std::span<const HotaResult> sequences) {
  HotaResult combined;
  AlphaArray loc_weighted{};
  for (const HotaResult& sequence : sequences) {
    for (size_t a = 0; a < kNumAlphas; ++a) {
      combined.hota_tp[a] += sequence.hota_tp[a];
      combined.hota_fn[a] += sequence.hota_fn[a];
      combined.hota_fp[a] += sequence.hota_fp[a];
      combined.assoc_tp[a] += sequence.assoc_tp[a];
      combined.assoc_fn[a] += sequence.assoc_fn[a];
      combined.assoc_fp[a] += sequence.assoc_fp[a];
      combined.ass_a[a] += sequence.ass_a[a] * sequence.hota_tp[a];
      combined.ass_re[a] += sequence.ass_re[a] * sequence.hota_tp[a];
      combined.ass_pr[a] += sequence.ass_pr[a] * sequence.hota_tp[a];
      loc_weighted[a] += sequence.loc_a[a] * sequence.hota_tp[a];
    }
  }
  for (size_t a = 0; a < kNumAlphas; ++a) {
    const double weight = std::max(1.0, combined.hota_tp[a]);
    combined.ass_a[a] /= weight;
    combined.ass_re[a] /= weight;
    combined.ass_pr[a] /= weight;
    combined.loc_a[a] = std::max(kLocAFloor, loc_weighted[a]) / std::max(kLocAFloor, combined.hota_tp[a]);
  }
  FinalizeHota(combined);
  return combined;
}

}  // namespace tgrsim::metrics
