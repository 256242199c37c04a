#include "dataset_builder/reid_data.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <tuple>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "common/staged_folder.h"
#include "dataset_builder/reid_crop_names.h"
#include "harness/generate.h"
#include "harness/sequence_files.h"
#include "tracker/appearance.h"
#include "tracker/detection.h"
#include "tracker/detection_source.h"

namespace tgrsim::dataset_builder {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kParts[2] = {"wb", "hs"};
constexpr const char* kSplitFolders[3] = {"bounding_box_train", "query", "bounding_box_test"};
constexpr const char* kStagingFolder = ".tgrsim-staging";  // a sequence's crops until all are written
constexpr double kMatchIou = 0.5;

// Removes the crops of one sequence (its group's identities, its round's camera) from the layout:
// what a writer killed while moving them into place left without their manifest.
int RemoveCropsOf(const fs::path& out, const DatasetEntry& entry) {
  int removed = 0;
  std::error_code error;
  for (const char* part : kParts) {
    for (const char* folder : kSplitFolders) {
      for (const auto& file : fs::directory_iterator(out / part / folder, error)) {
        try {
          const ReidCropKey key = ParseReidCropName(file.path().filename().string());
          if (key.identity / 10 != entry.group || key.camera != entry.round + 1) continue;
        } catch (const InputError&) {
          continue;  // not a crop of ours
        }
        std::error_code ignored;
        if (fs::remove(file.path(), ignored)) ++removed;
      }
    }
  }
  return removed;
}

// One crop of one sequence, kept in memory until the sequence is done (queries are drawn per
// identity and part over the whole sequence).
struct CropRecord {
  int part{0};  // 0 wb, 1 hs
  int identity{0};
  int chunk{0};
  int frame{0};
  int box_index{0};
  std::vector<uchar> jpeg;
};

// The ground-truth person a detected box covers: the truth box of largest IoU >= kMatchIou.
int MatchTruth(const tracker::Tlwh& box, const std::vector<tracker::TruthBox>& truth, bool head_shoulder) {
  int best = -1;
  double best_iou = kMatchIou;
  for (size_t j = 0; j < truth.size(); ++j) {
    const tracker::Tlwh& t = head_shoulder ? truth[j].hs : truth[j].wb;
    if (!(t.width > 0.0)) continue;
    const double iou = tracker::Iou(box, t);
    if (iou >= best_iou) {
      best_iou = iou;
      best = static_cast<int>(j);
    }
  }
  return best;
}

uint64_t QuerySeed(uint64_t seed, int group, int round, int part, int identity) {
  std::seed_seq sequence{static_cast<uint32_t>(seed),  static_cast<uint32_t>(seed >> 32), static_cast<uint32_t>(group),
                         static_cast<uint32_t>(round), static_cast<uint32_t>(part),       static_cast<uint32_t>(identity)};
  std::mt19937_64 generator(sequence);
  return generator();
}

}  // namespace

void ReidDataConfig::ValidateOrThrow() const {
  if (every_frames < 1 || every_frames > 100000) {
    throw InputError("reid-data: --every must lie in 1..100000, got " + std::to_string(every_frames));
  }
  if (!(min_visibility >= 0.0 && min_visibility <= 1.0)) {
    throw InputError("reid-data: --min-visibility must lie in [0, 1], got " + ShortestText(min_visibility));
  }
  if (!(min_height_px >= 0.0 && min_height_px < 100000.0)) {
    throw InputError("reid-data: the minimum crop height must lie in [0, 100000), got " + ShortestText(min_height_px));
  }
  if (!(chunk_s > 0.0 && chunk_s < 100000.0))
    throw InputError("reid-data: chunk_s must be positive, got " + ShortestText(chunk_s));
  for (const int size : {wb_width_px, wb_height_px, hs_width_px, hs_height_px}) {
    if (size < 8 || size > 1024) throw InputError("reid-data: crop sizes must lie in 8..1024 px, got " + std::to_string(size));
  }
  if (queries_per_camera < 1 || queries_per_camera > 1000) {
    throw InputError("reid-data: queries_per_camera must lie in 1..1000, got " + std::to_string(queries_per_camera));
  }
  if (jpeg_quality < 1 || jpeg_quality > 100) {
    throw InputError("reid-data: jpeg_quality must lie in 1..100, got " + std::to_string(jpeg_quality));
  }
}

