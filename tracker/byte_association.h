#pragma once

// The association steps ByteTrack and the trackers built on it (BoT-SORT) share: their box overlap,
// lap.lapjv's assignment with a cost limit, and the removal of duplicate tracked / lost tracks.

#include <utility>
#include <vector>

#include "assignment/linear_assignment.h"
#include "tracker/detection.h"
#include "tracker/kalman_filter.h"

namespace tgrsim::tracker {

// A ByteTrack-style track's state: tracked, lost (kept for the buffer), removed.
enum class ByteTrackState { kTracked, kLost, kRemoved };

// What ByteTrack and the trackers built on it keep of a track (each adds its own box form).
struct ByteTrackRecord {
  int id{0};
  KalmanFilter::Gaussian state;
  ByteTrackState status{ByteTrackState::kTracked};
  bool activated{false};
  double score{0.0};
  int frame{0};  // last frame updated
  int start_frame{0};
};

// ByteTrack's box overlap: areas and intersections counted with +1 px (cython_bbox convention).
double ByteIou(const Tlwh& a, const Tlwh& b);

// Pairs (row, column) of a row-major cost matrix as lap.lapjv(extend_cost=True, cost_limit=limit)
// returns them: the (rows + cols) square matrix with limit / 2 for leaving a row or a column
// unmatched, solved with the SciPy-exact solver; pairs sorted by row.
std::vector<std::pair<int, int>> LapjvPairs(assignment::LinearAssignmentSolver& solver, const std::vector<double>& cost, int rows,
                                            int cols, double limit);

// ByteTrack's remove_duplicate_stracks: a tracked and a lost track closer than max_iou_distance
// (1 - ByteIou) are one person; the one followed for longer stays. Track has Box(), frame and
// start_frame.
template <class Track>
void RemoveDuplicateTracks(std::vector<Track>& tracked, std::vector<Track>& lost, double max_iou_distance) {
  std::vector<char> drop_tracked(tracked.size(), 0);
  std::vector<char> drop_lost(lost.size(), 0);
  for (size_t p = 0; p < tracked.size(); ++p) {
    for (size_t q = 0; q < lost.size(); ++q) {
      if (1.0 - ByteIou(tracked[p].Box(), lost[q].Box()) >= max_iou_distance) continue;
      const int time_p = tracked[p].frame - tracked[p].start_frame;
      const int time_q = lost[q].frame - lost[q].start_frame;
      (time_p > time_q ? drop_lost[q] : drop_tracked[p]) = 1;
    }
  }
  std::vector<Track> kept_tracked;
  std::vector<Track> kept_lost;
  for (size_t p = 0; p < tracked.size(); ++p) {
    if (!drop_tracked[p]) kept_tracked.push_back(std::move(tracked[p]));
  }
  for (size_t q = 0; q < lost.size(); ++q) {
    if (!drop_lost[q]) kept_lost.push_back(std::move(lost[q]));
  }
  tracked = std::move(kept_tracked);
  lost = std::move(kept_lost);
}

}  // namespace tgrsim::tracker
