#pragma once

#include <vector>

#include "assignment/linear_assignment.h"
#include "tracker/byte_association.h"
#include "tracker/detection.h"
#include "tracker/kalman_filter.h"
#include "tracker/tracker.h"

namespace tgrsim::tracker {

// ByteTrack's parameters (Zhang et al. 2022, the authors' BYTETracker defaults).
struct ByteTrackConfig {
  double track_thresh{0.5};  // high-score detections: score > this; low: 0.1 < score <= this
  double low_thresh{0.1};
  double new_track_margin{0.1};     // a new track needs score >= track_thresh + this
  double match_thresh{0.8};         // first association: 1 - IoU fused with the score, at most this
  double second_match_thresh{0.5};  // second association (low-score boxes), 1 - IoU
  double unconfirmed_thresh{0.7};   // tracks born last frame
  int track_buffer{30};             // frames a lost track is kept, at 30 fps
  double frame_rate_hz{25.0};       // scales the buffer: int(frame_rate / 30 * track_buffer)
  double duplicate_iou_distance{0.15};

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  // Visits the keys of section `tracker` (frame_rate_hz comes from the sequence).
  void Visit(FieldVisitor& v);
};

// ByteTrack's BYTETracker: deep_sort's Kalman filter, two-stage IoU association (high-score boxes
// with IoU fused with the score, then low-score boxes against the tracks still unmatched),
// unconfirmed tracks confirmed by a second hit, lost tracks kept for the buffer and re-found with
// their ids, duplicates between tracked and lost tracks removed. Assignments with a cost limit as
// lap.lapjv's extended matrix, solved with the SciPy-exact solver.
class ByteTracker final : public Tracker {
 public:
  explicit ByteTracker(const ByteTrackConfig& config);

  std::vector<TrackBox> Step(const TrackerFrame& frame) override { return Update(frame.detections); }

  // One frame; returns the activated tracked tracks (ByteTrack's online targets).
  std::vector<TrackBox> Update(const std::vector<Detection>& detections);

 private:
  using State = ByteTrackState;
  struct Track : ByteTrackRecord {
    Tlwh Box() const { return Tlwh::FromXyah(state.mean.head<4>()); }
  };

  void UpdateTrack(Track& track, const Detection& detection);
  // 1 - IoU (times the score when fuse) of every track and detection, row-major.
  std::vector<double> IouCost(const std::vector<Track*>& tracks, const std::vector<const Detection*>& dets, bool fuse) const;
  // The three associations (high boxes, low boxes, unconfirmed tracks); returns the high boxes left.
  std::vector<const Detection*> Associate(const std::vector<Track*>& pool, const std::vector<Track*>& unconfirmed,
                                          const std::vector<const Detection*>& high, const std::vector<const Detection*>& low);
  // Removes tracks lost too long, starts tracks for the confident boxes left, and rebuilds the
  // tracked and lost lists in ByteTrack's order without duplicates.
  void RebuildLists(const std::vector<const Detection*>& left);
  // Pairs (a, b) of a cost matrix with a per-pair cost limit (lap.lapjv's extend_cost/cost_limit).
  std::vector<std::pair<int, int>> Assign(const std::vector<double>& cost, int rows, int cols, double limit);

  ByteTrackConfig config_;
  KalmanFilter filter_;
  assignment::LinearAssignmentSolver solver_;
  std::vector<Track> tracked_;
  std::vector<Track> lost_;
  int frame_{0};
  int next_id_{1};
};

// Builds ByteTrack for a sequence (its frame rate, when known, scales the buffer).
std::unique_ptr<Tracker> MakeTracker(const ByteTrackConfig& config, const SequenceContext& sequence);

}  // namespace tgrsim::tracker
