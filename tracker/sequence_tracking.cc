#include "tracker/sequence_tracking.h"

#include <chrono>
#include <cstdio>
#include <map>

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

}  // namespace

std::vector<dataset::MotRow> TrackSequence(const fs::path& sequence, const TrackingOptions& options,
                                           TrackingReport* report) {
  const dataset::SeqInfo info = dataset::ReadSeqInfo(sequence / "seqinfo.ini");
  if (!info.image_width_px || !info.image_height_px) {
    throw InputError((sequence / "seqinfo.ini").string() + ": imWidth and imHeight are needed to track");
  }
  std::vector<std::vector<TruthBox>> truth(static_cast<size_t>(info.seq_length) + 1);
  std::vector<FrameDetections> from_files;
  if (options.source == DetectionSource::kSimulated) {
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
  } else {
    from_files.resize(static_cast<size_t>(info.seq_length) + 1);
    for (const dataset::MotRow& row :
         dataset::ReadMotFile(sequence / "det" / "det_wb.txt", dataset::MotFileKind::kDetection, info.seq_length)) {
      from_files[static_cast<size_t>(row.frame_index)].wb.push_back(FromMot(row));
      from_files[static_cast<size_t>(row.frame_index)].wb_confidence.push_back(row.confidence);
    }
    if (fs::exists(sequence / "det" / "det_hs.txt")) {
      for (const dataset::MotRow& row :
           dataset::ReadMotFile(sequence / "det" / "det_hs.txt", dataset::MotFileKind::kDetection, info.seq_length)) {
        from_files[static_cast<size_t>(row.frame_index)].hs.push_back(FromMot(row));
        from_files[static_cast<size_t>(row.frame_index)].hs_confidence.push_back(row.confidence);
      }
    }
  }
  std::vector<dataset::MotRow> export_wb;
  std::vector<dataset::MotRow> export_hs;
  auto export_row = [](int frame, const Tlwh& box, double confidence) {
    dataset::MotRow row;
    row.frame_index = frame;
    row.id = -1;
    row.x = box.left + 1.0;
    row.y = box.top + 1.0;
    row.width = box.width;
    row.height = box.height;
    row.confidence = confidence;
    return row;
  };
  SimulatedDetector detector(options.detector, *info.image_width_px, *info.image_height_px);
  DeepSortTracker tracker(options.tracker);
  ByteTrackConfig byte_config = options.byte_track_config;
  if (info.frame_rate) byte_config.frame_rate_hz = *info.frame_rate;
  ByteTracker byte_tracker(byte_config);
  const bool appearance = !options.byte_track && options.tracker.use_appearance;
  const BuiltinEmbedder embedder;
  std::vector<dataset::MotRow> out;
  TrackingReport figures;
  for (int frame = 1; frame <= info.seq_length; ++frame) {
    Clock::time_point start = Clock::now();
    const FrameDetections detections = options.source == DetectionSource::kSimulated
                                           ? detector.Detect(truth[static_cast<size_t>(frame)])
                                           : from_files[static_cast<size_t>(frame)];
    if (!options.export_detections.empty()) {
      for (size_t k = 0; k < detections.wb.size(); ++k) export_wb.push_back(export_row(frame, detections.wb[k], detections.wb_confidence[k]));
      for (size_t k = 0; k < detections.hs.size(); ++k) export_hs.push_back(export_row(frame, detections.hs[k], detections.hs_confidence[k]));
    }
    figures.detect_s += SecondsSince(start);
    start = Clock::now();
    cv::Mat image;
    if (appearance && !detections.wb.empty()) {
      char name[32];
      std::snprintf(name, sizeof(name), "%06d", frame);
      const fs::path path = sequence / info.image_dir / (name + info.image_ext);
      image = cv::imread(path.string(), cv::IMREAD_COLOR);
      if (image.empty()) {
        throw InputError(path.string() + ": no such image; appearance features need the frames (generate without --no-images)");
      }
    }
    std::vector<Detection> dets;
    if (appearance) {
      dets = MakeDetections(detections, image, embedder, options.parts, options.normalise_parts);
    } else {
      for (size_t k = 0; k < detections.wb.size(); ++k) dets.push_back({detections.wb[k], detections.wb_confidence[k], {}});
    }
    figures.embed_s += SecondsSince(start);
    start = Clock::now();
    for (const TrackBox& t : options.byte_track ? byte_tracker.Step(dets) : tracker.Step(dets)) {
      // a filter state can turn degenerate after a wild association; MOTChallenge files hold no
      // negative sizes, so such a box is not reported for the frame
      if (!(t.box.width > 0.0 && t.box.height > 0.0)) {
        ++figures.degenerate_boxes;
        continue;
      }
      dataset::MotRow row;
      row.frame_index = frame;
      row.id = t.id;
      row.x = t.box.left + 1.0;
      row.y = t.box.top + 1.0;
      row.width = t.box.width;
      row.height = t.box.height;
      row.confidence = 1.0;
      out.push_back(row);
    }
    figures.track_s += SecondsSince(start);
  }
  figures.frames = info.seq_length;
  if (!options.export_detections.empty()) {
    std::error_code error;
    fs::create_directories(options.export_detections, error);
    if (error) throw InputError(options.export_detections.string() + ": cannot create (" + error.message() + ")");
    WriteFileAtomically(options.export_detections / "det_wb.txt", dataset::FormatMotText(export_wb, dataset::MotFileKind::kDetection));
    WriteFileAtomically(options.export_detections / "det_hs.txt", dataset::FormatMotText(export_hs, dataset::MotFileKind::kDetection));
  }
  if (report != nullptr) *report = figures;
  return out;
}

}  // namespace tgrsim::tracker
