#include "apps/track_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "common/input_error.h"
#include "dataset/mot_file.h"
#include "tracker/sequence_tracking.h"

namespace tgrsim::apps {
namespace {

namespace fs = std::filesystem;

struct TrackArguments {
  std::string sequence;
  std::string out;
  std::string tracker{"tgrmpt"};
  std::string features{"both"};
  std::string detector{"default"};
  uint64_t detector_seed{1};
  std::optional<double> tau;
  std::optional<int> gallery;
  std::optional<std::string> distance;
  std::optional<int> max_age;
  std::optional<double> false_positives;
  std::optional<double> hs_miss;
  std::optional<double> jitter;
  std::string detections{"sim"};
  std::string export_detections;
};

void RunTrack(const TrackArguments& args) {
  tracker::TrackingOptions options;
  if (args.tracker == "tgrmpt") {
    options.tracker = tracker::DeepSortConfig::Tgrmpt();
  } else if (args.tracker == "deepsort") {
    options.tracker = tracker::DeepSortConfig::DeepSort();
  } else if (args.tracker == "sort") {
    options.tracker = tracker::DeepSortConfig::Sort();
  } else if (args.tracker == "bytetrack") {
    options.byte_track = true;
  } else {
    throw InputError("track: --tracker must be tgrmpt, deepsort, sort or bytetrack, got '" + args.tracker + "'");
  }
  if (args.features == "both") {
    options.parts = tracker::FeatureParts::kBoth;
  } else if (args.features == "wb") {
    options.parts = tracker::FeatureParts::kWholeBody;
  } else if (args.features == "hs") {
    options.parts = tracker::FeatureParts::kHeadShoulder;
  } else {
    throw InputError("track: --features must be both, wb or hs, got '" + args.features + "'");
  }
  if (args.detector == "perfect") {
    options.detector = tracker::SimulatedDetectorConfig::Perfect();
  } else if (args.detector != "default") {
    throw InputError("track: --detector must be default or perfect, got '" + args.detector + "'");
  }
  if (args.detections == "files") {
    options.source = tracker::DetectionSource::kFiles;
  } else if (args.detections != "sim") {
    throw InputError("track: --detections must be sim or files, got '" + args.detections + "'");
  }
  options.export_detections = args.export_detections;
  options.detector.seed = args.detector_seed;
  if (args.false_positives) options.detector.false_positives = *args.false_positives;
  if (args.hs_miss) options.detector.hs_miss = *args.hs_miss;
  if (args.jitter) options.detector.jitter = *args.jitter;
  options.detector.ValidateOrThrow();
  if (args.tau) options.tracker.max_cosine_distance = *args.tau;
  if (args.gallery) options.tracker.gallery_budget = *args.gallery;
  if (args.max_age) options.tracker.max_age = *args.max_age;
  if (args.distance) {
    if (*args.distance == "mean") {
      options.tracker.distance = tracker::GalleryDistance::kMean;
    } else if (*args.distance == "min") {
      options.tracker.distance = tracker::GalleryDistance::kMin;
    } else {
      throw InputError("track: --distance must be mean or min, got '" + *args.distance + "'");
    }
  }
  options.tracker.ValidateOrThrow();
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
    tracker::TrackingReport report;
    const std::vector<dataset::MotRow> rows = tracker::TrackSequence(sequence, options, &report);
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
  CLI::App* cmd = app.add_subcommand("track", "Track a sequence folder (simulated detections, built-in appearance)");
  cmd->add_option("sequence", args->sequence,
                  "Sequence folder (seqinfo.ini, img1/, gt/), or a folder of them (TrackEval's <BENCH>-<SPLIT>/)")
      ->required();
  cmd->add_option("--out", args->out,
                  "MOTChallenge tracker file; for a folder of sequences the folder of <seq>.txt files "
                  "(TrackEval: TRACKERS_FOLDER/<BENCH>-<SPLIT>/<tracker>/data)")
      ->required();
  cmd->add_option("--tracker", args->tracker, "tgrmpt, deepsort, sort or bytetrack")->capture_default_str();
  cmd->add_option("--features", args->features, "appearance parts: both ([f_wb, f_hs]), wb or hs")->capture_default_str();
  cmd->add_option("--detector", args->detector, "simulated detector: default or perfect")->capture_default_str();
  cmd->add_option("--detector-seed", args->detector_seed, "seed of the simulated detector");
  cmd->add_option("--tau", args->tau, "appearance threshold (max cosine distance)");
  cmd->add_option("--gallery", args->gallery, "gallery budget (features per track)");
  cmd->add_option("--distance", args->distance, "gallery distance: mean or min");
  cmd->add_option("--max-age", args->max_age, "frames a lost track survives (0: forever)");
  cmd->add_option("--detections", args->detections,
                  "sim (simulated from gt/) or files (det/det_wb.txt, det/det_hs.txt)")->capture_default_str();
  cmd->add_option("--export-detections", args->export_detections, "write the detections used (det_wb.txt, det_hs.txt) here");
  cmd->add_option("--false-positives", args->false_positives, "simulated detector: false boxes per frame");
  cmd->add_option("--hs-miss", args->hs_miss, "simulated detector: extra share of missed head-shoulder boxes");
  cmd->add_option("--jitter", args->jitter, "simulated detector: box noise as a share of the box size");
  cmd->callback([args] { RunTrack(*args); });
}

}  // namespace tgrsim::apps
