#include "metrics/tgr_hota.h"

#include <vector>

#include "assignment/linear_assignment.h"

namespace tgrsim::metrics {

using assignment::Assignment;
using assignment::LinearAssignmentSolver;
namespace {

constexpr int kUnbound = -1;

// Starts from HOTA's result of the same matching: its detection part (counts and LocA) is kept.
HotaResult WithHotaDetection(const HotaResult& hota) {
  HotaResult result = hota;
  result.assoc_tp.fill(0.0);
  return result;
}

void SetAssociationCounts(const HotaMatching& matching, HotaResult& result) {
  for (size_t a = 0; a < kNumAlphas; ++a) {
    result.assoc_fn[a] = matching.num_gt_dets - result.assoc_tp[a];
    result.assoc_fp[a] = matching.num_tracker_dets - result.assoc_tp[a];
  }
}

}  // namespace

HotaResult ScoreTgrHota(const EvalSequence& sequence, const HotaMatching& matching, const HotaResult& hota) {
  if (matching.num_gt_dets == 0 || matching.num_tracker_dets == 0) {
    return EmptyHotaResult(matching.num_gt_dets, matching.num_tracker_dets);
  }
  HotaResult result = WithHotaDetection(hota);

  std::vector<int> gt_bound(static_cast<size_t>(sequence.num_gt_ids), kUnbound);
  std::vector<int> tracker_bound(static_cast<size_t>(sequence.num_tracker_ids), kUnbound);
  PairTable table(sequence.num_gt_ids, sequence.num_tracker_ids);
  LinearAssignmentSolver solver;
  for (int t = 0; t < sequence.NumStoredFrames(); ++t) {
    const FrameView frame = sequence.Frame(t);
    if (frame.gt_ids.empty() || frame.tracker_ids.empty()) continue;
    const Assignment& assignment =
        solver.SolveMaximize(frame.similarity, static_cast<int>(frame.gt_ids.size()), static_cast<int>(frame.tracker_ids.size()));
    for (size_t k = 0; k < assignment.row_indices.size(); ++k) {
      const auto i = static_cast<size_t>(assignment.row_indices[k]);
      const auto j = static_cast<size_t>(assignment.col_indices[k]);
      const int g = frame.gt_ids[i];
      const int p = frame.tracker_ids[j];
      int& g_partner = gt_bound[static_cast<size_t>(g)];
      int& p_partner = tracker_bound[static_cast<size_t>(p)];
      bool keep = false;
      if (g_partner == kUnbound && p_partner == kUnbound) {
        g_partner = p;  // first pairing of both ids: bound for the rest of the sequence
        p_partner = g;
        keep = true;
      } else {
        keep = g_partner == p && p_partner == g;
      }
      if (!keep) continue;
      const int num_alphas = NumAlphasMatched(frame.Similarity(i, j));
      if (num_alphas == 0) continue;
      table.AddUpTo(g, p, num_alphas);
      for (int a = 0; a < num_alphas; ++a) result.assoc_tp[static_cast<size_t>(a)] += 1.0;
    }
  }
  SetAssociationCounts(matching, result);
  FillAssociation(table.pairs(), matching, result);
  FinalizeHota(result);
  return result;
}

HotaResult ScoreTgrpHota(const HotaMatching& matching, const HotaResult& hota) {
  if (matching.num_gt_dets == 0 || matching.num_tracker_dets == 0) {
    return EmptyHotaResult(matching.num_gt_dets, matching.num_tracker_dets);
  }
  HotaResult result = WithHotaDetection(hota);
  const size_t num_gt_ids = matching.gt_id_count.size();
  const size_t num_tracker_ids = matching.tracker_id_count.size();

  // per alpha and id: the first partner among earlier TPs, and whether a second one appeared
  struct PartnerState {
    int first{kUnbound};
    bool conflicted{false};
    bool Allows(int partner) const { return first == kUnbound || (!conflicted && first == partner); }
    void Record(int partner) {
      if (first == kUnbound) {
        first = partner;
      } else if (first != partner) {
        conflicted = true;
      }
    }
  };
  std::vector<PartnerState> gt_state(kNumAlphas * num_gt_ids);
  std::vector<PartnerState> tracker_state(kNumAlphas * num_tracker_ids);
  PairTable table(static_cast<int>(num_gt_ids), static_cast<int>(num_tracker_ids));

  // ids within one frame are unique, so recording a TP at once cannot affect another TP of its frame
  for (const MatchedPair& pair : matching.pairs) {
    for (int a = 0; a < pair.num_alphas; ++a) {
      const auto alpha = static_cast<size_t>(a);
      PartnerState& g = gt_state[alpha * num_gt_ids + static_cast<size_t>(pair.gt_id)];
      PartnerState& p = tracker_state[alpha * num_tracker_ids + static_cast<size_t>(pair.tracker_id)];
      if (g.Allows(pair.tracker_id) && p.Allows(pair.gt_id)) {
        table.AddAt(pair.gt_id, pair.tracker_id, a);
        result.assoc_tp[alpha] += 1.0;
      }
      g.Record(pair.tracker_id);
      p.Record(pair.gt_id);
    }
  }
  SetAssociationCounts(matching, result);
  FillAssociation(table.pairs(), matching, result);
  FinalizeHota(result);
  return result;
}

}  // namespace tgrsim::metrics
