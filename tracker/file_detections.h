#pragma once

// Detection sources that read a sequence folder's files: MOTChallenge detection files (the
// authors' YOLOv5 output layout) and deep_sort feature files (boxes with their features).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "tracker/detection_source.h"
#include "tracker/frame_detections.h"

namespace tgrsim::tracker {

// det/det_wb.txt and (when present) det/det_hs.txt of the sequence folder.
struct FileDetectionsConfig {
  static constexpr bool kReadsSequenceFiles = true;
  void ValidateOrThrow() const {}
  void Visit(FieldVisitor&) {}
};

// deep_sort files with features, whole-body and head-shoulder (.npy or text; relative paths are
// inside the sequence folder).
struct FeatureFilesConfig {
  std::filesystem::path features_wb{"det/det_wb.npy"};
  std::filesystem::path features_hs{"det/det_hs.npy"};

  static constexpr bool kReadsSequenceFiles = true;
  static constexpr bool kGivesFeatures = true;
  // Throws InputError when a file is not named.
  void ValidateOrThrow() const;
  // Visits the keys of section `detector`.
  void Visit(FieldVisitor& v);
};

// Frames of detections read before the first frame, handed out one frame after another.
class LoadedDetections : public DetectionSource {
 public:
  bool MayDetect(int frame_index) const override;
  FrameDetections Detect(const DetectionInput& input) override;

 protected:
  std::vector<FrameDetections> frames_;  // index: 1-based frame
};

// Reads det/det_wb.txt and det/det_hs.txt.
class FileDetections final : public LoadedDetections {
 public:
  void Load(const std::filesystem::path& sequence, int seq_length) override;
};

// Reads two deep_sort feature files.
class FeatureFileDetections final : public LoadedDetections {
 public:
  explicit FeatureFileDetections(FeatureFilesConfig config) : config_(std::move(config)) {}
  void Load(const std::filesystem::path& sequence, int seq_length) override;

 private:
  FeatureFilesConfig config_;
};

// The registry's factories.
std::unique_ptr<DetectionSource> MakeDetectionSource(const FileDetectionsConfig& config, const SequenceContext& sequence);
std::unique_ptr<DetectionSource> MakeDetectionSource(const FeatureFilesConfig& config, const SequenceContext& sequence);

}  // namespace tgrsim::tracker
