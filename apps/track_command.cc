#include "apps/track_command.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "apps/tracking_flags.h"
#include "common/input_error.h"
#include "dataset/mot_file.h"
#include "tracker/sequence_tracking.h"

namespace tgrsim::apps {
namespace {

namespace fs = std::filesystem;

struct TrackArguments {
  std::string sequence;
  std::string out;
  TrackingFlags flags;
  std::string export_detections;
  std::string export_features;
};

void RunTrack(const TrackArguments& args) {
  tracker::TrackingOptions options = args.flags.Apply(tracker::TrackingOptions{});
  options.export_detections = args.export_detections;
  options.export_features = args.export_features;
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
    for (const fs::path& sequence : sequences)
      jobs.emplace_back(sequence, fs::path(args.out) / (sequence.filename().string() + ".txt"));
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
  CLI::App* cmd = app.add_subcommand("track", std::string(CommandSummary("track")));
  cmd->add_option("sequence", args->sequence,
                  "Sequence folder (seqinfo.ini, img1/, gt/), or a folder of them (TrackEval's <BENCH>-<SPLIT>/)")
      ->required();
  cmd->add_option("--out", args->out,
                  "MOTChallenge tracker file; for a folder of sequences the folder of <seq>.txt files "
                  "(TrackEval: TRACKERS_FOLDER/<BENCH>-<SPLIT>/<tracker>/data)")
      ->required();
  args->flags.AddTo(cmd, "YAML with the detector, embedder and tracker sections (docs/scenarios.md); flags override it");
  cmd->add_option("--export-detections", args->export_detections, "write the boxes used (det_wb.txt, det_hs.txt) here");
  cmd->add_option("--export-features", args->export_features,
                  "write the boxes used with their features (det_wb.npy, det_hs.npy, deep_sort's layout) here");
  cmd->callback([args] { RunTrack(*args); });
}

}  // namespace tgrsim::apps
