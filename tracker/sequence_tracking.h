#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "dataset/feature_detections.h"
#include "dataset/mot_file.h"
#include "tracker/appearance.h"
#include "tracker/byte_tracker.h"
#include "tracker/deep_sort_tracker.h"
#include "tracker/hog_detector.h"
#include "tracker/onnx_embedder.h"
#include "tracker/simulated_detector.h"

namespace tgrsim::tracker {

// Where the detections come from.
enum class DetectionSource {
  kSimulated,  // SimulatedDetector on gt/gt.txt and gt/gt_hs.txt
  kFiles,      // det/det_wb.txt and det/det_hs.txt (MOTChallenge detections, as the authors' YOLOv5 write them)
  kHog,        // OpenCV's HOG people detector on the frames (whole-body boxes only)
  kFeatures,   // deep_sort files with the features: features_wb and features_hs (.npy or text)
};

// Which embedder turns crops into features (not used with kFeatures).
// kLearned (the default): the shipped whole-body and head-shoulder models, one per part
// (ShippedWholeBodyModel); kBuiltin: the hand-made colour descriptor, the no-model fallback.
enum class EmbedderKind { kBuiltin, kOnnx, kLearned };

// Which tracker runs: the DeepSORT family's presets (DeepSortConfig) or ByteTrack.
enum class TrackerType { kTgrmpt, kDeepSort, kSort, kByteTrack };

// How a sequence folder is tracked.
struct TrackingOptions {
  DetectionSource source{DetectionSource::kSimulated};
  std::filesystem::path features_wb{"det/det_wb.npy"};  // kFeatures; relative paths are inside the sequence folder
  std::filesystem::path features_hs{"det/det_hs.npy"};
  SimulatedDetectorConfig detector;  // kSimulated
  HogDetectorConfig hog;             // kHog
  EmbedderKind embedder{EmbedderKind::kLearned};
  OnnxEmbedderConfig onnx;           // kOnnx: one model for both parts
  OnnxEmbedderConfig learned_wb{ShippedWholeBodyModel()};      // kLearned: whole-body crops
  OnnxEmbedderConfig learned_hs{ShippedHeadShoulderModel()};   // kLearned: head-shoulder crops
  FeatureParts parts{FeatureParts::kBoth};
  bool normalise_parts{true};
  TrackerType type{TrackerType::kTgrmpt};
  DeepSortConfig tracker{DeepSortConfig::Tgrmpt()};  // every type but kByteTrack; starts as the type's preset
  ByteTrackConfig byte_track;
  std::filesystem::path export_detections;  // non-empty: write the boxes used (det_wb.txt, det_hs.txt) here
  std::filesystem::path export_features;    // non-empty: write boxes + features (det_wb.npy, det_hs.npy, deep_sort's layout)

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  // Sets the type and the DeepSORT-family config to the type's preset.
  void SetTracker(TrackerType tracker_type);
  bool UsesAppearance() const { return type != TrackerType::kByteTrack && tracker.use_appearance; }
};

// Figures of one run.
struct TrackingReport {
  int frames{0};
  double detect_s{0.0};
  double embed_s{0.0};
  double track_s{0.0};
  int degenerate_boxes{0};  // track boxes with width or height <= 0, left out of the output
};

// Tracks one frame after another: detections (simulated, given, or from the frame's pixels), the
// appearance features of their crops, then the tracker. Used by TrackSequence (frames from disk)
// and by scenario runs (frames from memory). Not copyable; one per sequence.
class SequenceTracker {
 public:
  // image size bounds the simulated detector's false positives; frame_rate_hz scales ByteTrack's
  // buffer. Throws InputError for bad options or an ONNX model that does not load or fit.
  SequenceTracker(const TrackingOptions& options, int image_width_px, int image_height_px, double frame_rate_hz);
  ~SequenceTracker();
  SequenceTracker(const SequenceTracker&) = delete;
  SequenceTracker& operator=(const SequenceTracker&) = delete;

  // Whether Step needs the frame image (HOG, or appearance features from crops).
  bool NeedsImage() const;

  // Tracks the next frame (1-based `frame`). `truth` feeds the simulated detector; `given` holds the
  // detections of kFiles / kFeatures; `bgr` is the frame (may be empty when NeedsImage() is false).
  // Returns the tracker's rows (MOTChallenge, 1-based boxes, degenerate boxes left out).
  std::vector<dataset::MotRow> Step(int frame, const std::vector<TruthBox>& truth, FrameDetections given,
                                    const cv::Mat& bgr);

  // Writes what options.export_detections / export_features ask for (boxes and features of every
  // frame so far); throws InputError when a file cannot be written.
  void WriteExports() const;

  const TrackingReport& Report() const { return report_; }

 private:
  struct Parts;
  TrackingOptions options_;
  std::unique_ptr<Parts> parts_;
  TrackingReport report_;
};

// A MOTChallenge row (1-based box, id -1 as detection files have it) of a 0-based image box.
dataset::MotRow ToMotRow(int frame, const Tlwh& box, double confidence);

// Tracks a MOTChallenge / TGRDB sequence folder (seqinfo.ini, img1/, gt/gt.txt and gt/gt_hs.txt, or
// det/det_wb.txt and det/det_hs.txt, or deep_sort feature files). Returns the tracker's rows
// (MOTChallenge, 1-based boxes; boxes the Kalman filter made degenerate are left out and counted);
// throws InputError naming a missing or bad file.
std::vector<dataset::MotRow> TrackSequence(const std::filesystem::path& sequence, const TrackingOptions& options,
                                           TrackingReport* report = nullptr);

}  // namespace tgrsim::tracker
