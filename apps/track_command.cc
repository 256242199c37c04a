#include "apps/track_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "dataset/mot_file.h"
#include "scenarios/tracking_config.h"
#include "tracker/sequence_tracking.h"

namespace tgrsim::apps {
namespace {

namespace fs = std::filesystem;

struct TrackArguments {
  std::string sequence;
  std::string out;
  std::string config;
  std::optional<std::string> tracker;
  std::optional<std::string> features;
  std::optional<std::string> detector;
  std::optional<uint64_t> detector_seed;
  std::optional<double> tau;
  std::optional<int> gallery;
  std::optional<std::string> distance;
  std::optional<int> max_age;
  std::optional<double> false_positives;
  std::optional<double> hs_miss;
  std::optional<double> jitter;
  std::optional<std::string> detections;
  std::optional<std::string> embedder;
  std::string export_detections;
  std::string export_features;
};

// Returns the index of `value` among `names`, or throws naming the option and the choices.
int ChoiceIndex(const std::string& option, const std::string& value, const std::vector<std::string>& names) {
  for (size_t k = 0; k < names.size(); ++k) {
    if (names[k] == value) return static_cast<int>(k);
  }
  std::string allowed;
  for (size_t k = 0; k < names.size(); ++k) allowed += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  throw InputError("track: " + option + " must be " + allowed + ", got '" + value + "'");
}

// The options from --config (or the defaults), then the flags on top.
tracker::TrackingOptions OptionsFrom(const TrackArguments& args) {
  tracker::TrackingOptions options = args.config.empty() ? tracker::TrackingOptions{} : scenarios::ReadTrackingConfigFile(args.config);
  if (args.tracker) {
    options.SetTracker(static_cast<tracker::TrackerType>(
        ChoiceIndex("--tracker", *args.tracker, {"tgrmpt", "deepsort", "sort", "bytetrack"})));
  }
  if (args.features) {
    options.parts = static_cast<tracker::FeatureParts>(ChoiceIndex("--features", *args.features, {"wb", "hs", "both"}));
  }
  if (args.detector) {
    const uint64_t seed = options.detector.seed;
    if (ChoiceIndex("--detector", *args.detector, {"default", "perfect"}) == 1) {
      options.detector = tracker::SimulatedDetectorConfig::Perfect();
    } else {
      options.detector = tracker::SimulatedDetectorConfig{};
    }
    options.detector.seed = seed;
  }
  if (args.detections) {
    const std::string& d = *args.detections;
    if (d.rfind("features:", 0) == 0) {
      const std::string files = d.substr(9);
      const size_t comma = files.find(',');
      if (comma == std::string::npos || comma == 0 || comma + 1 == files.size()) {
        throw InputError("track: --detections features needs two files, features:WB,HS, got '" + d + "'");
      }
      options.source = tracker::DetectionSource::kFeatures;
      options.features_wb = files.substr(0, comma);
      options.features_hs = files.substr(comma + 1);
    } else {
      options.source = static_cast<tracker::DetectionSource>(
          ChoiceIndex("--detections", d, {"sim", "files", "hog", "features:WB,HS"}));
    }
  }
  if (args.embedder) {
    if (*args.embedder == "builtin") {
      options.embedder = tracker::EmbedderKind::kBuiltin;
    } else if (args.embedder->rfind("onnx:", 0) == 0 && args.embedder->size() > 5) {
      options.embedder = tracker::EmbedderKind::kOnnx;
      options.onnx.model = args.embedder->substr(5);
    } else {
      throw InputError("track: --embedder must be builtin or onnx:PATH, got '" + *args.embedder + "'");
    }
  }
  if (args.detector_seed) options.detector.seed = *args.detector_seed;
  if (args.false_positives) options.detector.false_positives = *args.false_positives;
  if (args.hs_miss) options.detector.hs_miss = *args.hs_miss;
  if (args.jitter) options.detector.jitter = *args.jitter;
  if (args.tau) options.tracker.max_cosine_distance = *args.tau;
  if (args.gallery) options.tracker.gallery_budget = *args.gallery;
  if (args.max_age) options.tracker.max_age = *args.max_age;
  if (args.distance) {
    options.tracker.distance = static_cast<tracker::GalleryDistance>(ChoiceIndex("--distance", *args.distance, {"min", "mean"}));
  }
  options.export_detections = args.export_detections;
  options.export_features = args.export_features;
  options.ValidateOrThrow();
  return options;
}

void RunTrack(const TrackArguments& args) {
  const tracker::TrackingOptions options = OptionsFrom(args);
  // one sequence (SEQUENCE_DIR holds seqinfo.ini) -> one file; a folder of sequences (TrackEval's
  // <BENCH>-<SPLIT>/) -> --out as TrackEval's <tracker>/data/ folder with one <seq>.txt per sequence
  const fs::path input = args.sequence;
  std::vector<std::pair<fs::path, fs::path>> jobs;  // (sequence, tracker file)
  if (fs::exists(input / "seqinfo.ini")) {
    jobs.emplace_back(input, args.out);
  } else if (fs::is_directory(input)) {
    std::vector<fs::path> sequences;
    for (const auto& entry : fs::directory_iterator(input)) {
      if (entry.is_directory() && fs::exists(entry.path() / "seqinfo.ini")) sequences.push_back(entry.path());
    }
    std::sort(sequences.begin(), sequences.end());
    if (sequences.empty()) {
      throw InputError(input.string() + ": neither a sequence (seqinfo.ini) nor a folder of sequences");
    }
    std::error_code error;
    fs::create_directories(args.out, error);
    if (error) throw InputError(args.out + ": cannot create the output folder (" + error.message() + ")");
    for (const fs::path& sequence : sequences) jobs.emplace_back(sequence, fs::path(args.out) / (sequence.filename().string() + ".txt"));
  } else {
    throw InputError(input.string() + "/seqinfo.ini: no such file");
  }
  for (const auto& [sequence, out] : jobs) {
    tracker::TrackingOptions run = options;
    if (jobs.size() > 1) {  // a folder of sequences: exports go to one subfolder per sequence
      if (!run.export_detections.empty()) run.export_detections /= sequence.filename();
      if (!run.export_features.empty()) run.export_features /= sequence.filename();
    }
    tracker::TrackingReport report;
    const std::vector<dataset::MotRow> rows = tracker::TrackSequence(sequence, run, &report);
    WriteFileAtomically(out, dataset::FormatMotText(rows, dataset::MotFileKind::kTracker));
    char line[200];
    std::snprintf(line, sizeof(line),
                  "Tracked %d frames (detect %.2f s, appearance %.2f s, tracking %.2f s; %d degenerate boxes left out); "
                  "wrote ",
                  report.frames, report.detect_s, report.embed_s, report.track_s, report.degenerate_boxes);
    std::cout << line << out.string() << "\n";
  }
}

}  // namespace

void AddTrackCommand(CLI::App& app) {
  auto args = std::make_shared<TrackArguments>();
  CLI::App* cmd = app.add_subcommand("track", "Track a sequence folder with TGRMPT or a baseline");
  cmd->add_option("sequence", args->sequence,
                  "Sequence folder (seqinfo.ini, img1/, gt/), or a folder of them (TrackEval's <BENCH>-<SPLIT>/)")
      ->required();
  cmd->add_option("--out", args->out,
                  "MOTChallenge tracker file; for a folder of sequences the folder of <seq>.txt files "
                  "(TrackEval: TRACKERS_FOLDER/<BENCH>-<SPLIT>/<tracker>/data)")
      ->required();
  cmd->add_option("--config", args->config,
                  "YAML with the detector, embedder and tracker sections (docs/scenarios.md); flags override it");
  cmd->add_option("--tracker", args->tracker, "tgrmpt (default), deepsort, sort or bytetrack");
  cmd->add_option("--features", args->features, "appearance parts: both ([f_wb, f_hs], default), wb or hs");
  cmd->add_option("--detections", args->detections,
                  "sim (simulated from gt/, default), files (det/det_wb.txt, det/det_hs.txt), hog (OpenCV's HOG "
                  "on the frames) or features:WB,HS (deep_sort files with features, .npy or text; relative to "
                  "the sequence folder)");
  cmd->add_option("--embedder", args->embedder, "builtin (default) or onnx:PATH (a re-id model, 256 x 128 input, 512 values)");
  cmd->add_option("--detector", args->detector, "simulated detector: default or perfect");
  cmd->add_option("--detector-seed", args->detector_seed, "seed of the simulated detector");
  cmd->add_option("--tau", args->tau, "appearance threshold (max cosine distance)");
  cmd->add_option("--gallery", args->gallery, "gallery budget (features per track)");
  cmd->add_option("--distance", args->distance, "gallery distance: mean or min");
  cmd->add_option("--max-age", args->max_age, "frames a lost track survives (0: forever)");
  cmd->add_option("--export-detections", args->export_detections, "write the boxes used (det_wb.txt, det_hs.txt) here");
  cmd->add_option("--export-features", args->export_features,
                  "write the boxes used with their features (det_wb.npy, det_hs.npy, deep_sort's layout) here");
  cmd->add_option("--false-positives", args->false_positives, "simulated detector: false boxes per frame");
  cmd->add_option("--hs-miss", args->hs_miss, "simulated detector: extra share of missed head-shoulder boxes");
  cmd->add_option("--jitter", args->jitter, "simulated detector: box noise as a share of the box size");
  cmd->callback([args] { RunTrack(*args); });
}

}  // namespace tgrsim::apps
