#include "tracker/sequence_tracking.h"

#include <chrono>
#include <cstdio>
#include <optional>

#include <opencv2/imgcodecs.hpp>

#include "common/input_error.h"
#include "dataset/seqinfo.h"

namespace tgrsim::tracker {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// MOTChallenge boxes are 1-based; image pixels 0-based.
Tlwh FromMot(const dataset::MotRow& row) { return {row.x - 1.0, row.y - 1.0, row.width, row.height}; }


Eigen::VectorXf ToEigen(const std::vector<float>& values) {
  return Eigen::Map<const Eigen::VectorXf>(values.data(), static_cast<Eigen::Index>(values.size()));
}

}  // namespace

dataset::MotRow ToMotRow(int frame, const Tlwh& box, double confidence) {
  dataset::MotRow row;
  row.frame_index = frame;
  row.id = -1;
  row.x = box.left + 1.0;
  row.y = box.top + 1.0;
  row.width = box.width;
  row.height = box.height;
  row.confidence = confidence;
  return row;
}

void TrackingOptions::ValidateOrThrow() const {
  detector.ValidateOrThrow();
  hog.ValidateOrThrow();
  if (embedder == EmbedderKind::kOnnx) onnx.ValidateOrThrow();
  if (embedder == EmbedderKind::kLearned) {
    learned_wb.ValidateOrThrow();
    learned_hs.ValidateOrThrow();
    if (learned_wb.output_dim != learned_hs.output_dim) {
      throw InputError("embedder: the wb and hs models must give as many values (" + std::to_string(learned_wb.output_dim) +
                       " and " + std::to_string(learned_hs.output_dim) + ")");
    }
  }
  if (source == DetectionSource::kFeatures && (features_wb.empty() || features_hs.empty())) {
    throw InputError("detections: features needs a wb and an hs file (features:WB,HS)");
  }
  tracker.ValidateOrThrow();
  byte_track.ValidateOrThrow();
}

void TrackingOptions::SetTracker(TrackerType tracker_type) {
  type = tracker_type;
  switch (type) {
    case TrackerType::kTgrmpt: tracker = DeepSortConfig::Tgrmpt(); break;
    case TrackerType::kDeepSort: tracker = DeepSortConfig::DeepSort(); break;
    case TrackerType::kSort: tracker = DeepSortConfig::Sort(); break;
    case TrackerType::kByteTrack: break;
  }
}

struct SequenceTracker::Parts {
  std::optional<SimulatedDetector> simulated;
  std::optional<HogDetector> hog;
  std::unique_ptr<Embedder> embedder;
  std::unique_ptr<Embedder> hs_embedder;  // kLearned: the head-shoulder model (else `embedder` does both)
  std::optional<DeepSortTracker> deep_sort;
  std::optional<ByteTracker> byte_track;
  std::vector<dataset::FeatureDetection> used_wb;
  std::vector<dataset::FeatureDetection> used_hs;
};

SequenceTracker::SequenceTracker(const TrackingOptions& options, int image_width_px, int image_height_px,
                                 double frame_rate_hz)
    : options_(options), parts_(std::make_unique<Parts>()) {
  options_.ValidateOrThrow();
  if (options_.source == DetectionSource::kSimulated) parts_->simulated.emplace(options_.detector, image_width_px, image_height_px);
  if (options_.source == DetectionSource::kHog) parts_->hog.emplace(options_.hog);
  const bool wants_features = options_.UsesAppearance() || !options_.export_features.empty();
  if (wants_features && options_.source != DetectionSource::kFeatures) {
    if (options_.embedder == EmbedderKind::kOnnx) {
      parts_->embedder = std::make_unique<OnnxEmbedder>(options_.onnx);
    } else if (options_.embedder == EmbedderKind::kLearned) {
      parts_->embedder = std::make_unique<OnnxEmbedder>(options_.learned_wb);
      parts_->hs_embedder = std::make_unique<OnnxEmbedder>(options_.learned_hs);
    } else {
      parts_->embedder = std::make_unique<BuiltinEmbedder>();
    }
  }
  if (options_.type == TrackerType::kByteTrack) {
    ByteTrackConfig config = options_.byte_track;
    if (frame_rate_hz > 0.0) config.frame_rate_hz = frame_rate_hz;
    parts_->byte_track.emplace(config);
  } else {
    parts_->deep_sort.emplace(options_.tracker);
  }
}

SequenceTracker::~SequenceTracker() = default;

bool SequenceTracker::NeedsImage() const { return parts_->hog.has_value() || parts_->embedder != nullptr; }

