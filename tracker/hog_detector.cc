#include "tracker/hog_detector.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/input_error.h"

namespace tgrsim::tracker {

void HogDetectorConfig::ValidateOrThrow() const {
  if (!(upscale >= 0.25 && upscale <= 4.0))
    throw FieldError(upscale, "detector.hog.upscale must lie in [0.25, 4], got " + ShortestText(upscale));
  if (!std::isfinite(hit_threshold)) throw FieldError(hit_threshold, "detector.hog.hit_threshold must be finite");
  if (!(scale_step > 1.0 && scale_step <= 2.0)) {
    throw FieldError(scale_step, "detector.hog.scale_step must lie in (1, 2], got " + ShortestText(scale_step));
  }
  if (window_stride_px < 1 || window_stride_px > 64 || window_stride_px % 8 != 0) {
    throw FieldError(window_stride_px, "detector.hog.window_stride_px must be a multiple of 8 (the cell size) in 8..64, got " +
                     std::to_string(window_stride_px));
  }
  if (group_threshold < 0) throw FieldError(group_threshold, "detector.hog.group_threshold must be >= 0, got " + std::to_string(group_threshold));
  if (!(shrink_width >= 0.0 && shrink_width < 0.5) || !(shrink_height >= 0.0 && shrink_height < 0.5)) {
    throw FieldError(shrink_width, "detector.hog.shrink_width and detector.hog.shrink_height must lie in [0, 0.5)");
  }
}

void HogDetectorConfig::Visit(FieldVisitor& v) {
  v.Section("hog", [&] {
    v.Value("upscale", upscale);
    v.Value("hit_threshold", hit_threshold);
    v.Value("scale_step", scale_step);
    v.Value("window_stride_px", window_stride_px);
    v.Value("group_threshold", group_threshold);
    v.Value("shrink_width", shrink_width);
    v.Value("shrink_height", shrink_height);
  });
}

std::unique_ptr<DetectionSource> MakeDetectionSource(const HogDetectorConfig& config, const SequenceContext&) {
  return std::make_unique<HogDetector>(config);
}

HogDetector::HogDetector(const HogDetectorConfig& config) : config_(config) {
  config_.ValidateOrThrow();
  hog_.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
}

FrameDetections HogDetector::Detect(const cv::Mat& bgr) const {
  cv::Mat image = bgr;
  if (config_.upscale != 1.0) cv::resize(bgr, image, cv::Size(), config_.upscale, config_.upscale, cv::INTER_LINEAR);
  std::vector<cv::Rect> found;
  std::vector<double> weights;
  const cv::Size stride(config_.window_stride_px, config_.window_stride_px);
  hog_.detectMultiScale(image, found, weights, config_.hit_threshold, stride, cv::Size(0, 0), config_.scale_step,
                        config_.group_threshold);
  FrameDetections out;
  for (size_t k = 0; k < found.size(); ++k) {
    const double scale = 1.0 / config_.upscale;
    const cv::Rect& r = found[k];
    Tlwh box{r.x * scale, r.y * scale, r.width * scale, r.height * scale};
    box.left += config_.shrink_width * box.width;
    box.top += config_.shrink_height * box.height;
    box.width *= 1.0 - 2.0 * config_.shrink_width;
    box.height *= 1.0 - 2.0 * config_.shrink_height;
    out.wb.push_back(box);
    const double weight = k < weights.size() ? weights[k] : 0.0;
    out.wb_confidence.push_back(1.0 / (1.0 + std::exp(-2.0 * weight)));
  }
  return out;
}

}  // namespace tgrsim::tracker
