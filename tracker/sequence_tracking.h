#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "dataset/mot_file.h"
#include "tracker/appearance.h"
#include "tracker/byte_tracker.h"
#include "tracker/deep_sort_tracker.h"
#include "tracker/simulated_detector.h"

namespace tgrsim::tracker {

// Where the detections come from.
enum class DetectionSource {
  kSimulated,  // SimulatedDetector on gt/gt.txt and gt/gt_hs.txt
  kFiles,      // det/det_wb.txt and det/det_hs.txt (MOTChallenge detections, as the authors' YOLOv5 write them)
};

// How a sequence folder is tracked.
struct TrackingOptions {
  DetectionSource source{DetectionSource::kSimulated};
  std::filesystem::path export_detections;  // non-empty: write the detections used (det_wb.txt, det_hs.txt) here
  DeepSortConfig tracker{DeepSortConfig::Tgrmpt()};
  bool byte_track{false};   // ByteTrack instead of the DeepSORT family (no appearance)
  ByteTrackConfig byte_track_config;
  FeatureParts parts{FeatureParts::kBoth};
  bool normalise_parts{true};
  SimulatedDetectorConfig detector;  // detections simulated from gt/gt.txt and gt/gt_hs.txt
};

// Figures of one run.
struct TrackingReport {
  int frames{0};
  double detect_s{0.0};
  double embed_s{0.0};
  double track_s{0.0};
  int degenerate_boxes{0};  // track boxes with width or height <= 0, left out of the output
};

// Tracks a MOTChallenge / TGRDB sequence folder (seqinfo.ini, img1/, gt/gt.txt and gt/gt_hs.txt or
// det/det_wb.txt and det/det_hs.txt): detections simulated from the ground truth or read from
// files, appearance from the frames, one tracker. Returns the
// tracker's rows (MOTChallenge, 1-based boxes; boxes the Kalman filter made degenerate are left
// out and counted); throws InputError naming a missing or bad file.
std::vector<dataset::MotRow> TrackSequence(const std::filesystem::path& sequence, const TrackingOptions& options,
                                           TrackingReport* report = nullptr);

}  // namespace tgrsim::tracker
