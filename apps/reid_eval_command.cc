#include "apps/reid_eval_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "apps/commands.h"
#include "common/input_error.h"
#include "dataset_builder/reid_data.h"
#include "harness/report_images.h"
#include "metrics/reid_metrics.h"
#include "tracker/appearance.h"
#include "tracker/deep_sort_tracker.h"
#include "tracker/onnx_embedder.h"

namespace tgrsim::apps {
namespace {

namespace fs = std::filesystem;

struct ReidEvalArguments {
  std::string dir;
  std::string embedder{"learned"};
  std::string wb_model;
  std::string hs_model;
  std::string json;
  std::string histogram;  // empty: DIR/reid_distances_<embedder>.png
  double tau{tracker::DeepSortConfig{}.max_cosine_distance};
  tracker::OnnxEmbedderConfig onnx;  // onnx:PATH: one model for both parts
};

using Key = std::tuple<int, int, int>;  // identity, camera, frame

// The crops of one split folder, embedded, with their keys (the order of their sorted names).
std::vector<metrics::ReidSample> EmbedFolder(const fs::path& folder, const tracker::Embedder& embedder) {
  if (!fs::is_directory(folder)) {
    throw InputError(folder.string() + ": no such folder (expected the Market-1501 layout of tgrsim reid-data)");
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file()) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(folder.string() + ": no crops (an empty split)");
  std::vector<metrics::ReidSample> samples;
  constexpr size_t kBatch = 64;
  for (size_t start = 0; start < files.size(); start += kBatch) {
    std::vector<cv::Mat> crops;
    const size_t end = std::min(files.size(), start + kBatch);
    for (size_t k = start; k < end; ++k) {
      const dataset_builder::ReidCropKey key = dataset_builder::ParseReidCropName(files[k].filename().string());
      cv::Mat crop = cv::imread(files[k].string(), cv::IMREAD_COLOR);
      if (crop.empty()) throw InputError(files[k].string() + ": not a readable image");
      crops.push_back(crop);
      metrics::ReidSample s;
      s.identity = key.identity;
      s.camera = key.camera;
      s.sequence = key.sequence;
      s.frame = key.frame;
      samples.push_back(s);
    }
    std::vector<Eigen::VectorXf> features = embedder.EmbedBatch(crops);
    for (size_t k = start; k < end; ++k) samples[k].feature = std::move(features[k - start]);
  }
  return samples;
}

// [f_wb / |f_wb|, f_hs / |f_hs|] for the crops of one person and frame that have both parts.
std::vector<metrics::ReidSample> Fuse(const std::vector<metrics::ReidSample>& wb, const std::vector<metrics::ReidSample>& hs) {
  std::map<Key, const metrics::ReidSample*> hs_by_key;
  for (const metrics::ReidSample& s : hs) hs_by_key[{s.identity, s.camera, s.frame}] = &s;
  std::vector<metrics::ReidSample> fused;
  for (const metrics::ReidSample& s : wb) {
    const auto it = hs_by_key.find({s.identity, s.camera, s.frame});
    if (it == hs_by_key.end()) continue;
    metrics::ReidSample f = s;
    const Eigen::VectorXf& h = it->second->feature;
    f.feature.resize(s.feature.size() + h.size());
    f.feature << s.feature.normalized(), h.normalized();
    fused.push_back(std::move(f));
  }
  return fused;
}

std::vector<metrics::ReidSample> OfRounds(const std::vector<metrics::ReidSample>& samples, bool casual) {
  std::vector<metrics::ReidSample> out;
  for (const metrics::ReidSample& s : samples) {
    if ((s.camera == 1) == casual) out.push_back(s);
  }
  return out;
}

nlohmann::json ToJson(const metrics::ReidScores& s) {
  return {{"queries", s.queries}, {"rank1", s.rank1}, {"rank5", s.rank5}, {"mAP", s.map}, {"mINP", s.minp}};
}

void RunReidEval(const ReidEvalArguments& args) {
  const fs::path dir = args.dir;
  std::unique_ptr<tracker::Embedder> wb_embedder;
  std::unique_ptr<tracker::Embedder> hs_embedder;
  if (args.embedder == "builtin") {
    wb_embedder = std::make_unique<tracker::BuiltinEmbedder>();
    hs_embedder = std::make_unique<tracker::BuiltinEmbedder>();
  } else if (args.embedder == "learned") {
    tracker::OnnxEmbedderConfig wb = tracker::ShippedWholeBodyModel();
    tracker::OnnxEmbedderConfig hs = tracker::ShippedHeadShoulderModel();
    if (!args.wb_model.empty()) wb.model = args.wb_model;
    if (!args.hs_model.empty()) hs.model = args.hs_model;
    wb_embedder = std::make_unique<tracker::OnnxEmbedder>(wb);
    hs_embedder = std::make_unique<tracker::OnnxEmbedder>(hs);
  } else if (args.embedder.rfind("onnx:", 0) == 0 && args.embedder.size() > 5) {
    tracker::OnnxEmbedderConfig onnx = args.onnx;
    onnx.model = args.embedder.substr(5);
    onnx.ValidateOrThrow();
    wb_embedder = std::make_unique<tracker::OnnxEmbedder>(onnx);
    hs_embedder = std::make_unique<tracker::OnnxEmbedder>(onnx);
  } else {
    throw InputError("reid-eval: --embedder must be builtin, learned or onnx:PATH, got '" + args.embedder + "'");
  }
  if (!(args.tau >= 0.0 && args.tau <= 2.0))
    throw InputError("reid-eval: --tau must lie in [0, 2], got " + std::to_string(args.tau));
  std::map<std::string, std::pair<std::vector<metrics::ReidSample>, std::vector<metrics::ReidSample>>> parts;  // query, gallery
  parts["wb"] = {EmbedFolder(dir / "wb" / "query", *wb_embedder), EmbedFolder(dir / "wb" / "bounding_box_test", *wb_embedder)};
  parts["hs"] = {EmbedFolder(dir / "hs" / "query", *hs_embedder), EmbedFolder(dir / "hs" / "bounding_box_test", *hs_embedder)};
  // fused: pairs of the same person and frame, in either split
  std::vector<metrics::ReidSample> wb_all = parts["wb"].first;
  wb_all.insert(wb_all.end(), parts["wb"].second.begin(), parts["wb"].second.end());
  std::vector<metrics::ReidSample> hs_all = parts["hs"].first;
  hs_all.insert(hs_all.end(), parts["hs"].second.begin(), parts["hs"].second.end());
  parts["wb+hs"] = {Fuse(parts["wb"].first, hs_all), Fuse(parts["wb"].second, hs_all)};

  nlohmann::json json;
  json["embedder"] = args.embedder;
  std::printf("reid-eval %s, embedder %s (test split)\n", dir.string().c_str(), args.embedder.c_str());
  std::printf("  %-6s %-11s %-22s %-9s %-9s %-9s %-9s %-9s\n", "part", "rounds", "protocol", "queries", "rank-1", "rank-5", "mAP",
              "mINP");
  for (const char* part : {"wb", "hs", "wb+hs"}) {
    const auto& [queries, gallery] = parts[part];
    std::vector<metrics::ReidSample> all = queries;
    all.insert(all.end(), gallery.begin(), gallery.end());
    for (const bool casual : {true, false}) {
      const char* rounds = casual ? "casual" : "same_cloth";
      const metrics::ReidScores cross = metrics::EvaluateCrossCamera(OfRounds(queries, casual), gallery);
      const metrics::ReidScores within = metrics::EvaluateWithinRound(OfRounds(all, casual));
      json[part][rounds]["cross_round"] = ToJson(cross);
      json[part][rounds]["within_round"] = ToJson(within);
      std::printf("  %-6s %-11s %-22s %-9d %-9.3f %-9.3f %-9.3f %-9.3f\n", part, rounds, "cross-round (fast-reid)", cross.queries,
                  cross.rank1, cross.rank5, cross.map, cross.minp);
      std::printf("  %-6s %-11s %-22s %-9d %-9.3f %-9.3f %-9s %-9s\n", part, rounds, "within a round", within.queries,
                  within.rank1, within.rank5, "-", "-");
    }
  }
  // what TGRMPT's threshold sees: fused features, mean distance over a gallery of 50, per round kind
  std::vector<metrics::ReidSample> fused = parts["wb+hs"].first;
  fused.insert(fused.end(), parts["wb+hs"].second.begin(), parts["wb+hs"].second.end());
  std::vector<harness::DistancePanel> panels;
  for (const bool casual : {true, false}) {
    const metrics::ReidDistances d = metrics::WithinRoundDistances(OfRounds(fused, casual), 50);
    harness::DistancePanel panel;
    panel.title = std::string(casual ? "casual" : "same-cloth") + " rounds, wb+hs, within a round";
    panel.same = d.same;
    panel.different = d.different;
    panels.push_back(std::move(panel));
  }
  const std::string name = args.embedder.rfind("onnx:", 0) == 0 ? "onnx" : args.embedder;
  const fs::path histogram = args.histogram.empty() ? dir / ("reid_distances_" + name + ".png") : fs::path(args.histogram);
  const cv::Mat image = harness::DrawDistanceHistogram(
      panels, args.tau, "reid-eval " + dir.filename().string() + ", embedder " + args.embedder + ": distances of the test split");
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) throw InputError(histogram.string() + ": cannot be encoded");
  if (!args.json.empty()) WriteFileAtomically(args.json, json.dump(2) + "\n");
  WriteFileAtomically(histogram, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  std::printf("  distance histogram: %s\n", histogram.string().c_str());
}

}  // namespace

void AddReidEvalCommand(CLI::App& app) {
  auto args = std::make_shared<ReidEvalArguments>();
  CLI::App* cmd = app.add_subcommand("reid-eval", std::string(CommandSummary("reid-eval")));
  cmd->add_option("dir", args->dir, "Crop folder written by tgrsim reid-data (wb/, hs/, Market-1501 layout)")->required();
  cmd->add_option("--embedder", args->embedder,
                  "learned (the shipped models, or --wb-model / --hs-model), builtin, or onnx:PATH (one model for both parts)");
  cmd->add_option("--wb-model", args->wb_model, "learned: another whole-body model (64 x 128 input, 128 values)");
  cmd->add_option("--hs-model", args->hs_model, "learned: another head-shoulder model (64 x 64 input, 128 values)");
  cmd->add_option("--json", args->json, "Also write the figures as JSON");
  cmd->add_option("--histogram", args->histogram, "Distance histogram PNG (default: DIR/reid_distances_<embedder>.png)");
  cmd->add_option("--tau", args->tau, "Threshold marked in the histogram (default: TGRMPT's)");
  cmd->add_option("--input-width", args->onnx.input_width_px, "onnx: input width of the model (px)");
  cmd->add_option("--input-height", args->onnx.input_height_px, "onnx: input height of the model (px)");
  cmd->add_option("--output-dim", args->onnx.output_dim, "onnx: values per crop the model gives");
  cmd->callback([args] { RunReidEval(*args); });
}

}  // namespace tgrsim::apps