std::vector<dataset::MotRow> SequenceTracker::Step(int frame, const std::vector<TruthBox>& truth, FrameDetections given,
                                                   const cv::Mat& bgr) {
  Clock::time_point start = Clock::now();
  FrameDetections detections;
  switch (options_.source) {
    case DetectionSource::kSimulated: detections = parts_->simulated->Detect(truth); break;
    case DetectionSource::kHog: detections = parts_->hog->Detect(bgr); break;
    case DetectionSource::kFiles:
    case DetectionSource::kFeatures: detections = std::move(given); break;
  }
  report_.detect_s += SecondsSince(start);
  start = Clock::now();
  if (parts_->embedder != nullptr && !detections.wb.empty()) {
    const Embedder& hs_embedder = parts_->hs_embedder != nullptr ? *parts_->hs_embedder : *parts_->embedder;
    EmbedCrops(bgr, *parts_->embedder, hs_embedder, options_.parts, &detections);
  }
  const bool has_features = !detections.wb.empty() && detections.wb_feature.size() == detections.wb.size();
  std::vector<Detection> dets;
  if (options_.UsesAppearance()) {
    if (!detections.wb.empty() && !has_features) throw std::logic_error("SequenceTracker: appearance without features");
    // low-confidence wb boxes leave before pairing, as in the authors' pipeline
    dets = FuseDetections(KeepConfidentWholeBodies(detections, options_.tracker.min_confidence), options_.parts,
                          options_.normalise_parts);
  } else {
    for (size_t k = 0; k < detections.wb.size(); ++k) dets.push_back({detections.wb[k], detections.wb_confidence[k], {}});
  }
  report_.embed_s += SecondsSince(start);
  if (!options_.export_detections.empty() || !options_.export_features.empty()) {
    for (size_t k = 0; k < detections.wb.size(); ++k) {
      dataset::FeatureDetection d{ToMotRow(frame, detections.wb[k], detections.wb_confidence[k]), {}};
      if (k < detections.wb_feature.size()) d.feature.assign(detections.wb_feature[k].data(), detections.wb_feature[k].data() + detections.wb_feature[k].size());
      parts_->used_wb.push_back(std::move(d));
    }
    for (size_t k = 0; k < detections.hs.size(); ++k) {
      dataset::FeatureDetection d{ToMotRow(frame, detections.hs[k], detections.hs_confidence[k]), {}};
      if (k < detections.hs_feature.size()) d.feature.assign(detections.hs_feature[k].data(), detections.hs_feature[k].data() + detections.hs_feature[k].size());
      parts_->used_hs.push_back(std::move(d));
    }
  }
  start = Clock::now();
  std::vector<dataset::MotRow> out;
  for (const TrackBox& t : parts_->byte_track ? parts_->byte_track->Step(dets) : parts_->deep_sort->Step(dets)) {
    // a filter state can turn degenerate after a wild association; MOTChallenge files hold no
    // negative sizes, so such a box is not reported for the frame
    if (!(t.box.width > 0.0 && t.box.height > 0.0)) {
      ++report_.degenerate_boxes;
      continue;
    }
    dataset::MotRow row = ToMotRow(frame, t.box, 1.0);
    row.id = t.id;
    out.push_back(row);
  }
  report_.track_s += SecondsSince(start);
  ++report_.frames;
  return out;
}

void SequenceTracker::WriteExports() const {
  auto make_folder = [](const fs::path& folder) {
    std::error_code error;
    fs::create_directories(folder, error);
    if (error) throw InputError(folder.string() + ": cannot create (" + error.message() + ")");
  };
  auto boxes_only = [](const std::vector<dataset::FeatureDetection>& used) {
    std::vector<dataset::MotRow> rows;
    for (const dataset::FeatureDetection& d : used) rows.push_back(d.row);
    return dataset::FormatMotText(rows, dataset::MotFileKind::kDetection);
  };
  if (!options_.export_detections.empty()) {
    make_folder(options_.export_detections);
    WriteFileAtomically(options_.export_detections / "det_wb.txt", boxes_only(parts_->used_wb));
    WriteFileAtomically(options_.export_detections / "det_hs.txt", boxes_only(parts_->used_hs));
  }
  if (!options_.export_features.empty()) {
    make_folder(options_.export_features);
    WriteFileAtomically(options_.export_features / "det_wb.npy", dataset::FormatFeatureNpy(parts_->used_wb));
    WriteFileAtomically(options_.export_features / "det_hs.npy", dataset::FormatFeatureNpy(parts_->used_hs));
  }
}