ReidDataReport WriteReidData(const std::vector<DatasetEntry>& plan, const DatasetConfig& dataset, const ReidDataConfig& config,
                             const fs::path& out, const std::function<void(const std::string&, int)>& progress) {
  config.ValidateOrThrow();
  dataset.ValidateOrThrow();
  const Clock::time_point start = Clock::now();
  ReidDataReport report;
  std::error_code error;
  for (const char* part : kParts) {
    for (const char* folder : kSplitFolders) {
      fs::create_directories(out / part / folder, error);
      if (error) throw InputError((out / part / folder).string() + ": cannot create the folder (" + error.message() + ")");
    }
  }
  fs::create_directories(out / "manifests", error);
  if (error) throw InputError((out / "manifests").string() + ": cannot create the folder (" + error.message() + ")");

  const std::vector<int> jpeg_params = {cv::IMWRITE_JPEG_QUALITY, config.jpeg_quality};
  for (size_t k = 0; k < plan.size(); ++k) {
    if (!InShard(dataset, k)) continue;
    const DatasetEntry& entry = plan[k];
    const harness::Scenario& scenario = entry.scenario;
    harness::SequenceGenerator generator(scenario, /*colour=*/true);
    if (scenario.tracking.detector.config->ReadsSequenceFiles()) {
      throw InputError(entry.name + ": detector.source " + scenario.tracking.detector.name +
                       " reads files; crops need a source that detects (sim, hog)");
    }
    const std::unique_ptr<tracker::DetectionSource> detector = scenario.tracking.detector.config->Make(
        {scenario.camera.width_px, scenario.camera.height_px, scenario.world.frame_rate_hz});
    std::vector<CropRecord> crops;
    cv::Mat bgr;
    cv::Mat resized;
    int calls = 0;
    while (generator.Next(calls++ % config.every_frames == 0)) {
      ++report.frames_simulated;
      const harness::FrameRecord& record = generator.frame();
      if (progress) progress(entry.name, record.frame);
      if ((record.frame - 1) % config.every_frames != 0) continue;
      ++report.frames_rendered;
      const std::vector<tracker::TruthBox> truth = harness::DetectorTruth(record, scenario.output.min_visibility);
      cv::cvtColor(generator.images().color_rgb, bgr, cv::COLOR_RGB2BGR);
      const tracker::FrameDetections detections = detector->Detect({record.frame, truth, bgr});
      const int chunk = 1 + static_cast<int>(std::floor(record.time_s / config.chunk_s));
      for (int part = 0; part < 2; ++part) {
        const bool hs = part == 1;
        const std::vector<tracker::Tlwh>& boxes = hs ? detections.hs : detections.wb;
        const cv::Size size =
            hs ? cv::Size(config.hs_width_px, config.hs_height_px) : cv::Size(config.wb_width_px, config.wb_height_px);
        const double min_height = hs ? 0.25 * config.min_height_px : config.min_height_px;
        for (size_t b = 0; b < boxes.size(); ++b) {
          const int j = MatchTruth(boxes[b], truth, hs);
          if (j < 0) continue;  // a false positive
          const tracker::TruthBox& t = truth[static_cast<size_t>(j)];
          if ((hs ? t.hs_visibility : t.visibility) < config.min_visibility || boxes[b].height < min_height) continue;
          const cv::Mat crop = tracker::Crop(bgr, boxes[b]);
          if (crop.empty()) continue;
          cv::resize(crop, resized, size, 0, 0, cv::INTER_LINEAR);
          CropRecord c;
          c.part = part;
          c.identity = ReidIdentity(entry.group, t.id);
          c.chunk = chunk;
          c.frame = record.frame;
          c.box_index = static_cast<int>(b);
          if (!cv::imencode(".jpg", resized, c.jpeg, jpeg_params)) throw InputError("reid-data: JPEG encoding failed");
          crops.push_back(std::move(c));
        }
      }
    }

    // test groups: per identity and part, the queries come from one chunk of this round
    std::vector<char> is_query(crops.size(), 0);
    if (entry.split == "test") {
      std::map<std::pair<int, int>, std::vector<size_t>> by_person;  // (part, identity) -> crops
      for (size_t c = 0; c < crops.size(); ++c) by_person[{crops[c].part, crops[c].identity}].push_back(c);
      for (const auto& [key, indices] : by_person) {
        std::vector<int> chunks;
        for (const size_t c : indices) chunks.push_back(crops[c].chunk);
        std::sort(chunks.begin(), chunks.end());
        chunks.erase(std::unique(chunks.begin(), chunks.end()), chunks.end());
        std::mt19937_64 generator_q(QuerySeed(dataset.seed, entry.group, entry.round, key.first, key.second));
        const int chosen = chunks[static_cast<size_t>(generator_q() % chunks.size())];
        std::vector<size_t> in_chunk;
        for (const size_t c : indices) {
          if (crops[c].chunk == chosen) in_chunk.push_back(c);
        }
        // evenly spread over the chunk
        const size_t n = std::min(in_chunk.size(), static_cast<size_t>(config.queries_per_camera));
        for (size_t q = 0; q < n; ++q) is_query[in_chunk[q * in_chunk.size() / n]] = 1;
      }
    }

    // The sequence's crops are written into a staging folder, then moved into place, its manifest
    // last: a sequence without a manifest is incomplete. What a killed writer left is cleaned here.
    const fs::path manifest_path = out / "manifests" / (entry.name + ".txt");
    const fs::path staging_target = out / kStagingFolder / entry.name;
    fs::remove(manifest_path, error);
    if (RemoveLeftoversOfDeadWriters(staging_target) > 0) RemoveCropsOf(out, entry);
    StagedFolder staging(staging_target);
    std::string manifest;
    std::vector<fs::path> relatives;
    for (size_t c = 0; c < crops.size(); ++c) {
      const CropRecord& crop = crops[c];
      const char* folder = entry.split == "train" ? "bounding_box_train" : is_query[c] ? "query" : "bounding_box_test";
      const fs::path relative =
          fs::path(kParts[crop.part]) / folder / ReidCropName(crop.identity, entry.round, crop.chunk, crop.frame, crop.box_index);
      if (relatives.empty() || relatives.back().parent_path() != relative.parent_path()) {
        fs::create_directories(staging.path() / relative.parent_path(), error);
      }
      WriteFileAtomically(staging.path() / relative,
                          std::string_view(reinterpret_cast<const char*>(crop.jpeg.data()), crop.jpeg.size()));
      relatives.push_back(relative);
      manifest += relative.string() + "\n";
      (entry.split == "train" ? report.train_crops : is_query[c] ? report.query_crops : report.gallery_crops) += 1;
    }
    WriteFileAtomically(staging.path() / "manifest.txt", manifest);
    for (const fs::path& relative : relatives) {
      fs::rename(staging.path() / relative, out / relative, error);
      if (error) throw InputError((out / relative).string() + ": cannot be written (" + error.message() + ")");
    }
    fs::rename(staging.path() / "manifest.txt", manifest_path, error);
    if (error) throw InputError(manifest_path.string() + ": cannot be written (" + error.message() + ")");
    ++report.sequences;
  }
  fs::remove(out / kStagingFolder, error);  // when no other shard is still writing
  report.total_s = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace tgrsim::dataset_builder
