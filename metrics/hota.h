#pragma once

#include <array>
#include <span>
#include <vector>

#include "metrics/eval_sequence.h"

namespace tgrsim::metrics {

// Number of localisation thresholds alpha (TrackEval: numpy.arange(0.05, 0.99, 0.05)).
inline constexpr int kNumAlphas = 19;

// One value per alpha.
using AlphaArray = std::array<double, kNumAlphas>;

// Returns the alpha thresholds, 0.05 + 0.05 * i in double precision as numpy.arange computes them.
const AlphaArray& HotaAlphas();

// Returns how many alphas a pair of IoU `similarity` is a true positive at (similarity >= alpha - eps).
int NumAlphasMatched(double similarity);

// HOTA's fields (TrackEval's names in comments), per alpha unless noted. The TGRHOTA variants use the
// same struct: their detection part (hota_tp/fn/fp, DetA, LocA) is HOTA's, their association part
// (ass_*) counts only the TPs they keep (assoc_tp).
struct HotaResult {
  AlphaArray hota_tp{};      // HOTA_TP
  AlphaArray hota_fn{};      // HOTA_FN
  AlphaArray hota_fp{};      // HOTA_FP
  AlphaArray assoc_tp{};     // TPs the association part counts: HOTA_TP for HOTA, TGR_TP for TGRHOTA
  AlphaArray assoc_fn{};     // TGR_FN (TGRHOTA only; else equal to hota_fn)
  AlphaArray assoc_fp{};     // TGR_FP (TGRHOTA only; else equal to hota_fp)
  AlphaArray ass_a{};        // AssA
  AlphaArray ass_re{};       // AssRe
  AlphaArray ass_pr{};       // AssPr
  AlphaArray loc_a{};        // LocA
  AlphaArray det_re{};       // DetRe
  AlphaArray det_pr{};       // DetPr
  AlphaArray det_a{};        // DetA
  AlphaArray hota{};         // HOTA
  AlphaArray owta{};         // OWTA (the TGRMPT authors call it RHOTA)
  double hota_0{0.0};        // HOTA(0): HOTA at alpha 0.05
  double loc_a_0{0.0};       // LocA(0)
  double hota_loc_a_0{0.0};  // HOTALocA(0)
};

// One pair of HOTA's per-frame assignment.
struct MatchedPair {
  int frame_index{0};      // 0-based frame
  int gt_id{0};            // contiguous gt id
  int tracker_id{0};       // contiguous tracker id
  double similarity{0.0};  // IoU
  int num_alphas{0};       // NumAlphasMatched(similarity)
};

// HOTA's matching of one sequence: the alignment-weighted assignment of every frame (shared by all
// alphas), and the per-id box counts. TGRP_HOTA reuses it; TGR_HOTA reuses its detection part.
struct HotaMatching {
  std::vector<MatchedPair> pairs;        // assigned pairs with IoU >= alpha_0 - eps, in frame order
  std::vector<double> gt_id_count;       // boxes per gt id
  std::vector<double> tracker_id_count;  // boxes per tracker id
  int num_gt_dets{0};
  int num_tracker_dets{0};
};

// Runs HOTA's global alignment and per-frame assignment (TrackEval hota.py).
HotaMatching ComputeHotaMatching(const EvalSequence& sequence);

// HOTA of one sequence from its matching.
HotaResult ScoreHota(const HotaMatching& matching);

// Combines sequences as TrackEval does: counts summed, AssA/AssRe/AssPr/LocA weighted by HOTA_TP.
HotaResult CombineHota(std::span<const HotaResult> sequences);

// Result of a sequence with no tracker or no gt boxes, as TrackEval returns it early.
HotaResult EmptyHotaResult(int num_gt_dets, int num_tracker_dets);

// Kept true positives of one (gt id, tracker id) pair, per alpha.
struct PairTpCounts {
  int gt_id{0};
  int tracker_id{0};
  std::array<int, kNumAlphas> tp{};  // TPs of this pair at each alpha
};

// Collects PairTpCounts, indexed densely by (gt id, tracker id).
class PairTable {
 public:
  // Creates an empty table for the given id ranges.
  PairTable(int num_gt_ids, int num_tracker_ids);
  // Counts one TP of the pair at every alpha below num_alphas.
  void AddUpTo(int gt_id, int tracker_id, int num_alphas);
  // Counts one TP of the pair at alpha index `alpha`.
  void AddAt(int gt_id, int tracker_id, int alpha);
  // Returns the pairs in the order they were first added.
  std::span<const PairTpCounts> pairs() const { return pairs_; }

 private:
  PairTpCounts& Slot(int gt_id, int tracker_id);

  int num_tracker_ids_;
  std::vector<int> slot_;
  std::vector<PairTpCounts> pairs_;
};

// Fills AssA, AssRe and AssPr from the kept TPs per pair, dividing by max(1, assoc_tp) as TrackEval
// does; uses HOTA's per-id box counts.
void FillAssociation(std::span<const PairTpCounts> pairs, const HotaMatching& matching, HotaResult& result);

// Recomputes DetRe, DetPr, DetA, HOTA, OWTA and the alpha-0 fields from the others.
void FinalizeHota(HotaResult& result);

}  // namespace tgrsim::metrics
