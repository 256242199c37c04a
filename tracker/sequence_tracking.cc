#include "tracker/sequence_tracking.h"

#include <cstdio>

#include <opencv2/imgcodecs.hpp>

#include "common/input_error.h"
#include "common/stopwatch.h"
#include "dataset/feature_detections.h"
#include "dataset/seqinfo.h"
#include "tracker/mot_boxes.h"

namespace tgrsim::tracker {
namespace fs = std::filesystem;

const NameTable<EmbedderKind>& NamesOf(EmbedderKind) {
  static const NameTable<EmbedderKind> kNames = {
      {EmbedderKind::kBuiltin, "builtin"}, {EmbedderKind::kOnnx, "onnx"}, {EmbedderKind::kLearned, "learned"}};
  return kNames;
}

void TrackingOptions::ValidateOrThrow() const {
  detector.config->ValidateOrThrow();
  if (embedder == EmbedderKind::kOnnx) onnx.ValidateOrThrow();
  if (embedder == EmbedderKind::kLearned) {
    learned_wb.ValidateOrThrow();
    learned_hs.ValidateOrThrow();
    if (learned_wb.output_dim != learned_hs.output_dim) {
      throw InputError("embedder: the wb and hs models must give as many values (" + std::to_string(learned_wb.output_dim) +
                       " and " + std::to_string(learned_hs.output_dim) + ")");
    }
  }
  tracker.config->ValidateOrThrow();
}

struct SequenceTracker::Parts {
  std::unique_ptr<DetectionSource> source;
  std::unique_ptr<Embedder> embedder;
  std::unique_ptr<Embedder> hs_embedder;  // kLearned: the head-shoulder model (else `embedder` does both)
  std::unique_ptr<Tracker> tracker;
  std::vector<dataset::FeatureDetection> used_wb;
  std::vector<dataset::FeatureDetection> used_hs;
};

SequenceTracker::SequenceTracker(const TrackingOptions& options, const SequenceContext& sequence)
    : options_(options), parts_(std::make_unique<Parts>()) {
  options_.ValidateOrThrow();
  parts_->source = options_.detector.config->Make(sequence);
  const bool wants_features = options_.UsesAppearance() || !options_.export_features.empty();
  if (wants_features && !options_.detector.config->GivesFeatures()) {
    if (options_.embedder == EmbedderKind::kOnnx) {
      parts_->embedder = std::make_unique<OnnxEmbedder>(options_.onnx);
    } else if (options_.embedder == EmbedderKind::kLearned) {
      parts_->embedder = std::make_unique<OnnxEmbedder>(options_.learned_wb);
      parts_->hs_embedder = std::make_unique<OnnxEmbedder>(options_.learned_hs);
    } else {
      parts_->embedder = std::make_unique<BuiltinEmbedder>();
    }
  }
  parts_->tracker = options_.tracker.config->Make(sequence);
}

SequenceTracker::~SequenceTracker() = default;

void SequenceTracker::LoadSequenceFiles(const fs::path& sequence, int seq_length) { parts_->source->Load(sequence, seq_length); }

bool SequenceTracker::NeedsTruth() const { return options_.detector.config->NeedsTruth(); }

bool SequenceTracker::NeedsImages() const {
  return options_.detector.config->NeedsImage() || options_.tracker.config->NeedsImage() || parts_->embedder != nullptr;
}

bool SequenceTracker::NeedsImage(int frame_index) const {
  // crops are needed only where there are boxes; a source that knows its boxes says where
  return options_.detector.config->NeedsImage() || options_.tracker.config->NeedsImage() ||
         (parts_->embedder != nullptr && parts_->source->MayDetect(frame_index));
}

std::vector<Detection> SequenceTracker::TrackerDetections(FrameDetections& detections, const cv::Mat& bgr) {
  // a frame may hold head-shoulder boxes without whole-body ones (a learned detector's)
  if (parts_->embedder != nullptr && (!detections.wb.empty() || !detections.hs.empty())) {
    const Embedder& hs_embedder = parts_->hs_embedder != nullptr ? *parts_->hs_embedder : *parts_->embedder;
    EmbedCrops(bgr, *parts_->embedder, hs_embedder, options_.parts, &detections);
  }
  if (options_.UsesAppearance()) {
    const bool has_features =
        detections.wb_feature.size() == detections.wb.size() && detections.hs_feature.size() == detections.hs.size();
    if (!has_features) throw std::logic_error("SequenceTracker: appearance without features");
    const double min_confidence = options_.tracker.config->AppearanceMinConfidence();
    return FuseDetections(KeepConfidentBoxes(detections, min_confidence, options_.boxes), options_.parts,
                          options_.normalise_parts, options_.boxes);
  }
  const bool track_wb = options_.boxes == TrackedBoxes::kWholeBody;
  const std::vector<Tlwh>& boxes = track_wb ? detections.wb : detections.hs;
  const std::vector<double>& confidences = track_wb ? detections.wb_confidence : detections.hs_confidence;
  std::vector<Detection> dets;
  for (size_t k = 0; k < boxes.size(); ++k) dets.push_back({boxes[k], confidences[k], {}});
  return dets;
}

void SequenceTracker::KeepForExport(int frame, const FrameDetections& detections) {
  // the features as the tracker fuses them: each part scaled to unit length when the options
  // normalise parts (FuseDetections), so that a tool that normalises the concatenated vector
  // (deep_sort's) measures the same cosine distances as tgrsim's trackers
  const bool normalise = options_.normalise_parts;
  auto keep = [frame, normalise](const std::vector<Tlwh>& boxes, const std::vector<double>& confidences,
                                 const std::vector<Eigen::VectorXf>& features, std::vector<dataset::FeatureDetection>* used) {
    for (size_t k = 0; k < boxes.size(); ++k) {
      dataset::FeatureDetection d{ToMotRow(frame, boxes[k], confidences[k]), {}};
      if (k < features.size()) {
        Eigen::VectorXf feature = features[k];
        if (normalise && feature.norm() > 0.0f) feature.normalize();
        d.feature.assign(feature.data(), feature.data() + feature.size());
      }
      used->push_back(std::move(d));
    }
  };
  keep(detections.wb, detections.wb_confidence, detections.wb_feature, &parts_->used_wb);
  keep(detections.hs, detections.hs_confidence, detections.hs_feature, &parts_->used_hs);
}

std::vector<dataset::MotRow> SequenceTracker::Step(int frame, const std::vector<TruthBox>& truth, const cv::Mat& bgr) {
  Stopwatch stopwatch;
  FrameDetections detections = parts_->source->Detect({frame, truth, bgr});
  report_.detect_s += stopwatch.Lap();
  const std::vector<Detection> dets = TrackerDetections(detections, bgr);
  report_.embed_s += stopwatch.Lap();
  if (!options_.export_detections.empty() || !options_.export_features.empty()) KeepForExport(frame, detections);
  stopwatch.Lap();
  std::vector<dataset::MotRow> out;
  for (const TrackBox& t : parts_->tracker->Step({frame, dets, bgr})) {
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
  report_.track_s += stopwatch.Lap();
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

namespace {

// The ground truth of every frame (index: 1-based frame) from gt/gt.txt and gt/gt_hs.txt.
std::vector<std::vector<TruthBox>> ReadTruth(const fs::path& sequence, int seq_length) {
  std::vector<std::vector<TruthBox>> truth(static_cast<size_t>(seq_length) + 1);
  const auto wb_rows = dataset::ReadMotFile(sequence / "gt" / "gt.txt", dataset::MotFileKind::kGroundTruth, seq_length);
  const auto hs_rows = dataset::ReadMotFile(sequence / "gt" / "gt_hs.txt", dataset::MotFileKind::kGroundTruth, seq_length);
  for (const dataset::MotRow& row : wb_rows) {
    truth[static_cast<size_t>(row.frame_index)].push_back({row.id, FromMotRow(row), {}, std::max(0.0, row.visibility), 0.0});
  }
  for (const dataset::MotRow& row : hs_rows) {
    for (TruthBox& t : truth[static_cast<size_t>(row.frame_index)]) {
      if (t.id == row.id) {
        t.hs = FromMotRow(row);
        t.hs_visibility = std::max(0.0, row.visibility);
      }
    }
  }
  return truth;
}

// The frame's image from the sequence folder; throws InputError naming it when it is missing.
cv::Mat ReadFrame(const fs::path& sequence, const dataset::SeqInfo& info, int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d", frame);
  const fs::path path = sequence / info.image_dir / (name + info.image_ext);
  cv::Mat image;
  if (fs::is_regular_file(path)) image = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (image.empty()) {
    throw InputError(
        path.string() +
        ": no such image (or not readable); appearance features and HOG need the frames (generate without --no-images, "
        "or give features with --detections features:WB,HS)");
  }
  return image;
}

}  // namespace

std::vector<dataset::MotRow> TrackSequence(const fs::path& sequence, const TrackingOptions& options, TrackingReport* report) {
  const dataset::SeqInfo info = dataset::ReadSeqInfo(sequence / "seqinfo.ini");
  if (!info.image_width_px || !info.image_height_px) {
    throw InputError((sequence / "seqinfo.ini").string() + ": imWidth and imHeight are needed to track");
  }
  SequenceTracker tracker(options, {*info.image_width_px, *info.image_height_px, info.frame_rate.value_or(0.0)});
  const std::vector<std::vector<TruthBox>> truth =
      tracker.NeedsTruth() ? ReadTruth(sequence, info.seq_length)
                           : std::vector<std::vector<TruthBox>>(static_cast<size_t>(info.seq_length) + 1);
  tracker.LoadSequenceFiles(sequence, info.seq_length);
  std::vector<dataset::MotRow> out;
  for (int frame = 1; frame <= info.seq_length; ++frame) {
    const cv::Mat image = tracker.NeedsImage(frame) ? ReadFrame(sequence, info, frame) : cv::Mat();
    std::vector<dataset::MotRow> rows = tracker.Step(frame, truth[static_cast<size_t>(frame)], image);
    out.insert(out.end(), rows.begin(), rows.end());
  }
  tracker.WriteExports();
  if (report != nullptr) *report = tracker.Report();
  return out;
}

}  // namespace tgrsim::tracker
