#include "apps/det_eval_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include "apps/commands.h"
#include "common/input_error.h"
#include "dataset/coco_file.h"
#include "metrics/detection_ap.h"
#include "tracker/detection_source.h"
#include "tracker/learned_detector.h"
#include "tracker/registry.h"

namespace tgrsim::apps {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct DetEvalArguments {
  std::string dir;
  std::string split{"test"};
  std::string detector{"learned"};
  std::string model;    // learned: another model file
  std::string results;  // evaluate this COCO results file instead of running a detector
  double min_visibility{0.5};
  double recall_confidence{0.3};
  int every{1};
  int threads{0};  // 0: OpenCV's default
  std::string json;
  std::string detections;
};

constexpr int kCategories[2] = {1, 2};  // det-data's whole_body, head_shoulder
constexpr const char* kCategoryNames[2] = {"whole_body", "head_shoulder"};
constexpr double kVisibilityEdges[] = {0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 1.0000001};
constexpr double kHeightEdges[] = {0.0, 16.0, 32.0, 64.0, 128.0, 1e9};

// "[0.1, 0.3)"; the last bin is closed
std::string BinName(const double* edges, size_t k, size_t bins, const char* unit) {
  char text[64];
  if (k + 1 == bins && edges[k + 1] > 1e8) {
    std::snprintf(text, sizeof(text), ">= %g%s", edges[k], unit);
  } else if (k + 1 == bins) {
    std::snprintf(text, sizeof(text), "[%g, 1]", edges[k]);
  } else {
    std::snprintf(text, sizeof(text), "[%g, %g)%s", edges[k], edges[k + 1], unit);
  }
  return text;
}

// The evaluated images: every `every`-th of the split, in file order.
std::vector<const dataset::CocoImage*> ChosenImages(const dataset::CocoDataset& coco, int every) {
  std::vector<const dataset::CocoImage*> chosen;
  for (size_t k = 0; k < coco.images.size(); k += static_cast<size_t>(every)) chosen.push_back(&coco.images[k]);
  return chosen;
}

// The frame's ground truth as a detection source that needs it sees it (the sim source): one box
// per track id and class.
std::vector<tracker::TruthBox> TruthOfImage(const std::vector<const dataset::CocoAnnotation*>& annotations) {
  std::map<int, tracker::TruthBox> by_id;
  for (const dataset::CocoAnnotation* a : annotations) {
    tracker::TruthBox& t = by_id[a->track_id];
    t.id = a->track_id;
    const tracker::Tlwh box{a->x, a->y, a->width, a->height};
    if (a->category_id == kCategories[0]) {
      t.wb = box;
      t.visibility = a->visibility;
    } else {
      t.hs = box;
      t.hs_visibility = a->visibility;
    }
  }
  std::vector<tracker::TruthBox> truth;
  for (const auto& [id, t] : by_id) {
    if (t.wb.width > 0.0) truth.push_back(t);
  }
  return truth;
}

// Runs the detection source on the chosen images; returns the detections and the mean time.
std::vector<dataset::CocoResult> Detect(const DetEvalArguments& args, const fs::path& dir,
                                        const std::vector<const dataset::CocoImage*>& images,
                                        const std::map<long, std::vector<const dataset::CocoAnnotation*>>& annotations_of,
                                        double* ms_per_frame, std::string* detector_text) {
  tracker::DetectionSourceSpec spec = tracker::MakeDetectionSourceSpec(args.detector);
  if (!args.model.empty()) {
    tracker::LearnedDetectorConfig* learned = tracker::ConfigAs<tracker::LearnedDetectorConfig>(*spec.config);
    if (learned == nullptr) throw InputError("det-eval: --model is for --detector learned, got --detector " + args.detector);
    learned->model = args.model;
  }
  spec.config->ValidateOrThrow();
  if (spec.config->ReadsSequenceFiles()) {
    throw InputError("det-eval: --detector " + args.detector +
                     " reads a sequence's files; give a detector (learned, sim, hog) or --results");
  }
  *detector_text = args.detector;
  if (const auto* learned = tracker::ConfigAs<tracker::LearnedDetectorConfig>(*spec.config)) {
    *detector_text += " (" + learned->model.string() + ")";
  }
  std::unique_ptr<tracker::DetectionSource> source;
  int source_width = -1;
  int source_height = -1;
  std::vector<dataset::CocoResult> results;
  double seconds = 0.0;
  const std::vector<const dataset::CocoAnnotation*> none;
  for (size_t k = 0; k < images.size(); ++k) {
    const dataset::CocoImage& image = *images[k];
    const fs::path file = dir / image.file_name;
    if (!fs::is_regular_file(file))
      throw InputError(file.string() + ": no such image (images[].file_name of the " + args.split + " split)");
    const cv::Mat bgr = cv::imread(file.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw InputError(file.string() + ": not an image OpenCV can read");
    if (bgr.cols != image.width || bgr.rows != image.height) {
      throw InputError(file.string() + ": is " + std::to_string(bgr.cols) + " x " + std::to_string(bgr.rows) +
                       ", the annotations say " + std::to_string(image.width) + " x " + std::to_string(image.height));
    }
    if (!source || bgr.cols != source_width || bgr.rows != source_height) {
      source = spec.config->Make({bgr.cols, bgr.rows, 25.0});
      source_width = bgr.cols;
      source_height = bgr.rows;
    }
    const auto found = annotations_of.find(image.id);
    const std::vector<tracker::TruthBox> truth = TruthOfImage(found == annotations_of.end() ? none : found->second);
    const Clock::time_point start = Clock::now();
    const tracker::FrameDetections d = source->Detect({static_cast<int>(k) + 1, truth, bgr});
    seconds += std::chrono::duration<double>(Clock::now() - start).count();
    for (int c = 0; c < 2; ++c) {
      const std::vector<tracker::Tlwh>& boxes = c == 0 ? d.wb : d.hs;
      const std::vector<double>& confidence = c == 0 ? d.wb_confidence : d.hs_confidence;
      for (size_t b = 0; b < boxes.size(); ++b) {
        results.push_back({image.id, kCategories[c], boxes[b].left, boxes[b].top, boxes[b].width, boxes[b].height,
                           b < confidence.size() ? confidence[b] : 1.0});
      }
    }
    if (k % 100 == 99) std::fprintf(stderr, "det-eval: %zu of %zu frames\n", k + 1, images.size());
  }
  *ms_per_frame = images.empty() ? 0.0 : 1000.0 * seconds / static_cast<double>(images.size());
  return results;
}

void RunDetEval(const DetEvalArguments& args) {
  if (!(args.min_visibility >= 0.0 && args.min_visibility <= 1.0)) {
    throw InputError("det-eval: --min-visibility must lie in [0, 1], got " + ShortestText(args.min_visibility));
  }
  if (!(args.recall_confidence >= 0.0 && args.recall_confidence <= 1.0)) {
    throw InputError("det-eval: --recall-confidence must lie in [0, 1], got " + ShortestText(args.recall_confidence));
  }
  if (args.every < 1) throw InputError("det-eval: --every must be at least 1, got " + std::to_string(args.every));
  if (args.threads < 0) throw InputError("det-eval: --threads must be >= 0, got " + std::to_string(args.threads));
  if (args.threads > 0) cv::setNumThreads(args.threads);
  const fs::path dir = args.dir;
  const fs::path annotations = dir / "annotations" / (args.split + ".json");
  if (!fs::is_regular_file(annotations)) {
    throw InputError(annotations.string() + ": no such file (expected the layout of tgrsim det-data, split " + args.split + ")");
  }
  const dataset::CocoDataset coco = dataset::ReadCocoDataset(annotations);
  for (const int category : kCategories) {
    bool known = false;
    for (const dataset::CocoCategory& c : coco.categories) known = known || c.id == category;
    if (!known) {
      throw InputError(annotations.string() + ": no category " + std::to_string(category) +
                       " (det-data's categories: 1 whole_body, 2 head_shoulder)");
    }
  }
  const std::vector<const dataset::CocoImage*> images = ChosenImages(coco, args.every);
  std::map<long, std::vector<const dataset::CocoAnnotation*>> annotations_of;
  for (const dataset::CocoAnnotation& a : coco.annotations) annotations_of[a.image_id].push_back(&a);

  double ms_per_frame = 0.0;
  std::string detector_text;
  std::vector<dataset::CocoResult> results;
  if (!args.results.empty()) {
    results = dataset::ReadCocoResults(args.results, coco);
    detector_text = "results file " + args.results;
  } else {
    results = Detect(args, dir, images, annotations_of, &ms_per_frame, &detector_text);
  }

  // the metrics' inputs: the chosen images; people below the visibility cut are crowd (ignored)
  std::vector<long> image_ids;
  for (const dataset::CocoImage* image : images) image_ids.push_back(image->id);
  std::vector<metrics::ApTruth> truths;
  std::vector<const dataset::CocoAnnotation*> truth_source;
  for (const dataset::CocoImage* image : images) {
    const auto found = annotations_of.find(image->id);
    if (found == annotations_of.end()) continue;
    for (const dataset::CocoAnnotation* a : found->second) {
      truths.push_back({a->id,
                        a->image_id,
                        a->category_id,
                        {a->x, a->y, a->width, a->height},
                        a->area,
                        a->iscrowd || a->visibility < args.min_visibility});
      truth_source.push_back(a);
    }
  }
  std::vector<metrics::ApDetection> detections;
  for (const dataset::CocoResult& d : results)
    detections.push_back({d.image_id, d.category_id, {d.x, d.y, d.width, d.height}, d.score});
  const std::vector<metrics::CocoApResult> ap =
      metrics::EvaluateCocoAp(image_ids, {kCategories[0], kCategories[1]}, truths, detections);
  std::vector<metrics::ApTruth> all_truths = truths;  // recall bins count everyone
  for (metrics::ApTruth& t : all_truths) t.crowd = false;
  const std::vector<char> found = metrics::FoundTruths(all_truths, detections, 0.5, args.recall_confidence);

  nlohmann::json json;
  json["data"] = dir.filename().string();
  json["split"] = args.split;
  json["images"] = images.size();
  json["detector"] = detector_text;
  json["min_visibility"] = args.min_visibility;
  json["recall_confidence"] = args.recall_confidence;
  if (args.results.empty()) json["ms_per_frame"] = ms_per_frame;
  json["image_ids"] = image_ids;  // the images scored (every K-th of the split)
  std::printf("det-eval %s: split %s, %zu images, %s; people with visibility >= %g scored, the others ignored (COCO crowd)\n",
              dir.string().c_str(), args.split.c_str(), images.size(), detector_text.c_str(), args.min_visibility);
  std::printf("  %-14s %9s %10s %7s %8s %7s %7s\n", "class", "positives", "detections", "AP50", "AP50:95", "AP75", "AR100");
  for (int c = 0; c < 2; ++c) {
    const metrics::CocoApResult& r = ap[static_cast<size_t>(c)];
    nlohmann::json& j = json["classes"][kCategoryNames[c]];
    j["positives"] = r.positives;
    j["detections"] = r.detections;
    if (r.defined) {
      j["AP50"] = r.ap50;
      j["AP50_95"] = r.ap;
      j["AP75"] = r.ap75;
      j["AR100"] = r.recall;
      std::printf("  %-14s %9ld %10ld %7.4f %8.4f %7.4f %7.4f\n", kCategoryNames[c], r.positives, r.detections, r.ap50, r.ap,
                  r.ap75, r.recall);
    } else {
      std::printf("  %-14s %9ld %10ld %7s %8s %7s %7s\n", kCategoryNames[c], r.positives, r.detections, "-", "-", "-", "-");
    }
  }
  // recall at one operating point, by visibility and by box height
  const size_t visibility_bins = std::size(kVisibilityEdges) - 1;
  const size_t height_bins = std::size(kHeightEdges) - 1;
  std::printf("  recall at IoU 0.5 and confidence >= %g, every person in view (found / people):\n", args.recall_confidence);
  for (int c = 0; c < 2; ++c) {
    std::vector<long> people_v(visibility_bins, 0), found_v(visibility_bins, 0), people_h(height_bins, 0),
        found_h(height_bins, 0);
    for (size_t t = 0; t < all_truths.size(); ++t) {
      const dataset::CocoAnnotation& a = *truth_source[t];
      if (a.category_id != kCategories[c]) continue;
      for (size_t b = 0; b < visibility_bins; ++b) {
        if (a.visibility >= kVisibilityEdges[b] && a.visibility < kVisibilityEdges[b + 1]) {
          ++people_v[b];
          found_v[b] += found[t];
        }
      }
      for (size_t b = 0; b < height_bins; ++b) {
        if (a.height >= kHeightEdges[b] && a.height < kHeightEdges[b + 1]) {
          ++people_h[b];
          found_h[b] += found[t];
        }
      }
    }
    nlohmann::json& j = json["classes"][kCategoryNames[c]];
    std::string line_v = std::string("    ") + kCategoryNames[c] + " by visibility:";
    for (size_t b = 0; b < visibility_bins; ++b) {
      const std::string name = BinName(kVisibilityEdges, b, visibility_bins, "");
      const double recall = people_v[b] > 0 ? static_cast<double>(found_v[b]) / static_cast<double>(people_v[b]) : 0.0;
      j["recall_by_visibility"].push_back({{"bin", name}, {"people", people_v[b]}, {"found", found_v[b]}, {"recall", recall}});
      char cell[96];
      std::snprintf(cell, sizeof(cell), "  %s %.3f (%ld)", name.c_str(), recall, people_v[b]);
      line_v += cell;
    }
    std::string line_h = std::string("    ") + kCategoryNames[c] + " by box height:";
    for (size_t b = 0; b < height_bins; ++b) {
      const std::string name = BinName(kHeightEdges, b, height_bins, " px");
      const double recall = people_h[b] > 0 ? static_cast<double>(found_h[b]) / static_cast<double>(people_h[b]) : 0.0;
      j["recall_by_height"].push_back({{"bin", name}, {"people", people_h[b]}, {"found", found_h[b]}, {"recall", recall}});
      char cell[96];
      std::snprintf(cell, sizeof(cell), "  %s %.3f (%ld)", name.c_str(), recall, people_h[b]);
      line_h += cell;
    }
    std::printf("%s\n%s\n", line_v.c_str(), line_h.c_str());
  }
  if (args.results.empty()) std::printf("  detector time: %.1f ms per frame (mean over the frames)\n", ms_per_frame);
  // files last, each whole or not at all
  if (!args.detections.empty()) WriteFileAtomically(args.detections, dataset::FormatCocoResults(results));
  if (!args.json.empty()) WriteFileAtomically(args.json, json.dump(2) + "\n");
}

}  // namespace

void AddDetEvalCommand(CLI::App& app) {
  auto args = std::make_shared<DetEvalArguments>();
  CLI::App* cmd = app.add_subcommand("det-eval", std::string(CommandSummary("det-eval")));
  cmd->add_option("dir", args->dir, "Folder written by tgrsim det-data (images/, annotations/)")->required();
  cmd->add_option("--split", args->split, "Which annotations/<split>.json (default test: the groups the detector never saw)");
  cmd->add_option("--detector", args->detector, "Detection source to run on the frames: learned (default), sim, hog");
  cmd->add_option("--model", args->model, "learned: another model file (default: models/detector.onnx)");
  cmd->add_option("--results", args->results, "Score this COCO results file ([{image_id, category_id, bbox, score}]) instead");
  cmd->add_option("--min-visibility", args->min_visibility,
                  "People less visible than this are ignore regions (COCO crowd) in the AP figures (default 0.5)");
  cmd->add_option("--recall-confidence", args->recall_confidence, "Confidence of the operating point of the recall bins");
  cmd->add_option("--every", args->every, "Evaluate every K-th image of the split");
  cmd->add_option("--threads", args->threads, "OpenCV's threads (default: OpenCV's choice)");
  cmd->add_option("--json", args->json, "Also write the figures as JSON");
  cmd->add_option("--detections", args->detections, "Also write the detections as a COCO results file");
  cmd->callback([args] { RunDetEval(*args); });
}

}  // namespace tgrsim::apps
