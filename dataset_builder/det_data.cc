#include "dataset_builder/det_data.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "common/staged_folder.h"
#include "harness/generate.h"

namespace tgrsim::dataset_builder {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr long kFramesPerSequence = 100000;  // image ids: (plan index + 1) * this + frame (an hour at 25 fps fits)

// value rounded to 1 / per_unit (dividing, so the result is the double nearest the decimal and
// the json shows its short form)
double Round(double value, double per_unit) { return std::round(value * per_unit) / per_unit; }

// COCO's [x, y, w, h] of a pixel-edge box, to 0.01 px; [] when the box is empty.
json CocoBox(const sim::PixelBox& box) {
  if (box.Empty()) return json::array();
  return json::array(
      {Round(box.left_px, 100.0), Round(box.top_px, 100.0), Round(box.Width(), 100.0), Round(box.Height(), 100.0)});
}

json Categories() {
  return json::array({{{"id", kCocoWholeBody}, {"name", "whole_body"}, {"supercategory", "person"}},
                      {{"id", kCocoHeadShoulder}, {"name", "head_shoulder"}, {"supercategory", "person"}}});
}

std::string FrameFileName(int frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.jpg", frame);
  return name;
}

// The annotations of one frame: a wb and an hs record per person in view with a non-empty amodal box.
void AddAnnotations(const harness::FrameRecord& record, long image_id, json& annotations) {
  long index = 0;
  for (const sim::PersonTruth& person : record.people) {
    if (!person.in_view) continue;
    for (const int category : {kCocoWholeBody, kCocoHeadShoulder}) {
      const bool hs = category == kCocoHeadShoulder;
      const sim::PixelBox& amodal = hs ? person.hs_amodal : person.wb_amodal;
      if (amodal.Empty()) continue;
      const json bbox = CocoBox(amodal);
      json a;
      a["id"] = image_id * 100 + index++;
      a["image_id"] = image_id;
      a["category_id"] = category;
      a["bbox"] = bbox;
      a["area"] = Round(bbox[2].get<double>() * bbox[3].get<double>(), 10000.0);
      a["iscrowd"] = 0;
      a["track_id"] = person.id;
      a["visibility"] = Round(hs ? person.hs_visibility : person.visibility, 10000.0);
      a["truncation"] = Round(1.0 - person.in_field, 10000.0);
      a["tight_bbox"] = CocoBox(hs ? person.hs_tight : person.wb_tight);
      a["pixels"] = hs ? person.hs_pixels : person.wb_pixels;
      annotations.push_back(std::move(a));
    }
  }
  if (index >= 100) throw InputError("det-data: more than 49 people in view in one frame; annotation ids would collide");
}

json CocoFile(const json& info, json images, json annotations) {
  json file;
  file["info"] = info;
  file["images"] = std::move(images);
  file["annotations"] = std::move(annotations);
  file["categories"] = Categories();
  return file;
}

// Writes annotations/train.json and test.json from the sequences' files when every sequence of the
// plan has one; returns whether it did.
bool WriteMergedFiles(const std::vector<DatasetEntry>& plan, const json& info, const fs::path& annotations_dir) {
  for (const DatasetEntry& entry : plan) {
    if (!fs::exists(annotations_dir / "sequences" / (entry.name + ".json"))) return false;
  }
  json images[2] = {json::array(), json::array()};  // train, test
  json annotations[2] = {json::array(), json::array()};
  for (const DatasetEntry& entry : plan) {
    const fs::path path = annotations_dir / "sequences" / (entry.name + ".json");
    json sequence;
    try {
      sequence = json::parse(ReadTextFile(path));
      const int split = entry.split == "test" ? 1 : 0;
      for (json& image : sequence.at("images")) images[split].push_back(std::move(image));
      for (json& annotation : sequence.at("annotations")) annotations[split].push_back(std::move(annotation));
    } catch (const json::exception& e) {
      throw InputError(path.string() + ": not a det-data COCO file (" + e.what() + ")");
    }
  }
  WriteFileAtomically(annotations_dir / "train.json",
                      CocoFile(info, std::move(images[0]), std::move(annotations[0])).dump() + "\n");
  WriteFileAtomically(annotations_dir / "test.json",
                      CocoFile(info, std::move(images[1]), std::move(annotations[1])).dump() + "\n");
  return true;
}

}  // namespace