std::vector<dataset::MotRow> TrackSequence(const fs::path& sequence, const TrackingOptions& options,
                                           TrackingReport* report) {
  const dataset::SeqInfo info = dataset::ReadSeqInfo(sequence / "seqinfo.ini");
  if (!info.image_width_px || !info.image_height_px) {
    throw InputError((sequence / "seqinfo.ini").string() + ": imWidth and imHeight are needed to track");
  }
  const auto frames = static_cast<size_t>(info.seq_length) + 1;
  std::vector<std::vector<TruthBox>> truth(frames);
  std::vector<FrameDetections> given(frames);
  switch (options.source) {
    case DetectionSource::kSimulated: {
      const auto wb_rows = dataset::ReadMotFile(sequence / "gt" / "gt.txt", dataset::MotFileKind::kGroundTruth, info.seq_length);
      const auto hs_rows = dataset::ReadMotFile(sequence / "gt" / "gt_hs.txt", dataset::MotFileKind::kGroundTruth, info.seq_length);
      for (const dataset::MotRow& row : wb_rows) {
        truth[static_cast<size_t>(row.frame_index)].push_back({row.id, FromMot(row), {}, std::max(0.0, row.visibility), 0.0});
      }
      for (const dataset::MotRow& row : hs_rows) {
        for (TruthBox& t : truth[static_cast<size_t>(row.frame_index)]) {
          if (t.id == row.id) {
            t.hs = FromMot(row);
            t.hs_visibility = std::max(0.0, row.visibility);
          }
        }
      }
      break;
    }
    case DetectionSource::kFiles: {
      for (const dataset::MotRow& row :
           dataset::ReadMotFile(sequence / "det" / "det_wb.txt", dataset::MotFileKind::kDetection, info.seq_length)) {
        given[static_cast<size_t>(row.frame_index)].wb.push_back(FromMot(row));
        given[static_cast<size_t>(row.frame_index)].wb_confidence.push_back(row.confidence);
      }
      if (fs::exists(sequence / "det" / "det_hs.txt")) {
        for (const dataset::MotRow& row :
             dataset::ReadMotFile(sequence / "det" / "det_hs.txt", dataset::MotFileKind::kDetection, info.seq_length)) {
          given[static_cast<size_t>(row.frame_index)].hs.push_back(FromMot(row));
          given[static_cast<size_t>(row.frame_index)].hs_confidence.push_back(row.confidence);
        }
      }
      break;
    }
    case DetectionSource::kFeatures: {
      const fs::path wb_path = options.features_wb.is_absolute() ? options.features_wb : sequence / options.features_wb;
      const fs::path hs_path = options.features_hs.is_absolute() ? options.features_hs : sequence / options.features_hs;
      const auto wb = dataset::ReadFeatureDetections(wb_path, info.seq_length);
      const auto hs = dataset::ReadFeatureDetections(hs_path, info.seq_length);
      if (!wb.empty() && !hs.empty() && wb.front().feature.size() != hs.front().feature.size()) {
        throw InputError(hs_path.string() + ": features of dimension " + std::to_string(hs.front().feature.size()) + ", " +
                         wb_path.string() + " has " + std::to_string(wb.front().feature.size()) +
                         " (the wb and hs parts are concatenated, so they need one dimension)");
      }
      for (const dataset::FeatureDetection& d : wb) {
        FrameDetections& f = given[static_cast<size_t>(d.row.frame_index)];
        f.wb.push_back(FromMot(d.row));
        f.wb_confidence.push_back(d.row.confidence);
        f.wb_feature.push_back(ToEigen(d.feature));
      }
      for (const dataset::FeatureDetection& d : hs) {
        FrameDetections& f = given[static_cast<size_t>(d.row.frame_index)];
        f.hs.push_back(FromMot(d.row));
        f.hs_confidence.push_back(d.row.confidence);
        f.hs_feature.push_back(ToEigen(d.feature));
      }
      break;
    }
    case DetectionSource::kHog: break;
  }
  SequenceTracker tracker(options, *info.image_width_px, *info.image_height_px, info.frame_rate.value_or(0.0));
  std::vector<dataset::MotRow> out;
  for (int frame = 1; frame <= info.seq_length; ++frame) {
    const auto k = static_cast<size_t>(frame);
    cv::Mat image;
    // given detections need their frame only where there are boxes; the simulated detector may
    // add false positives to any frame
    const bool given_source = options.source == DetectionSource::kFiles || options.source == DetectionSource::kFeatures;
    if (tracker.NeedsImage() && (!given_source || !given[k].wb.empty())) {
      char name[32];
      std::snprintf(name, sizeof(name), "%06d", frame);
      const fs::path path = sequence / info.image_dir / (name + info.image_ext);
      if (fs::is_regular_file(path)) image = cv::imread(path.string(), cv::IMREAD_COLOR);
      if (image.empty()) {
        throw InputError(path.string() +
                         ": no such image (or not readable); appearance features and HOG need the frames (generate without --no-images, "
                         "or give features with --detections features:WB,HS)");
      }
    }
    std::vector<dataset::MotRow> rows = tracker.Step(frame, truth[k], std::move(given[k]), image);
    out.insert(out.end(), rows.begin(), rows.end());
  }
  tracker.WriteExports();
  if (report != nullptr) *report = tracker.Report();
  return out;
}

}  // namespace tgrsim::tracker
