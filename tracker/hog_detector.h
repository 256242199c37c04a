#pragma once

#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>

#include "tracker/detection_source.h"
#include "tracker/frame_detections.h"

namespace tgrsim::tracker {

// OpenCV's HOG people detector (Dalal-Triggs, the default 64 x 128 SVM) as a rough pixel-based
// baseline: whole-body boxes only (no head-shoulder boxes, so TGRMPT falls back to [f_wb, 0]).
struct HogDetectorConfig {
  double upscale{1.0};        // the frame is scaled by this first (small people need > 1)
  double hit_threshold{0.0};  // SVM margin a window needs
  double scale_step{1.05};    // image pyramid step
  int window_stride_px{8};
  int group_threshold{2};     // detectMultiScale's grouping of overlapping windows
  double shrink_width{0.15};  // the window holds margin around the person: each side shrunk by this share
  double shrink_height{0.05};

  static constexpr bool kNeedsImage = true;

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  // Visits the keys of section `detector` (subsection `hog`).
  void Visit(FieldVisitor& v);
};

class HogDetector final : public DetectionSource {
 public:
  explicit HogDetector(const HogDetectorConfig& config);

  // Whole-body boxes of one frame; confidence = 1 / (1 + exp(-2 w)) of the SVM weight w (so a
  // margin of 0.7 gives 0.8, TGRMPT's confidence threshold).
  FrameDetections Detect(const cv::Mat& bgr) const;
  FrameDetections Detect(const DetectionInput& input) override { return Detect(input.bgr); }

 private:
  HogDetectorConfig config_;
  cv::HOGDescriptor hog_;
};

// Builds the HOG detector (the registry's factory).
std::unique_ptr<DetectionSource> MakeDetectionSource(const HogDetectorConfig& config, const SequenceContext& sequence);

}  // namespace tgrsim::tracker
