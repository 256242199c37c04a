#include "tracker/file_detections.h"

#include "common/input_error.h"
#include "dataset/feature_detections.h"
#include "dataset/mot_file.h"
#include "tracker/mot_boxes.h"

namespace tgrsim::tracker {
namespace fs = std::filesystem;

namespace {

Eigen::VectorXf ToEigen(const std::vector<float>& values) {
  return Eigen::Map<const Eigen::VectorXf>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace

void FeatureFilesConfig::ValidateOrThrow() const {
  if (features_wb.empty() || features_hs.empty()) {
    throw InputError("detections: features needs a wb and an hs file (features:WB,HS)");
  }
}

void FeatureFilesConfig::Visit(FieldVisitor& v) {
  std::string wb = features_wb.string();
  std::string hs = features_hs.string();
  v.Value("features_wb", wb);
  v.Value("features_hs", hs);
  features_wb = wb;
  features_hs = hs;
}

bool LoadedDetections::MayDetect(int frame_index) const {
  const auto k = static_cast<size_t>(frame_index);
  return k < frames_.size() && !frames_[k].wb.empty();
}

FrameDetections LoadedDetections::Detect(const DetectionInput& input) {
  const auto k = static_cast<size_t>(input.frame_index);
  if (k >= frames_.size()) return {};
  return std::move(frames_[k]);  // each frame is handed out once
}

void FileDetections::Load(const fs::path& sequence, int seq_length) {
  frames_.assign(static_cast<size_t>(seq_length) + 1, {});
  for (const dataset::MotRow& row :
       dataset::ReadMotFile(sequence / "det" / "det_wb.txt", dataset::MotFileKind::kDetection, seq_length)) {
    frames_[static_cast<size_t>(row.frame_index)].wb.push_back(FromMotRow(row));
    frames_[static_cast<size_t>(row.frame_index)].wb_confidence.push_back(row.confidence);
  }
  if (!fs::exists(sequence / "det" / "det_hs.txt")) return;
  for (const dataset::MotRow& row :
       dataset::ReadMotFile(sequence / "det" / "det_hs.txt", dataset::MotFileKind::kDetection, seq_length)) {
    frames_[static_cast<size_t>(row.frame_index)].hs.push_back(FromMotRow(row));
    frames_[static_cast<size_t>(row.frame_index)].hs_confidence.push_back(row.confidence);
  }
}

void FeatureFileDetections::Load(const fs::path& sequence, int seq_length) {
  frames_.assign(static_cast<size_t>(seq_length) + 1, {});
  const fs::path wb_path = config_.features_wb.is_absolute() ? config_.features_wb : sequence / config_.features_wb;
  const fs::path hs_path = config_.features_hs.is_absolute() ? config_.features_hs : sequence / config_.features_hs;
  const auto wb = dataset::ReadFeatureDetections(wb_path, seq_length);
  const auto hs = dataset::ReadFeatureDetections(hs_path, seq_length);
  if (!wb.empty() && !hs.empty() && wb.front().feature.size() != hs.front().feature.size()) {
    throw InputError(hs_path.string() + ": features of dimension " + std::to_string(hs.front().feature.size()) + ", " +
                     wb_path.string() + " has " + std::to_string(wb.front().feature.size()) +
                     " (the wb and hs parts are concatenated, so they need one dimension)");
  }
  for (const dataset::FeatureDetection& d : wb) {
    FrameDetections& f = frames_[static_cast<size_t>(d.row.frame_index)];
    f.wb.push_back(FromMotRow(d.row));
    f.wb_confidence.push_back(d.row.confidence);
    f.wb_feature.push_back(ToEigen(d.feature));
  }
  for (const dataset::FeatureDetection& d : hs) {
    FrameDetections& f = frames_[static_cast<size_t>(d.row.frame_index)];
    f.hs.push_back(FromMotRow(d.row));
    f.hs_confidence.push_back(d.row.confidence);
    f.hs_feature.push_back(ToEigen(d.feature));
  }
}

std::unique_ptr<DetectionSource> MakeDetectionSource(const FileDetectionsConfig&, const SequenceContext&) {
  return std::make_unique<FileDetections>();
}

std::unique_ptr<DetectionSource> MakeDetectionSource(const FeatureFilesConfig& config, const SequenceContext&) {
  return std::make_unique<FeatureFileDetections>(config);
}

}  // namespace tgrsim::tracker
