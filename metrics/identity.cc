#include "metrics/identity.h"

#include <algorithm>
#include <vector>

#include "assignment/linear_assignment.h"

namespace tgrsim::metrics {

using assignment::Assignment;
using assignment::LinearAssignmentSolver;
namespace {

constexpr double kMatchThreshold = 0.5;  // TrackEval Identity: IoU >= 0.5, no epsilon

void FinalizeIdentity(IdentityResult& r) {
  const double tp = r.idtp;
  r.idr = tp / std::max(1.0, tp + r.idfn);
  r.idp = tp / std::max(1.0, tp + r.idfp);
  r.idf1 = tp / std::max(1.0, tp + 0.5 * r.idfp + 0.5 * r.idfn);
}

}  // namespace

IdentityResult ComputeIdentity(const EvalSequence& sequence) {
  IdentityResult r;
  // TrackEval returns early here without its final fields
  if (sequence.NumTrackerDets() == 0) {
    r.idfn = sequence.NumGtDets();
    return r;
  }
  if (sequence.NumGtDets() == 0) {
    r.idfp = sequence.NumTrackerDets();
    return r;
  }
  const auto num_tracker_ids = static_cast<size_t>(sequence.num_tracker_ids);
  std::vector<double> potential(static_cast<size_t>(sequence.num_gt_ids) * num_tracker_ids, 0.0);
  for (int t = 0; t < sequence.NumStoredFrames(); ++t) {
    const FrameView frame = sequence.Frame(t);
    for (size_t i = 0; i < frame.gt_ids.size(); ++i) {
      for (size_t j = 0; j < frame.tracker_ids.size(); ++j) {
        if (frame.Similarity(i, j) >= kMatchThreshold) {
          potential[static_cast<size_t>(frame.gt_ids[i]) * num_tracker_ids + static_cast<size_t>(frame.tracker_ids[j])] += 1.0;
        }
      }
    }
  }
  // only ids with some potential can change the optimum; solve on that submatrix
  std::vector<int> rows;
  std::vector<int> cols;
  std::vector<char> col_used(num_tracker_ids, 0);
  for (int g = 0; g < sequence.num_gt_ids; ++g) {
    bool any = false;
    for (size_t p = 0; p < num_tracker_ids; ++p) {
      if (potential[static_cast<size_t>(g) * num_tracker_ids + p] > 0.0) {
        any = true;
        col_used[p] = 1;
      }
    }
    if (any) rows.push_back(g);
  }
  for (size_t p = 0; p < num_tracker_ids; ++p) {
    if (col_used[p]) cols.push_back(static_cast<int>(p));
  }
  double matched = 0.0;
  if (!rows.empty()) {
    std::vector<double> score(rows.size() * cols.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      for (size_t j = 0; j < cols.size(); ++j) {
        score[i * cols.size() + j] = potential[static_cast<size_t>(rows[i]) * num_tracker_ids + static_cast<size_t>(cols[j])];
      }
    }
    LinearAssignmentSolver solver;
    const Assignment& assignment = solver.SolveMaximize(score, static_cast<int>(rows.size()), static_cast<int>(cols.size()));
    for (size_t k = 0; k < assignment.row_indices.size(); ++k) {
      matched +=
          score[static_cast<size_t>(assignment.row_indices[k]) * cols.size() + static_cast<size_t>(assignment.col_indices[k])];
    }
  }
  r.idtp = static_cast<int>(matched);
  r.idfn = sequence.NumGtDets() - r.idtp;
  r.idfp = sequence.NumTrackerDets() - r.idtp;
  FinalizeIdentity(r);
  return r;
}

IdentityResult CombineIdentity(std::span<const IdentityResult> sequences) {
  IdentityResult combined;
  for (const IdentityResult& s : sequences) {
    combined.idtp += s.idtp;
    combined.idfn += s.idfn;
    combined.idfp += s.idfp;
  }
  FinalizeIdentity(combined);
  return combined;
}

}  // namespace tgrsim::metrics
