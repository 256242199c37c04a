#pragma once

#include <deque>
#include <string>
#include <vector>

#include "assignment/linear_assignment.h"
#include "common/name_table.h"
#include "tracker/detection.h"
#include "tracker/kalman_filter.h"
#include "tracker/tracker.h"

namespace tgrsim::tracker {

// How a track's appearance gallery is compared with a detection's feature.
enum class GalleryDistance {
  kMin,   // smallest cosine distance to any gallery feature (deep_sort)
  kMean,  // mean cosine distance over the gallery (TGRMPT)
};

// "min", "mean".
const NameTable<GalleryDistance>& NamesOf(GalleryDistance);

// Cosine distance (1 - cos) of a feature to a gallery of features, the smallest or the mean over
// the gallery; 1 for an empty gallery or a zero vector (deep_sort normalises both sides).
double GalleryCosineDistance(const std::deque<Eigen::VectorXf>& gallery, const Eigen::VectorXf& feature, GalleryDistance kind);

// The DeepSORT family in one configuration: TGRMPT (the defaults), the original DeepSORT and an
// IoU-only SORT are presets. Every TGRMPT change of the paper is a value here, so its ablations run.
struct DeepSortConfig {
  bool use_appearance{true};     // false: IoU association only (SORT)
  bool matching_cascade{false};  // deep_sort: match tracks by time since update, oldest last
  bool gating{false};            // deep_sort: Mahalanobis gate at chi2(4, 0.95) on appearance costs
  GalleryDistance distance{GalleryDistance::kMean};
  int gallery_budget{50};  // features kept per track (the last ones)
  // tau: appearance matches need a distance at most this. The paper's 0.85 was chosen by its Fig. 4
  // sweep for its ResNet-18 features on TGRDB; 0.7 was chosen the same way (a sweep on train groups,
  // docs/reid.md) for the shipped learned models, the default appearance. --tau 0.85 gives the paper's.
  double max_cosine_distance{0.7};
  double max_iou_distance{0.7};  // IoU stage: 1 - IoU at most this
  int max_age{0};                // frames a confirmed track survives without a match; 0: forever
  int n_init{3};                 // hits that confirm a track
  double min_confidence{0.8};    // detections below are not used (TGRMPT: wb confidence >= 0.8)

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  // Visits the keys of section `tracker`.
  void Visit(FieldVisitor& v);
  bool UsesAppearance() const { return use_appearance; }
  // With appearance, low-confidence wb boxes leave before pairing, as in the authors' pipeline.
  double AppearanceMinConfidence() const { return min_confidence; }

  static DeepSortConfig Tgrmpt();    // paper's TGRMPT: no cascade, no gating, mean over 50, never deleted; tau 0.7 (above)
  static DeepSortConfig DeepSort();  // nwojke's deep_sort_app: cascade, gating, min distance, budget 100, 0.2, max_age 30
  static DeepSortConfig Sort();      // IoU only, max_age 1, n_init 3 (SORT's behaviour in this framework)
};

// deep_sort's tracker (nwojke) with TGRMPT's changes selectable: Kalman filter on the whole-body
// box, tentative / confirmed / deleted tracks, appearance assignment (cascade or one stage) then an
// IoU stage for unconfirmed tracks and tracks missed for exactly one frame; SciPy-exact assignment.
class DeepSortTracker final : public Tracker {
 public:
  explicit DeepSortTracker(const DeepSortConfig& config);

  std::vector<TrackBox> Step(const TrackerFrame& frame) override { return Update(frame.detections); }

  // Processes one frame: predicts every track, associates the detections (those with confidence
  // >= min_confidence), updates, starts tracks for unmatched detections. Returns what deep_sort_app
  // writes: confirmed tracks updated this frame or missed only in this frame, in track order.
  std::vector<TrackBox> Update(const std::vector<Detection>& detections);

  // Number of live tracks (any state).
  size_t NumTracks() const { return tracks_.size(); }

 private:
  enum class State { kTentative, kConfirmed, kDeleted };
  struct Track {
    int id{0};
    KalmanFilter::Gaussian state;
    State status{State::kTentative};
    int hits{1};
    int age{1};
    int time_since_update{0};
    std::vector<Eigen::VectorXf> pending_features;  // since the last gallery update
    std::deque<Eigen::VectorXf> gallery;            // confirmed tracks: the last gallery_budget features
    // the sum of the gallery's unit vectors: the mean cosine distance is 1 - sum . f / (n |f|), one
    // dot product per track and detection instead of one per gallery feature
    Eigen::VectorXd unit_sum;
  };
  struct Matching {
    std::vector<std::pair<int, int>> matches;  // (track index, detection index)
    std::vector<int> unmatched_tracks;
    std::vector<int> unmatched_detections;
  };

  // The frame's matching: appearance (cascade or one stage) for confirmed tracks, then IoU for
  // unconfirmed tracks and tracks missed for one frame (every track without appearance).
  Matching Associate(const std::vector<Detection>& detections);
  // Kalman updates of matched tracks, deletion of missed tentative and too old tracks, new tracks.
  void ApplyMatching(const Matching& matching, const std::vector<Detection>& detections);
  // Confirmed tracks take their pending features into the gallery (the last gallery_budget).
  void UpdateGalleries();
  Matching MinCostMatching(bool appearance, double max_distance, const std::vector<int>& track_indices,
                           const std::vector<int>& detection_indices, const std::vector<Detection>& detections);

  DeepSortConfig config_;
  KalmanFilter filter_;
  assignment::LinearAssignmentSolver solver_;
  std::vector<Track> tracks_;
  std::vector<Eigen::VectorXd> detection_units_;  // this frame's features as unit vectors (mean distance)
  int next_id_{1};
};

// Builds the tracker of a DeepSORT-family config (the registry's factory).
std::unique_ptr<Tracker> MakeTracker(const DeepSortConfig& config, const SequenceContext& sequence);

}  // namespace tgrsim::tracker
