#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tracker/detection_source.h"
#include "tracker/frame_detections.h"

namespace tgrsim::tracker {

// A seeded model of a detector applied to ground truth (documented defaults; Perfect() reproduces
// the ground truth). A person's quality q in [0, 1] is the product of three ramps (linear between
// their zero and full points): visibility (which counts occlusion and truncation by the image, so a
// sliver at the border has a low one), box height and box width. Recall is recall x q; the
// confidence of a detection is confidence_mean x (confidence_floor + (1 - confidence_floor) x q)
// plus noise, so partly hidden, cut-off and small people come with low scores, as a real
// detector's do. Boxes are the ground truth's (the part inside the field of view) with jitter
// proportional to their size; false positives; head-shoulder boxes missed on their own. The
// curves' sources are in docs/tracker.md.
struct SimulatedDetectorConfig {
  double recall{0.95};           // detection probability of a fully visible, large person
  double visibility_zero{0.15};  // below this visibility nothing is detected
  double visibility_full{0.65};  // from this visibility on, full quality (CityPersons' "reasonable" set)
  double height_zero_px{16.0};   // boxes lower than this are never detected
  double height_full_px{48.0};   // full quality from this height (about Caltech's 50 px "reasonable")
  double width_zero_px{4.0};     // boxes narrower than this are never detected
  double width_full_px{16.0};    // full quality from this width
  double jitter{0.04};           // std of centre and size noise, as a share of width / height
  double false_positives{0.05};  // mean false whole-body boxes per frame (Poisson)
  double hs_miss{0.05};          // extra probability of missing a detected person's hs box
  double confidence_mean{0.9};   // true detections of full quality: mean confidence
  double confidence_floor{0.6};  // share of confidence_mean left at quality 0
  double confidence_std{0.05};
  uint64_t seed{1};

  static constexpr bool kNeedsTruth = true;

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  // Visits the keys of section `detector`.
  void Visit(FieldVisitor& v);
  // "default" (these defaults) and "perfect" (Perfect()); a preset keeps the seed.
  std::vector<std::string> PresetNames() const { return {"default", "perfect"}; }
  void ApplyPreset(const std::string& name);
  // Every person with visibility > 0 found exactly, confidence 1, nothing false.
  static SimulatedDetectorConfig Perfect();
};

class SimulatedDetector final : public DetectionSource {
 public:
  // image size bounds the false positives and clips boxes
  SimulatedDetector(const SimulatedDetectorConfig& config, int image_width_px, int image_height_px);

  // Detects one frame's people (draws from the detector's own generator, frame after frame).
  FrameDetections Detect(const std::vector<TruthBox>& truth);
  FrameDetections Detect(const DetectionInput& input) override { return Detect(input.truth); }

 private:
  // The quality q of a box: visibility, height and width ramps multiplied.
  double Quality(double visibility, double height_px, double width_px) const;
  double Confidence(double quality, double noise) const;
  Tlwh Jitter(const Tlwh& box);

  SimulatedDetectorConfig config_;
  int width_px_{0};
  int height_px_{0};
  std::mt19937_64 rng_;
};

// Builds the simulated detector for a sequence (its image size bounds false positives).
std::unique_ptr<DetectionSource> MakeDetectionSource(const SimulatedDetectorConfig& config, const SequenceContext& sequence);

}  // namespace tgrsim::tracker
