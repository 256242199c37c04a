#pragma once

// OC-SORT (Cao, Pang, Weng, Khirodkar, Kitani: "Observation-Centric SORT: Rethinking SORT for
// Robust Multi-Object Tracking", CVPR 2023), as the authors' OCSort tracker behaves.

#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "assignment/linear_assignment.h"
#include "tracker/detection.h"
#include "tracker/tracker.h"

namespace tgrsim::tracker {

// OC-SORT's parameters (the authors' defaults for MOT17: tools/run_ocsort.py, utils/args.py).
struct OcSortConfig {
  double det_thresh{0.6};     // --track_thresh: detections with a score above this are associated
  double iou_threshold{0.3};  // --iou_thresh: a match needs IoU at least this
  int max_age{30};            // frames a track survives without a match
  int min_hits{3};            // consecutive hits before a track is reported (every track in the first min_hits frames)
  int delta_t{3};             // --deltat: the direction is taken from the observation this many frames back
  double inertia{0.2};        // --inertia: weight of the direction-consistency (momentum) cost
  bool use_byte{false};       // --use_byte: a second round with the low-score boxes (0.1 < score < det_thresh)

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  // Visits the keys of section `tracker`.
  void Visit(FieldVisitor& v);
};

// OC-SORT: SORT's Kalman filter on (centre, area, aspect ratio) with constant velocity, plus its
// three observation-centric parts: the re-update (ORU: when a lost track is found again, the filter
// goes back to its state at the loss and is updated along a straight virtual trajectory between the
// two observations), the momentum term (OCM: the angle between the track's direction, from its
// observations delta_t apart, and the direction to each detection is added to the IoU), and the
// recovery (OCR: detections left over are matched to the last observations of the tracks left
// over). Tracks are reported with their last observed box. Assignment: the SciPy-exact solver.
class OcSortTracker final : public Tracker {
 public:
  explicit OcSortTracker(const OcSortConfig& config);

  std::vector<TrackBox> Step(const TrackerFrame& frame) override { return Update(frame.detections); }
  // One frame; returns the tracks updated this frame with enough hits, in the authors' order.
  std::vector<TrackBox> Update(const std::vector<Detection>& detections);

  // A box with its score as OC-SORT keeps observations: x1, y1, x2, y2, score; all -1: none.
  using Observation = Eigen::Matrix<double, 5, 1>;
  using State = Eigen::Matrix<double, 7, 1>;  // x, y, s (area), r (w / h), vx, vy, vs
  using Covariance = Eigen::Matrix<double, 7, 7>;

  // The filter of one track, with the state saved at the first missed frame for the re-update.
  class Filter {
   public:
    explicit Filter(const Observation& box);
    void Predict();
    // An observation (x, y, s, r), or none (the track was missed).
    void Update(const std::optional<Eigen::Vector4d>& z);
    const State& x() const { return x_; }
    State& x() { return x_; }

   private:
    void Correct(const Eigen::Vector4d& z);
    // ORU: back to the saved state, then along the virtual trajectory to the new observation.
    void ReUpdate();

    State x_;
    Covariance P_;
    bool observed_{false};
    std::vector<std::optional<Eigen::Vector4d>> history_;  // one entry per Update call
    struct Saved {
      State x;
      Covariance P;
      std::vector<std::optional<Eigen::Vector4d>> history;
    };
    std::optional<Saved> saved_;
  };

 private:
  struct Track {
    Track(int track_id, const Observation& box) : id(track_id), filter(box) {}
    int id{0};
    Filter filter;
    int time_since_update{0};
    int hits{0};
    int hit_streak{0};
    int age{0};
    Observation last_observation{Observation::Constant(-1.0)};
    std::map<int, Observation> observations;  // by age at the update
    std::optional<Eigen::Vector2d> velocity;  // unit direction (dy, dx) over delta_t
  };
  // Pairs (detection, track) of the cost matrix (rows: detections), SciPy-exact.
  std::vector<std::pair<int, int>> Assign(const std::vector<double>& cost, int rows, int cols);
  void UpdateTrack(Track& track, const Observation& box) const;
  // The observation delta_t frames before the track's age (or the closest before), or none.
  Observation PreviousObservation(const Track& track) const;

  OcSortConfig config_;
  assignment::LinearAssignmentSolver solver_;
  std::vector<Track> tracks_;
  int frame_count_{0};
  int next_id_{1};
};

// Builds OC-SORT (the registry's factory).
std::unique_ptr<Tracker> MakeTracker(const OcSortConfig& config, const SequenceContext& sequence);

}  // namespace tgrsim::tracker
