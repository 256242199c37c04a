#pragma once

// BoT-SORT (Aharon, Orfaig, Bobrovsky: "BoT-SORT: Robust Associations Multi-Pedestrian Tracking",
// 2022), as the authors' BoTSORT tracker and tools/track.py behave, with the harness's embedders as
// its re-identification features.

#include <memory>
#include <set>
#include <vector>

#include <Eigen/Core>

#include "assignment/linear_assignment.h"
#include "common/name_table.h"
#include "tracker/byte_association.h"
#include "tracker/camera_motion.h"
#include "tracker/detection.h"
#include "tracker/kalman_filter.h"
#include "tracker/tracker.h"

namespace tgrsim::tracker {

// How BoT-SORT compensates the camera's motion.
enum class CameraMotionMethod {
  kSparseOpticalFlow,  // GMC sparseOptFlow: corners, pyramidal Lucas-Kanade, partial affine (RANSAC)
  kNone,
};

// "sparse_optical_flow", "none".
const NameTable<CameraMotionMethod>& NamesOf(CameraMotionMethod);

// BoT-SORT's parameters (the authors' defaults in tools/track.py and bot_sort.py).
struct BotSortConfig {
  double track_high_thresh{0.6};    // first association: detections above this
  double track_low_thresh{0.1};     // detections at or below this are dropped; second association between
  double new_track_thresh{0.7};     // a new track needs at least this score
  int track_buffer{30};             // frames a lost track is kept, at 30 fps
  double match_thresh{0.8};         // first association: cost limit
  double second_match_thresh{0.5};  // second association (low-score boxes, IoU only)
  double unconfirmed_thresh{0.7};   // tracks born last frame
  double duplicate_iou_distance{0.15};
  bool with_reid{true};            // IoU fused with appearance (the harness's embedders)
  double proximity_thresh{0.5};    // appearance counts only where 1 - IoU is at most this
  double appearance_thresh{0.25};  // ... and the cosine distance / 2 at most this
  double feature_momentum{0.9};    // a track's feature: 0.9 old + 0.1 new, normalised
  CameraMotionMethod camera_motion{CameraMotionMethod::kSparseOpticalFlow};
  double aspect_ratio_thresh{1.6};  // tracks wider than this (w / h) are not reported
  double min_box_area{10.0};        // ... nor tracks of this area or less (px^2)
  double frame_rate_hz{30.0};       // scales the buffer: int(frame_rate / 30 * track_buffer)

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  // Visits the keys of section `tracker` (frame_rate_hz comes from the sequence).
  void Visit(FieldVisitor& v);
  bool UsesAppearance() const { return with_reid; }
  // Every box reaches the tracker (its own thresholds sort them), so none leaves before pairing.
  double AppearanceMinConfidence() const { return 0.0; }
  bool NeedsImage() const { return camera_motion != CameraMotionMethod::kNone; }
};

// BoT-SORT: ByteTrack's two-stage association with a Kalman filter on (x, y, w, h), the tracks'
// states moved by the estimated camera motion before matching, and IoU fused with appearance
// (min of the score-fused IoU distance and the gated cosine distance) in the first stage and for
// unconfirmed tracks. Reports every tracked track whose box passes the area and aspect checks.
class BotSortTracker final : public Tracker {
 public:
  explicit BotSortTracker(const BotSortConfig& config);

  std::vector<TrackBox> Step(const TrackerFrame& frame) override;
  // One frame without camera-motion compensation input (the identity map).
  std::vector<TrackBox> Update(const std::vector<Detection>& detections, const Eigen::Matrix<double, 2, 3>& warp);

  // Moves a state by the camera's motion: (x, y) by the affine map, and every other pair of the
  // state (w, h and the velocities) by its linear part, as BoT-SORT's multi_gmc does.
  static KalmanFilter::Gaussian Warp(const KalmanFilter::Gaussian& state, const Eigen::Matrix<double, 2, 3>& warp);

 private:
  using State = ByteTrackState;
  struct Track : ByteTrackRecord {
    Eigen::VectorXd feature;  // smoothed, unit length (empty without appearance)
    Tlwh Box() const;
  };
  // A detection as the tracker uses it (its feature normalised).
  struct Candidate {
    Tlwh box;
    double score{0.0};
    Eigen::VectorXd feature;
  };
  // The first-stage / unconfirmed cost: score-fused IoU distance, with appearance its minimum with
  // the gated embedding distance.
  std::vector<double> FusedCost(const std::vector<Track*>& tracks, const std::vector<const Candidate*>& dets) const;
  void UpdateTrack(Track& track, const Candidate& det);

  BotSortConfig config_;
  KalmanFilter filter_{KalmanBox::kXywh};
  CameraMotion camera_motion_;
  assignment::LinearAssignmentSolver solver_;
  std::vector<Track> tracked_;
  std::vector<Track> lost_;
  std::set<int> removed_ids_;  // ids of every track removed in an earlier frame
  int frame_{0};
  int next_id_{1};
};

// Builds BoT-SORT for a sequence (its frame rate, when known, scales the buffer).
std::unique_ptr<Tracker> MakeTracker(const BotSortConfig& config, const SequenceContext& sequence);

}  // namespace tgrsim::tracker
