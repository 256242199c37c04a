#include "metrics/clear.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "assignment/linear_assignment.h"

namespace tgrsim::metrics {

using assignment::Assignment;
using assignment::LinearAssignmentSolver;
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kMatchThreshold = 0.5;      // TrackEval CLEAR: IoU threshold
constexpr double kContinuityBonus = 1000.0;  // TrackEval: keeps last frame's pairs first
constexpr double kMostlyTracked = 0.8;       // MT: tracked ratio > 0.8
constexpr double kPartlyTracked = 0.2;       // PT: tracked ratio >= 0.2
constexpr int kNone = -1;

void FinalizeClear(ClearResult& r) {
  const double num_gt_ids = r.mt + r.ml + r.pt;
  const double tp = r.clr_tp;
  const double fn = r.clr_fn;
  const double fp = r.clr_fp;
  const double idsw = r.idsw;
  r.mtr = r.mt / std::max(1.0, num_gt_ids);
  r.mlr = r.ml / std::max(1.0, num_gt_ids);
  r.ptr = r.pt / std::max(1.0, num_gt_ids);
  r.clr_re = tp / std::max(1.0, tp + fn);
  r.clr_pr = tp / std::max(1.0, tp + fp);
  r.moda = (tp - fp) / std::max(1.0, tp + fn);
  r.mota = (tp - fp - idsw) / std::max(1.0, tp + fn);
  r.motp = r.motp_sum / std::max(1.0, tp);
  r.smota = (r.motp_sum - fp - idsw) / std::max(1.0, tp + fn);
  r.clr_f1 = tp / std::max(1.0, tp + 0.5 * fn + 0.5 * fp);
  r.fp_per_frame = fp / std::max(1.0, static_cast<double>(r.clr_frames));
  const double safe_log_idsw = r.idsw > 0 ? std::log10(idsw) : idsw;
  r.motal = (tp - fp - safe_log_idsw) / std::max(1.0, tp + fn);
}

}  // namespace

ClearResult ComputeClear(const EvalSequence& sequence) {
  ClearResult r;
  // TrackEval returns early here without its final fields (and with CLR_Frames 0)
  if (sequence.NumTrackerDets() == 0) {
    r.clr_fn = sequence.NumGtDets();
    r.ml = sequence.num_gt_ids;
    r.mlr = 1.0;
    return r;
  }
  if (sequence.NumGtDets() == 0) {
    r.clr_fp = sequence.NumTrackerDets();
    r.mlr = 1.0;
    return r;
  }
  r.clr_frames = sequence.num_frames;

  const auto num_gt_ids = static_cast<size_t>(sequence.num_gt_ids);
  std::vector<int> gt_id_count(num_gt_ids, 0);
  std::vector<int> gt_matched_count(num_gt_ids, 0);
  std::vector<int> gt_frag_count(num_gt_ids, 0);
  std::vector<int> prev_tracker_id(num_gt_ids, kNone);           // last tracker id ever matched (IDSW)
  std::vector<int> prev_timestep_tracker_id(num_gt_ids, kNone);  // tracker id matched in the last update
  std::vector<int> matched_now;

  LinearAssignmentSolver solver;
  std::vector<double> score;
  for (int t = 0; t < sequence.NumStoredFrames(); ++t) {
    const FrameView frame = sequence.Frame(t);
    const size_t num_gt = frame.gt_ids.size();
    const size_t num_tracker = frame.tracker_ids.size();
    if (num_gt == 0) {
      r.clr_fp += static_cast<int>(num_tracker);
      continue;
    }
    if (num_tracker == 0) {
      r.clr_fn += static_cast<int>(num_gt);
      for (const int g : frame.gt_ids) ++gt_id_count[static_cast<size_t>(g)];
      continue;
    }
    score.resize(num_gt * num_tracker);
    for (size_t i = 0; i < num_gt; ++i) {
      const int previous = prev_timestep_tracker_id[static_cast<size_t>(frame.gt_ids[i])];
      for (size_t j = 0; j < num_tracker; ++j) {
        const double similarity = frame.Similarity(i, j);
        double value = kContinuityBonus * (frame.tracker_ids[j] == previous ? 1.0 : 0.0) + similarity;
        if (similarity < kMatchThreshold - kEps) value = 0.0;
        score[i * num_tracker + j] = -value;
      }
    }
    const Assignment& assignment = solver.Solve(score, static_cast<int>(num_gt), static_cast<int>(num_tracker));

    for (const int g : frame.gt_ids) ++gt_id_count[static_cast<size_t>(g)];
    matched_now.assign(num_gt_ids, kNone);
    int num_matches = 0;
    double frame_iou_sum = 0.0;  // added to MOTP_sum per frame, as TrackEval does
    for (size_t k = 0; k < assignment.row_indices.size(); ++k) {
      const auto i = static_cast<size_t>(assignment.row_indices[k]);
      const auto j = static_cast<size_t>(assignment.col_indices[k]);
      if (!(-score[i * num_tracker + j] > 0.0 + kEps)) continue;
      const auto g = static_cast<size_t>(frame.gt_ids[i]);
      const int p = frame.tracker_ids[j];
      if (prev_tracker_id[g] != kNone && prev_tracker_id[g] != p) ++r.idsw;
      ++gt_matched_count[g];
      prev_tracker_id[g] = p;
      matched_now[g] = p;
      ++num_matches;
      frame_iou_sum += frame.Similarity(i, j);
    }
    r.motp_sum += frame_iou_sum;
    // a gt fragments when it becomes tracked after not being tracked in the last update
    for (size_t g = 0; g < num_gt_ids; ++g) {
      if (prev_timestep_tracker_id[g] == kNone && matched_now[g] != kNone) ++gt_frag_count[g];
    }
    prev_timestep_tracker_id.swap(matched_now);
    r.clr_tp += num_matches;
    r.clr_fn += static_cast<int>(num_gt) - num_matches;
    r.clr_fp += static_cast<int>(num_tracker) - num_matches;
  }

  for (size_t g = 0; g < num_gt_ids; ++g) {
    if (gt_id_count[g] == 0) continue;
    const double ratio = static_cast<double>(gt_matched_count[g]) / static_cast<double>(gt_id_count[g]);
    if (ratio > kMostlyTracked) {
      ++r.mt;
    } else if (ratio >= kPartlyTracked) {
      ++r.pt;
    }
    if (gt_frag_count[g] > 0) r.frag += gt_frag_count[g] - 1;
  }
  r.ml = sequence.num_gt_ids - r.mt - r.pt;
  FinalizeClear(r);
  return r;
}

ClearResult CombineClear(std::span<const ClearResult> sequences) {
  ClearResult combined;
  for (const ClearResult& s : sequences) {
    combined.clr_tp += s.clr_tp;
    combined.clr_fn += s.clr_fn;
    combined.clr_fp += s.clr_fp;
    combined.idsw += s.idsw;
    combined.mt += s.mt;
    combined.pt += s.pt;
    combined.ml += s.ml;
    combined.frag += s.frag;
    combined.clr_frames += s.clr_frames;
    combined.motp_sum += s.motp_sum;
  }
  FinalizeClear(combined);
  return combined;
}

}  // namespace tgrsim::metrics
