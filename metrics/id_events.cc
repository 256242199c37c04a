#include "metrics/id_events.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "assignment/linear_assignment.h"

namespace tgrsim::metrics {
namespace {

// Whether frame f of a person's row lies within `window` frames after an entry into the ground truth
// or before an exit from it (see IdTimeline).
bool NearEntryOrExit(const std::vector<int>& row, int f, int window) {
  const int frames = static_cast<int>(row.size());
  const auto out = [&](int k) { return row[static_cast<size_t>(k)] == -2; };
  // the start of this run of frames in the ground truth
  int start = f;
  while (start > 0 && !out(start - 1)) --start;
  if (start > 0 && f - start <= window) return true;
  int end = f;
  while (end + 1 < frames && !out(end + 1)) ++end;
  return end + 1 < frames && end - f <= window;
}

}  // namespace

double IdTimeline::ReappearSameIdShare() const {
  if (reappearances == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(reappearances_recovered) / reappearances;
}

double IdTimeline::ReappearSettledSameIdShare() const {
  if (reappearances == 0) return std::numeric_limits<double>::quiet_NaN();
  return static_cast<double>(reappearances_settled_recovered) / reappearances;
}

std::string IdEventName(IdEventKind kind) {
  switch (kind) {
    case IdEventKind::kIdSwitch: return "id_switch";
    case IdEventKind::kLost: return "lost";
    case IdEventKind::kReappearance: return "reappearance";
  }
  return "?";
}

IdTimeline ComputeIdTimeline(const EvalSequence& sequence, const IdEventConfig& config) {
  IdTimeline out;
  const int people = sequence.num_gt_ids;
  const int frames = sequence.num_frames;
  // gt ids ascending: contiguous ids are assigned in sorted order of the original ids
  out.gt_ids = sequence.gt_original_ids;
  out.assigned.assign(static_cast<size_t>(people), std::vector<int>(static_cast<size_t>(frames), -2));
  std::vector<int> previous_match(static_cast<size_t>(people), -1);  // contiguous tracker id of the last frame's pair
  assignment::LinearAssignmentSolver solver;
  std::vector<double> score;
  for (int t = 0; t < sequence.NumStoredFrames(); ++t) {
    const FrameView view = sequence.Frame(t);
    const int frame = sequence.frame_numbers[static_cast<size_t>(t)];
    const auto n_gt = static_cast<int>(view.gt_ids.size());
    const auto n_tr = static_cast<int>(view.tracker_ids.size());
    for (int i = 0; i < n_gt; ++i)
      out.assigned[static_cast<size_t>(view.gt_ids[static_cast<size_t>(i)])][static_cast<size_t>(frame - 1)] = -1;
    if (n_gt == 0 || n_tr == 0) {
      continue;
    }
    // CLEAR's matching: pairs continued from the previous frame first (a large bonus), then IoU
    score.assign(static_cast<size_t>(n_gt * n_tr), 0.0);
    for (int i = 0; i < n_gt; ++i) {
      for (int j = 0; j < n_tr; ++j) {
        const double iou = view.Similarity(static_cast<size_t>(i), static_cast<size_t>(j));
        if (iou < config.iou_threshold - std::numeric_limits<double>::epsilon()) continue;
        const bool continued =
            previous_match[static_cast<size_t>(view.gt_ids[static_cast<size_t>(i)])] == view.tracker_ids[static_cast<size_t>(j)];
        score[static_cast<size_t>(i * n_tr + j)] = iou + (continued ? 1000.0 : 0.0);
      }
    }
    const assignment::Assignment& pairs = solver.SolveMaximize(score, n_gt, n_tr);
    for (size_t k = 0; k < pairs.row_indices.size(); ++k) {
      const int i = pairs.row_indices[k];
      const int j = pairs.col_indices[k];
      if (score[static_cast<size_t>(i * n_tr + j)] <= 0.0) continue;
      const int g = view.gt_ids[static_cast<size_t>(i)];
      const int tracker = view.tracker_ids[static_cast<size_t>(j)];
      out.assigned[static_cast<size_t>(g)][static_cast<size_t>(frame - 1)] =
          sequence.tracker_original_ids[static_cast<size_t>(tracker)];
    }
    for (int g = 0; g < people; ++g) previous_match[static_cast<size_t>(g)] = -1;
    for (size_t k = 0; k < pairs.row_indices.size(); ++k) {
      const int i = pairs.row_indices[k];
      const int j = pairs.col_indices[k];
      if (score[static_cast<size_t>(i * n_tr + j)] <= 0.0) continue;
      previous_match[static_cast<size_t>(view.gt_ids[static_cast<size_t>(i)])] = view.tracker_ids[static_cast<size_t>(j)];
    }
  }
  // events per person, from the timeline
  for (int g = 0; g < people; ++g) {
    const std::vector<int>& row = out.assigned[static_cast<size_t>(g)];
    const int gt_id = out.gt_ids[static_cast<size_t>(g)];
    int last_id = -1;    // last matched tracker id
    int absent_run = 0;  // frames out of the ground truth so far
    bool seen = false;   // in the ground truth before
    int previous_state = -2;
    for (int f = 0; f < frames; ++f) {
      const int state = row[static_cast<size_t>(f)];
      if (state == -2) {
        ++absent_run;
        previous_state = state;
        continue;
      }
      if (seen && absent_run >= config.min_absence_frames && last_id >= 0) {
        IdEvent e;
        e.kind = IdEventKind::kReappearance;
        e.frame = f + 1;
        e.gt_id = gt_id;
        e.previous_tracker_id = last_id;
        e.absent_frames = absent_run;
        for (int k = f; k < std::min(frames, f + config.grace_frames + 1); ++k) {
          if (row[static_cast<size_t>(k)] >= 0) {
            e.tracker_id = row[static_cast<size_t>(k)];
            break;
          }
        }
        e.recovered = e.tracker_id == last_id;
        for (int k = f; k < std::min(frames, f + config.settle_frames + 1); ++k) {
          if (row[static_cast<size_t>(k)] >= 0) e.settled_tracker_id = row[static_cast<size_t>(k)];
        }
        e.settled_recovered = e.settled_tracker_id == last_id;
        ++out.reappearances;
        if (e.recovered) ++out.reappearances_recovered;
        if (e.settled_recovered) ++out.reappearances_settled_recovered;
        out.events.push_back(e);
      }
      seen = true;
      absent_run = 0;
      if (state >= 0) {
        if (last_id >= 0 && state != last_id) {
          IdEvent e;
          e.kind = IdEventKind::kIdSwitch;
          e.frame = f + 1;
          e.gt_id = gt_id;
          e.previous_tracker_id = last_id;
          e.tracker_id = state;
          e.near_entry_exit = NearEntryOrExit(row, f, config.entry_exit_frames);
          out.events.push_back(e);
          ++out.id_switches;
          if (e.near_entry_exit) ++out.id_switches_near_entry_exit;
        }
        last_id = state;
      } else if (previous_state >= 0) {
        out.events.push_back({IdEventKind::kLost, f + 1, gt_id, previous_state, -1, false, 0});
        ++out.lost;
      }
      previous_state = state;
    }
  }
  std::stable_sort(out.events.begin(), out.events.end(),
                   [](const IdEvent& a, const IdEvent& b) { return a.frame != b.frame ? a.frame < b.frame : a.gt_id < b.gt_id; });
  return out;
}

}  // namespace tgrsim::metrics
