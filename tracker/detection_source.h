#pragma once

// The detection-source interface: where a frame's whole-body and head-shoulder boxes come from
// (a detector model on the ground truth, files, a detector on the pixels). A new source is its own
// files (a config aggregate, a class derived from DetectionSource, a MakeDetectionSource function)
// plus one line in tracker/registry.cc.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "common/field_visitor.h"
#include "tracker/frame_detections.h"
#include "tracker/tracker.h"

namespace tgrsim::tracker {

// One frame as a detection source sees it.
struct DetectionInput {
  int frame_index{0};                  // 1-based
  const std::vector<TruthBox>& truth;  // the frame's ground truth (empty unless the source NeedsTruth())
  const cv::Mat& bgr;                  // the frame (empty unless the source NeedsImage())
};

// Gives the detections of one frame after another.
class DetectionSource {
 public:
  virtual ~DetectionSource() = default;
  // Reads what the source takes from a sequence folder (detection or feature files) before the
  // first frame; throws InputError naming a bad file. Sources that read nothing do nothing.
  virtual void Load(const std::filesystem::path& /*sequence*/, int /*seq_length*/) {}
  // Whether this frame can have detections (a file source knows; others always may).
  virtual bool MayDetect(int /*frame_index*/) const { return true; }
  // The detections of the next frame.
  virtual FrameDetections Detect(const DetectionInput& input) = 0;
};

// A detection source's settings: its keys (the `detector` section, beside `source`), its checks,
// what it needs, and the source it builds.
class DetectionSourceConfig {
 public:
  virtual ~DetectionSourceConfig() = default;
  virtual std::unique_ptr<DetectionSourceConfig> Clone() const = 0;
  // Visits the keys (section `detector`, beside `source`).
  virtual void Visit(FieldVisitor& v) = 0;
  // Throws InputError naming a bad value.
  virtual void ValidateOrThrow() const = 0;
  // Whether Detect needs each frame's ground truth / pixels.
  virtual bool NeedsTruth() const = 0;
  virtual bool NeedsImage() const = 0;
  // Whether the detections come with appearance features (then no embedder runs).
  virtual bool GivesFeatures() const = 0;
  // Whether the source reads files of a sequence folder (so it cannot run on a generated tour).
  virtual bool ReadsSequenceFiles() const = 0;
  // Named presets of the keys (`--detector NAME`), and setting one.
  virtual std::vector<std::string> PresetNames() const = 0;
  virtual void ApplyPreset(const std::string& name) = 0;
  // Builds a source for one sequence.
  virtual std::unique_ptr<DetectionSource> Make(const SequenceContext& sequence) const = 0;
};

// The DetectionSourceConfig of a config aggregate. Config has Visit(FieldVisitor&) and
// ValidateOrThrow(); it may have `static constexpr bool` members kNeedsTruth, kNeedsImage,
// kGivesFeatures, kReadsSequenceFiles (false if not), and PresetNames() / ApplyPreset(name); a free
// function MakeDetectionSource(const Config&, const SequenceContext&) builds its source.
template <class Config>
class DetectionSourceConfigOf final : public DetectionSourceConfig {
 public:
  explicit DetectionSourceConfigOf(Config c) : config(std::move(c)) {}
  std::unique_ptr<DetectionSourceConfig> Clone() const override { return std::make_unique<DetectionSourceConfigOf>(*this); }
  void Visit(FieldVisitor& v) override { config.Visit(v); }
  void ValidateOrThrow() const override { config.ValidateOrThrow(); }
  bool NeedsTruth() const override {
    if constexpr (requires { Config::kNeedsTruth; }) return Config::kNeedsTruth;
    return false;
  }
  bool NeedsImage() const override {
    if constexpr (requires { Config::kNeedsImage; }) return Config::kNeedsImage;
    return false;
  }
  bool GivesFeatures() const override {
    if constexpr (requires { Config::kGivesFeatures; }) return Config::kGivesFeatures;
    return false;
  }
  bool ReadsSequenceFiles() const override {
    if constexpr (requires { Config::kReadsSequenceFiles; }) return Config::kReadsSequenceFiles;
    return false;
  }
  std::vector<std::string> PresetNames() const override {
    if constexpr (requires { config.PresetNames(); }) return config.PresetNames();
    return {};
  }
  void ApplyPreset(const std::string& name) override {
    if constexpr (requires { config.ApplyPreset(name); }) config.ApplyPreset(name);
  }
  std::unique_ptr<DetectionSource> Make(const SequenceContext& sequence) const override {
    return MakeDetectionSource(config, sequence);
  }

  Config config;
};

// Wraps a config aggregate as a DetectionSourceConfig.
template <class Config>
std::unique_ptr<DetectionSourceConfig> SourceConfigOf(Config config) {
  return std::make_unique<DetectionSourceConfigOf<Config>>(std::move(config));
}

// The aggregate inside a DetectionSourceConfig, or nullptr when it holds another kind.
template <class Config>
Config* ConfigAs(DetectionSourceConfig& config) {
  auto* typed = dynamic_cast<DetectionSourceConfigOf<Config>*>(&config);
  return typed != nullptr ? &typed->config : nullptr;
}

}  // namespace tgrsim::tracker
