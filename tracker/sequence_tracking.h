#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/name_table.h"
#include "dataset/mot_file.h"
#include "tracker/appearance.h"
#include "tracker/frame_detections.h"
#include "tracker/onnx_embedder.h"
#include "tracker/registry.h"

namespace tgrsim::tracker {

// Which embedder turns crops into features (not used when the source gives features).
// kLearned (the default): the shipped whole-body and head-shoulder models, one per part
// (ShippedWholeBodyModel); kBuiltin: the hand-made colour descriptor, the no-model fallback.
enum class EmbedderKind { kBuiltin, kOnnx, kLearned };

// "builtin", "onnx", "learned".
const NameTable<EmbedderKind>& NamesOf(EmbedderKind);

// How a sequence is tracked: where the detections come from, how crops become features, which
// tracker runs (both by their registered names, tracker/registry.h).
struct TrackingOptions {
  DetectionSourceSpec detector{MakeDetectionSourceSpec("sim")};
  EmbedderKind embedder{EmbedderKind::kLearned};
  OnnxEmbedderConfig onnx;                                    // kOnnx: one model for both parts
  OnnxEmbedderConfig learned_wb{ShippedWholeBodyModel()};     // kLearned: whole-body crops
  OnnxEmbedderConfig learned_hs{ShippedHeadShoulderModel()};  // kLearned: head-shoulder crops
  FeatureParts parts{FeatureParts::kBoth};
  TrackedBoxes boxes{TrackedBoxes::kWholeBody};  // which boxes are tracked and reported
  bool normalise_parts{true};
  TrackerSpec tracker{MakeTrackerSpec("tgrmpt")};
  std::filesystem::path export_detections;  // non-empty: write the boxes used (det_wb.txt, det_hs.txt) here
  std::filesystem::path export_features;    // non-empty: write boxes + features (det_wb.npy, det_hs.npy, deep_sort's layout)

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  bool UsesAppearance() const { return tracker.config->UsesAppearance(); }
};

// Figures of one run.
struct TrackingReport {
  int frames{0};
  double detect_s{0.0};
  double embed_s{0.0};
  double track_s{0.0};
  int degenerate_boxes{0};  // track boxes with width or height <= 0, left out of the output
};

// Tracks one frame after another: the detection source's boxes, the appearance features of their
// crops, then the tracker. Used by TrackSequence (frames from disk) and by scenario runs (frames
// from memory). Knows trackers and sources only through their interfaces. One per sequence.
class SequenceTracker {
 public:
  // Throws InputError for bad options or an ONNX model that does not load or fit.
  SequenceTracker(const TrackingOptions& options, const SequenceContext& sequence);
  ~SequenceTracker();
  SequenceTracker(const SequenceTracker&) = delete;
  SequenceTracker& operator=(const SequenceTracker&) = delete;

  // Lets the detection source read its files of a sequence folder (detection or feature files).
  void LoadSequenceFiles(const std::filesystem::path& sequence, int seq_length);

  // Whether Step needs the ground truth of each frame (the simulated detector).
  bool NeedsTruth() const;
  // Whether Step needs the image of this frame (a pixel detector, appearance from crops, a
  // tracker that looks at the pixels).
  bool NeedsImage(int frame_index) const;
  // Whether any frame may need its image.
  bool NeedsImages() const;

  // Tracks the next frame (1-based `frame`). `truth` feeds a source that NeedsTruth(); `bgr` is the
  // frame (may be empty when NeedsImage(frame) is false). Returns the tracker's rows (MOTChallenge,
  // 1-based boxes, degenerate boxes left out).
  std::vector<dataset::MotRow> Step(int frame, const std::vector<TruthBox>& truth, const cv::Mat& bgr);

  // Writes what options.export_detections / export_features ask for (boxes and features of every
  // frame so far); throws InputError when a file cannot be written.
  void WriteExports() const;

  const TrackingReport& Report() const { return report_; }

 private:
  struct Parts;
  // The frame's detections as the tracker takes them (features embedded and fused when it uses appearance).
  std::vector<Detection> TrackerDetections(FrameDetections& detections, const cv::Mat& bgr);
  // Keeps the boxes (and features) used, for WriteExports.
  void KeepForExport(int frame, const FrameDetections& detections);

  TrackingOptions options_;
  std::unique_ptr<Parts> parts_;
  TrackingReport report_;
};

// Tracks a MOTChallenge / TGRDB sequence folder (seqinfo.ini, img1/, gt/gt.txt and gt/gt_hs.txt, or
// det/det_wb.txt and det/det_hs.txt, or deep_sort feature files). Returns the tracker's rows
// (MOTChallenge, 1-based boxes; boxes the Kalman filter made degenerate are left out and counted);
// throws InputError naming a missing or bad file.
std::vector<dataset::MotRow> TrackSequence(const std::filesystem::path& sequence, const TrackingOptions& options,
                                           TrackingReport* report = nullptr);

}  // namespace tgrsim::tracker
