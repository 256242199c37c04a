#include "tracker/simulated_detector.h"

#include <algorithm>
#include <cmath>

#include "common/input_error.h"

namespace tgrsim::tracker {
namespace {

double Ramp(double x, double zero, double full) {
  if (full <= zero) return x >= full ? 1.0 : 0.0;
  return std::clamp((x - zero) / (full - zero), 0.0, 1.0);
}

Tlwh Clip(const Tlwh& box, int width, int height) {
  const double left = std::clamp(box.left, 0.0, static_cast<double>(width));
  const double top = std::clamp(box.top, 0.0, static_cast<double>(height));
  const double right = std::clamp(box.Right(), 0.0, static_cast<double>(width));
  const double bottom = std::clamp(box.Bottom(), 0.0, static_cast<double>(height));
  return {left, top, right - left, bottom - top};
}

}  // namespace

void SimulatedDetectorConfig::ValidateOrThrow() const {
  CheckUnitInterval({{"detector.recall", recall},
                     {"detector.visibility_zero", visibility_zero},
                     {"detector.visibility_full", visibility_full},
                     {"detector.hs_miss", hs_miss},
                     {"detector.confidence_mean", confidence_mean},
                     {"detector.confidence_floor", confidence_floor}});
  const std::pair<const char*, double> non_negative[] = {{"detector.height_zero_px", height_zero_px},
                                                         {"detector.height_full_px", height_full_px},
                                                         {"detector.width_zero_px", width_zero_px},
                                                         {"detector.width_full_px", width_full_px},
                                                         {"detector.jitter", jitter},
                                                         {"detector.false_positives", false_positives},
                                                         {"detector.confidence_std", confidence_std}};
  for (const auto& [name, value] : non_negative) {
    if (!(value >= 0.0) || !std::isfinite(value)) {
      throw InputError(std::string(name) + " must be >= 0, got " + ShortestText(value));
    }
  }
  if (visibility_full < visibility_zero) throw FieldError(visibility_full, "detector.visibility_full must be >= detector.visibility_zero");
  if (height_full_px < height_zero_px) throw FieldError(height_full_px, "detector.height_full_px must be >= detector.height_zero_px");
  if (width_full_px < width_zero_px) throw FieldError(width_full_px, "detector.width_full_px must be >= detector.width_zero_px");
}

void SimulatedDetectorConfig::Visit(FieldVisitor& v) {
  v.Value("seed", seed);
  v.Value("recall", recall);
  v.Value("visibility_zero", visibility_zero);
  v.Value("visibility_full", visibility_full);
  v.Value("height_zero_px", height_zero_px);
  v.Value("height_full_px", height_full_px);
  v.Value("width_zero_px", width_zero_px);
  v.Value("width_full_px", width_full_px);
  v.Value("jitter", jitter);
  v.Value("false_positives", false_positives);
  v.Value("hs_miss", hs_miss);
  v.Value("confidence_mean", confidence_mean);
  v.Value("confidence_floor", confidence_floor);
  v.Value("confidence_std", confidence_std);
}

void SimulatedDetectorConfig::ApplyPreset(const std::string& name) {
  const uint64_t kept_seed = seed;
  *this = name == "perfect" ? Perfect() : SimulatedDetectorConfig{};
  seed = kept_seed;
}

std::unique_ptr<DetectionSource> MakeDetectionSource(const SimulatedDetectorConfig& config, const SequenceContext& sequence) {
  return std::make_unique<SimulatedDetector>(config, sequence.image_width_px, sequence.image_height_px);
}

SimulatedDetectorConfig SimulatedDetectorConfig::Perfect() {
  SimulatedDetectorConfig c;
  c.recall = 1.0;
  c.visibility_zero = 0.0;
  c.visibility_full = 0.0;
  c.height_zero_px = 0.0;
  c.height_full_px = 0.0;
  c.width_zero_px = 0.0;
  c.width_full_px = 0.0;
  c.jitter = 0.0;
  c.false_positives = 0.0;
  c.hs_miss = 0.0;
  c.confidence_mean = 1.0;
  c.confidence_floor = 1.0;
  c.confidence_std = 0.0;
  return c;
}

SimulatedDetector::SimulatedDetector(const SimulatedDetectorConfig& config, int image_width_px, int image_height_px)
    : config_(config), width_px_(image_width_px), height_px_(image_height_px), rng_(config.seed) {
  config_.ValidateOrThrow();
}

double SimulatedDetector::Quality(double visibility, double height_px, double width_px) const {
  if (!(visibility > 0.0) || !(height_px > 0.0) || !(width_px > 0.0)) return 0.0;
  return Ramp(visibility, config_.visibility_zero, config_.visibility_full) *
         Ramp(height_px, config_.height_zero_px, config_.height_full_px) *
         Ramp(width_px, config_.width_zero_px, config_.width_full_px);
}

double SimulatedDetector::Confidence(double quality, double noise) const {
  const double floor = config_.confidence_floor;
  return std::clamp(config_.confidence_mean * (floor + (1.0 - floor) * quality) + noise, 0.0, 1.0);
}

Tlwh SimulatedDetector::Jitter(const Tlwh& box) {
  if (config_.jitter == 0.0) return box;
  std::normal_distribution<double> noise(0.0, config_.jitter);
  const double cx = box.left + 0.5 * box.width + noise(rng_) * box.width;
  const double cy = box.top + 0.5 * box.height + noise(rng_) * box.height;
  const double w = box.width * std::max(0.2, 1.0 + noise(rng_));
  const double h = box.height * std::max(0.2, 1.0 + noise(rng_));
  return Clip({cx - 0.5 * w, cy - 0.5 * h, w, h}, width_px_, height_px_);
}

FrameDetections SimulatedDetector::Detect(const std::vector<TruthBox>& truth) {
  FrameDetections out;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> confidence_noise(0.0, config_.confidence_std);
  for (const TruthBox& t : truth) {
    // the same draws for every person whatever is decided, so one change does not shift the rest
    const double u_wb = unit(rng_);
    const double u_hs = unit(rng_);
    const double c_wb = confidence_noise(rng_);
    const double c_hs = confidence_noise(rng_);
    const double wb_quality = Quality(t.visibility, t.wb.height, t.wb.width);
    if (u_wb >= config_.recall * wb_quality) continue;
    out.wb.push_back(Jitter(t.wb));
    out.wb_confidence.push_back(Confidence(wb_quality, c_wb));
    // a head-shoulder box is about a quarter of the body's height and as wide as it
    const double hs_quality = t.hs.width > 0.0 ? Quality(t.hs_visibility, 4.0 * t.hs.height, t.hs.width) : 0.0;
    if (u_hs >= (1.0 - config_.hs_miss) * config_.recall * hs_quality) continue;
    out.hs.push_back(Jitter(t.hs));
    out.hs_confidence.push_back(Confidence(hs_quality, c_hs));
  }
  std::poisson_distribution<int> false_count(config_.false_positives);
  const int n = config_.false_positives > 0.0 ? false_count(rng_) : 0;
  for (int k = 0; k < n; ++k) {
    const double h = 60.0 + 140.0 * unit(rng_);
    const double w = h * (0.3 + 0.15 * unit(rng_));
    const Tlwh box{unit(rng_) * (width_px_ - w), unit(rng_) * (height_px_ - h), w, h};
    out.wb.push_back(Clip(box, width_px_, height_px_));
    out.wb_confidence.push_back(0.5 + 0.45 * unit(rng_));
  }
  return out;
}

}  // namespace tgrsim::tracker