void DetDataConfig::ValidateOrThrow() const {
  if (every_frames < 1 || every_frames > 100000) {
    throw InputError("det-data: --every must lie in 1..100000, got " + std::to_string(every_frames));
  }
  if (jpeg_quality < 1 || jpeg_quality > 100) {
    throw InputError("det-data: jpeg_quality must lie in 1..100, got " + std::to_string(jpeg_quality));
  }
}

long CocoImageId(size_t plan_index, int frame) { return static_cast<long>(plan_index + 1) * kFramesPerSequence + frame; }

DetDataReport WriteDetData(const std::vector<DatasetEntry>& plan, const DatasetConfig& dataset, const DetDataConfig& config,
                           const fs::path& out, const std::function<void(const std::string&, int)>& progress) {
  config.ValidateOrThrow();
  dataset.ValidateOrThrow();
  const Clock::time_point start = Clock::now();
  DetDataReport report;
  const fs::path annotations_dir = out / "annotations";
  const fs::path sequences_dir = annotations_dir / "sequences";
  std::error_code error;
  for (const fs::path& folder : {out / "images", sequences_dir}) {
    fs::create_directories(folder, error);
    if (error) throw InputError(folder.string() + ": cannot create the folder (" + error.message() + ")");
  }
  const json info = {{"description", "tgrsim det-data: fisheye frames of a simulated tour-guide robot"},
                     {"groups", dataset.groups},
                     {"seed", dataset.seed},
                     {"every_frames", config.every_frames},
                     {"base_scenario", plan.empty() ? std::string() : plan.front().scenario.name}};
  const std::vector<int> jpeg_params = {cv::IMWRITE_JPEG_QUALITY, config.jpeg_quality};

  for (size_t k = 0; k < plan.size(); ++k) {
    if (!InShard(dataset, k)) continue;
    const DatasetEntry& entry = plan[k];
    const harness::Scenario& scenario = entry.scenario;
    // incomplete until its json is back; the merged files are stale until every sequence is
    const fs::path sequence_json = sequences_dir / (entry.name + ".json");
    fs::remove(sequence_json, error);
    fs::remove(annotations_dir / "train.json", error);
    fs::remove(annotations_dir / "test.json", error);

    harness::SequenceGenerator generator(scenario, /*colour=*/true);
    StagedFolder staging(out / "images" / entry.name);
    json images = json::array();
    json annotations = json::array();
    cv::Mat bgr;
    std::vector<uchar> jpeg;
    int calls = 0;
    while (generator.Next(calls++ % config.every_frames == 0)) {
      ++report.frames_simulated;
      const harness::FrameRecord& record = generator.frame();
      if (progress) progress(entry.name, record.frame);
      if ((record.frame - 1) % config.every_frames != 0) continue;
      ++report.frames_rendered;
      const long image_id = CocoImageId(k, record.frame);
      const std::string file_name = FrameFileName(record.frame);
      cv::cvtColor(generator.images().color_rgb, bgr, cv::COLOR_RGB2BGR);
      if (!cv::imencode(".jpg", bgr, jpeg, jpeg_params)) throw InputError("det-data: JPEG encoding failed");
      WriteFileAtomically(staging.path() / file_name, std::string_view(reinterpret_cast<const char*>(jpeg.data()), jpeg.size()));
      json image;
      image["id"] = image_id;
      image["file_name"] = "images/" + entry.name + "/" + file_name;
      image["width"] = bgr.cols;
      image["height"] = bgr.rows;
      image["sequence"] = entry.name;
      image["frame"] = record.frame;
      image["split"] = entry.split;
      image["group"] = entry.group;
      image["round"] = entry.round;
      image["time_s"] = Round(record.time_s, 10000.0);
      image["phase"] = record.phase;
      images.push_back(std::move(image));
      AddAnnotations(record, image_id, annotations);
    }
    report.annotations += static_cast<long>(annotations.size());
    staging.Commit();
    WriteFileAtomically(sequence_json, CocoFile(info, std::move(images), std::move(annotations)).dump() + "\n");
    ++report.sequences;
  }

  report.merged = WriteMergedFiles(plan, info, annotations_dir);
  report.total_s = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace tgrsim::dataset_builder
