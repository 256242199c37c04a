#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "tracker/detection.h"

namespace tgrsim::tracker {

// The ground truth of one person in one frame, as a detector model sees it.
struct TruthBox {
  int id{0};
  Tlwh wb;                 // whole-body box (the sequence's amodal box)
  Tlwh hs;                 // head-shoulder box (width 0 when there is none)
  double visibility{1.0};  // whole body
  double hs_visibility{1.0};
};

// A detector's output for one frame: whole-body and head-shoulder boxes with confidences, as the
// authors' two YOLOv5 detectors give them, and (once embedded, or read from deep_sort feature
// files) one appearance feature per box.
struct FrameDetections {
  std::vector<Tlwh> wb;
  std::vector<double> wb_confidence;
  std::vector<Tlwh> hs;
  std::vector<double> hs_confidence;
  std::vector<Eigen::VectorXf> wb_feature;  // empty, or one per wb box
  std::vector<Eigen::VectorXf> hs_feature;  // empty, or one per hs box
};

// A seeded model of a detector applied to ground truth (documented defaults; Perfect() reproduces
// the ground truth): recall falls with visibility and box height, box jitter proportional to the
// box size, false positives, head-shoulder boxes missed on their own, confidence scores.
struct SimulatedDetectorConfig {
  double recall{0.95};             // detection probability of a fully visible, large person
  double visibility_zero{0.15};    // below this visibility nothing is detected
  double visibility_full{0.6};     // from this visibility on, full recall (linear in between)
  double height_zero_px{16.0};     // boxes lower than this are never detected
  double height_full_px{48.0};     // full recall from this height
  double jitter{0.04};             // std of centre and size noise, as a share of width / height
  double false_positives{0.05};    // mean false whole-body boxes per frame (Poisson)
  double hs_miss{0.05};            // extra probability of missing a detected person's hs box
  double confidence_mean{0.9};     // true detections: mean confidence (falls with visibility)
  double confidence_std{0.05};
  uint64_t seed{1};

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  // Every person with visibility > 0 found exactly, confidence 1, nothing false.
  static SimulatedDetectorConfig Perfect();
};

class SimulatedDetector {
 public:
  // image size bounds the false positives and clips boxes
  SimulatedDetector(const SimulatedDetectorConfig& config, int image_width_px, int image_height_px);

  // Detects one frame's people (draws from the detector's own generator, frame after frame).
  FrameDetections Detect(const std::vector<TruthBox>& truth);

 private:
  double Recall(double visibility, double height_px) const;
  Tlwh Jitter(const Tlwh& box);

  SimulatedDetectorConfig config_;
  int width_px_{0};
  int height_px_{0};
  std::mt19937_64 rng_;
};

}  // namespace tgrsim::tracker
