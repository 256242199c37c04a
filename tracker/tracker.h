#pragma once

// The tracker interface: what every multi-person tracker of the harness implements, and the config
// type that names it in files and builds it. A new tracker is its own files (a config aggregate, a
// class derived from Tracker, a MakeTracker function) plus one line in tracker/registry.cc.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/field_visitor.h"
#include "tracker/detection.h"
#include "tracker/track_box.h"

namespace tgrsim::tracker {

// What trackers and detection sources learn about a sequence before its first frame.
struct SequenceContext {
  int image_width_px{0};
  int image_height_px{0};
  double frame_rate_hz{0.0};  // 0: not known
};

// One frame as a tracker sees it.
struct TrackerFrame {
  int frame_index{0};                        // 1-based
  const std::vector<Detection>& detections;  // whole-body boxes (with fused features when the tracker uses appearance)
  const cv::Mat& bgr;                        // the frame; empty unless the tracker's config NeedsImage()
};

// A multi-person tracker: detections in, tracks out, one frame after another.
class Tracker {
 public:
  virtual ~Tracker() = default;
  // Processes the next frame; returns the tracks it reports for that frame.
  virtual std::vector<TrackBox> Step(const TrackerFrame& frame) = 0;
};

// A tracker's settings as the harness handles them: its keys (the `tracker` section of a config),
// its checks, what it needs from the frame loop, and the tracker it builds.
class TrackerConfig {
 public:
  virtual ~TrackerConfig() = default;
  virtual std::unique_ptr<TrackerConfig> Clone() const = 0;
  // Visits the keys (section `tracker`, beside `type`).
  virtual void Visit(FieldVisitor& v) = 0;
  // Throws InputError naming a bad value.
  virtual void ValidateOrThrow() const = 0;
  // Whether detections need appearance features ([f_wb, f_hs] fused from the crops).
  virtual bool UsesAppearance() const = 0;
  // With appearance: whole-body boxes below this confidence leave before wb / hs pairing.
  virtual double AppearanceMinConfidence() const = 0;
  // Whether Step needs the frame's pixels (camera-motion compensation).
  virtual bool NeedsImage() const = 0;
  // Builds a tracker for one sequence.
  virtual std::unique_ptr<Tracker> Make(const SequenceContext& sequence) const = 0;
};

// The TrackerConfig of a config aggregate. Config has Visit(FieldVisitor&) and ValidateOrThrow(),
// and may have UsesAppearance(), AppearanceMinConfidence() and NeedsImage() (false, 0, false if
// not); a free function MakeTracker(const Config&, const SequenceContext&) builds its tracker.
template <class Config>
class TrackerConfigOf final : public TrackerConfig {
 public:
  explicit TrackerConfigOf(Config c) : config(std::move(c)) {}
  std::unique_ptr<TrackerConfig> Clone() const override { return std::make_unique<TrackerConfigOf>(*this); }
  void Visit(FieldVisitor& v) override { config.Visit(v); }
  void ValidateOrThrow() const override { config.ValidateOrThrow(); }
  bool UsesAppearance() const override {
    if constexpr (requires { config.UsesAppearance(); }) return config.UsesAppearance();
    return false;
  }
  double AppearanceMinConfidence() const override {
    if constexpr (requires { config.AppearanceMinConfidence(); }) return config.AppearanceMinConfidence();
    return 0.0;
  }
  bool NeedsImage() const override {
    if constexpr (requires { config.NeedsImage(); }) return config.NeedsImage();
    return false;
  }
  std::unique_ptr<Tracker> Make(const SequenceContext& sequence) const override { return MakeTracker(config, sequence); }

  Config config;
};

// Wraps a config aggregate as a TrackerConfig.
template <class Config>
std::unique_ptr<TrackerConfig> ConfigOf(Config config) {
  return std::make_unique<TrackerConfigOf<Config>>(std::move(config));
}

// The aggregate inside a TrackerConfig, or nullptr when it holds another kind.
template <class Config>
Config* ConfigAs(TrackerConfig& config) {
  auto* typed = dynamic_cast<TrackerConfigOf<Config>*>(&config);
  return typed != nullptr ? &typed->config : nullptr;
}

}  // namespace tgrsim::tracker
