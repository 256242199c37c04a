#include "apps/eval_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "common/input_error.h"
#include "dataset/seqinfo.h"
#include "dataset/trackeval_layout.h"
#include "harness/scenario.h"
#include "metrics/eval_sequence.h"
#include "metrics/evaluator.h"
#include "metrics/id_events.h"
#include "metrics/report.h"

namespace tgrsim::apps {
namespace {

// Everything `tgrsim eval` reads from its command line.
struct EvalArguments {
  // TrackEval layout form
  std::string gt_folder;
  std::string trackers_folder;
  std::string benchmark;
  std::string split{"train"};
  std::vector<std::string> trackers;
  std::string seqmap;
  std::string gt_file{"gt/gt.txt"};
  std::string tracker_sub_folder{"data"};
  // one-sequence form
  std::string gt;
  std::string pred;
  std::optional<int> seq_length;
  // both
  std::string metrics{"HOTA,CLEAR,Identity,TGR_HOTA,TGRP_HOTA"};
  bool preproc{false};
  std::string json;
  int threads{0};
  bool events{false};  // one-sequence form: also the id-event figures of `tgrsim run`
};

// The id-event figures `tgrsim run` reports (re-appearances with their id back, switches at the
// border) of a prepared sequence, with a scenario's default event settings at its frame rate.
nlohmann::json EventFigures(const metrics::EvalSequence& sequence, double frame_rate_hz) {
  const metrics::IdTimeline t = metrics::ComputeIdTimeline(sequence, harness::EventConfig{}.InFrames(frame_rate_hz));
  auto share = [](double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); };
  return {{"REAPPEARANCES", t.reappearances},
          {"REAPPEAR_SAME_ID", share(t.ReappearSameIdShare())},
          {"REAPPEAR_SAME_ID_1S", share(t.ReappearSettledSameIdShare())},
          {"LOST_TRACKS", t.lost},
          {"EVENT_IDSW", t.id_switches},
          {"ENTRY_EXIT_IDSW", t.id_switches_near_entry_exit},
          {"SETTLED_IDSW", t.id_switches - t.id_switches_near_entry_exit}};
}

void RunEval(const EvalArguments& args) {
  const bool layout_form = !args.gt_folder.empty() || !args.trackers_folder.empty() || !args.benchmark.empty();
  const bool single_form = !args.gt.empty() || !args.pred.empty();
  if (layout_form == single_form) {
    throw InputError(
        "eval: give either --gt-folder, --trackers-folder and --benchmark (TrackEval layout) or --gt and --pred "
        "(one sequence)");
  }
  metrics::EvalOptions options;
  options.metrics = metrics::MetricSelection::Parse(args.metrics);
  options.preproc.enabled = args.preproc;
  options.num_threads = args.threads;

  const auto start = std::chrono::steady_clock::now();
  std::vector<metrics::TrackerEvaluation> evaluations;
  nlohmann::json events;  // --events: the id-event figures of the one sequence
  if (layout_form) {
    if (args.seq_length) throw InputError("eval: --seq-length belongs to the --gt/--pred form");
    if (args.events) throw InputError("eval: --events belongs to the --gt/--pred form");
    dataset::EvalLayoutConfig layout;
    layout.gt_folder = args.gt_folder;
    layout.trackers_folder = args.trackers_folder;
    layout.benchmark = args.benchmark;
    layout.split = args.split;
    layout.trackers = args.trackers;
    if (!args.seqmap.empty()) layout.seqmap_file = args.seqmap;
    layout.gt_file = args.gt_file;
    layout.tracker_sub_folder = args.tracker_sub_folder;
    options.preproc.benchmark = args.benchmark;
    const dataset::EvalPlan plan = dataset::ResolveEvalPlan(layout);
    evaluations = metrics::EvaluatePlan(plan, options);
  } else {
    if (args.gt.empty() || args.pred.empty()) throw InputError("eval: --gt and --pred go together");
    std::optional<int> seq_length = args.seq_length;
    if (seq_length && *seq_length < 1) {
      throw InputError("eval: --seq-length must be at least 1, got " + std::to_string(*seq_length));
    }
    // MOTChallenge layout: <seq>/gt/gt.txt beside <seq>/seqinfo.ini
    const std::filesystem::path seqinfo = std::filesystem::absolute(args.gt).parent_path().parent_path() / "seqinfo.ini";
    std::error_code error;
    double frame_rate_hz = 25.0;  // without seqinfo.ini
    if (std::filesystem::is_regular_file(seqinfo, error)) {
      const dataset::SeqInfo info = dataset::ReadSeqInfo(seqinfo);
      if (!seq_length) seq_length = info.seq_length;
      frame_rate_hz = info.frame_rate.value_or(frame_rate_hz);
    }
    metrics::TrackerEvaluation evaluation;
    evaluation.tracker = std::filesystem::path(args.pred).stem().string();
    evaluation.sequence_names = {std::filesystem::absolute(args.gt).parent_path().parent_path().filename().string()};
    if (evaluation.sequence_names[0].empty()) evaluation.sequence_names[0] = "sequence";
    const metrics::EvalSequence prepared = metrics::PrepareFiles(args.gt, args.pred, seq_length, options.preproc);
    evaluation.sequences = {metrics::ScoreSequence(prepared, options.metrics)};
    evaluation.combined = metrics::CombineScores(evaluation.sequences, options.metrics);
    if (args.events) events = EventFigures(prepared, frame_rate_hz);
    evaluations.push_back(std::move(evaluation));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (!args.json.empty()) {
    nlohmann::json json = metrics::ToJson(evaluations);
    if (!events.is_null()) json["events"] = events;
    WriteFileAtomically(args.json, json.dump(1) + "\n");
  }
  std::cout << metrics::FormatTables(evaluations);
  if (!events.is_null()) {
    std::cout << "\nId events:";
    for (const char* name : {"REAPPEARANCES", "REAPPEAR_SAME_ID", "REAPPEAR_SAME_ID_1S", "LOST_TRACKS", "EVENT_IDSW",
                             "ENTRY_EXIT_IDSW", "SETTLED_IDSW"}) {
      std::cout << " " << name << " " << events[name].dump();
    }
    std::cout << "\n";
  }
  size_t num_sequences = 0;
  for (const auto& evaluation : evaluations) num_sequences += evaluation.sequences.size();
  char elapsed[32];
  std::snprintf(elapsed, sizeof(elapsed), "%.3f s", seconds);
  std::cout << "\nEvaluated " << evaluations.size() << " tracker(s) on "
            << num_sequences / std::max<size_t>(1, evaluations.size()) << " sequence(s) in " << elapsed
            << (args.json.empty() ? "" : "; wrote " + args.json) << "\n";
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArguments>();
  CLI::App* eval = app.add_subcommand("eval", std::string(CommandSummary("eval")));
  eval->add_option("--gt-folder", args->gt_folder, "TrackEval GT_FOLDER (holds <BENCH>-<SPLIT>/ and seqmaps/)");
  eval->add_option("--trackers-folder", args->trackers_folder, "TrackEval TRACKERS_FOLDER");
  eval->add_option("--benchmark", args->benchmark, "benchmark name, e.g. MOT17, TUD, TGRDB");
  eval->add_option("--split", args->split, "split to evaluate")->capture_default_str();
  eval->add_option("--trackers", args->trackers, "trackers to evaluate (default: every tracker folder)")->delimiter(',');
  eval->add_option("--seqmap", args->seqmap, "seqmap file (default: GT_FOLDER/seqmaps/<BENCH>-<SPLIT>.txt)");
  eval->add_option("--gt-file", args->gt_file, "GT file inside each sequence folder (TGRDB: gt/gt_body.txt)")
      ->capture_default_str();
  eval->add_option("--tracker-sub-folder", args->tracker_sub_folder, "folder inside each tracker holding <seq>.txt")
      ->capture_default_str();
  eval->add_option("--gt", args->gt, "one-sequence form: ground-truth file");
  eval->add_option("--pred", args->pred, "one-sequence form: tracker file");
  eval->add_option("--seq-length", args->seq_length,
                   "one-sequence form: number of frames (default: ../seqinfo.ini beside gt/, else the last frame)");
  eval->add_option("--metrics", args->metrics, "comma-separated: HOTA,CLEAR,Identity,TGR_HOTA,TGRP_HOTA")->capture_default_str();
  eval->add_flag("--preproc", args->preproc, "MOTChallenge distractor preprocessing (TrackEval DO_PREPROC)");
  eval->add_option("--json", args->json, "write {tracker: {sequence|COMBINED: {field: value}}} to this file");
  eval->add_flag("--events", args->events,
                 "one-sequence form: also the id-event figures of tgrsim run (REAPPEARANCES, REAPPEAR_SAME_ID, "
                 "REAPPEAR_SAME_ID_1S, ENTRY_EXIT_IDSW, SETTLED_IDSW; 1 s from seqinfo.ini)");
  eval->add_option("--threads", args->threads, "worker threads (default: one per core)")->check(CLI::NonNegativeNumber);
  eval->callback([args] { RunEval(*args); });
}

}  // namespace tgrsim::apps
