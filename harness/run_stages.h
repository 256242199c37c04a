#pragma once

// The stages of `tgrsim run` (harness/run.h), one function each, so that each can be tested on
// its own: check the input, generate and track, write the ground truth's layout, run an external
// tracker, score, and write the report. RunScenario calls them in that order.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dataset/mot_file.h"
#include "dataset/seqinfo.h"
#include "harness/head_figures.h"
#include "harness/run.h"
#include "harness/sequence_files.h"
#include "metrics/id_events.h"

namespace tgrsim::harness {

// Where a run writes inside its (staging) report folder.
struct RunPaths {
  std::filesystem::path dir;           // the report folder
  std::filesystem::path sequence_dir;  // gt/TGRSIM-test/<name>/ (TrackEval's layout)
  std::filesystem::path input_dir;     // tracker_input/<name>/: an external tracker's sequence folder
  static RunPaths Of(const std::filesystem::path& dir, const std::string& name);
};

// Throws InputError for a run that cannot start: a bad scenario, both or a missing external
// tracker output, a detection source that reads files, a report folder that is not one.
void CheckRunInput(const Scenario& scenario, const RunOptions& options);

// The frames of a run and what the tracker under test made of them.
struct GeneratedRun {
  std::vector<FrameRecord> frames;
  std::vector<dataset::MotRow> tracks;  // the built-in tracker's rows (empty with an external tracker)
  std::vector<dataset::MotRow> det_wb;  // an external tracker's input detections
  std::vector<dataset::MotRow> det_hs;
  RunTimings timings;                             // frames, simulate, render, ground truth, detect, embed, track, report so far
  std::vector<sim::ActionRecord> script_records;  // what each scripted action did
  std::vector<HeadLogEntry> head_log;             // closed loop: what the head controller did each frame
};

// Generates the sequence in memory and tracks it frame by frame with the scenario's tracker (with
// options.video, the overlay is drawn meanwhile); with an external tracker, writes the frames into
// paths.input_dir and keeps the scenario's detections for it.
GeneratedRun GenerateAndTrack(const Scenario& scenario, const RunOptions& options, const RunPaths& paths);

// The ground truth (gt.txt, gt_hs.txt), seqinfo.ini and the seqmap in TrackEval's layout.
struct GroundTruthLayout {
  std::vector<dataset::MotRow> gt;  // whole-body rows, as scored
  dataset::SeqInfo info;
};
GroundTruthLayout WriteGroundTruthLayout(const Scenario& scenario, const std::vector<FrameRecord>& frames, const RunPaths& paths);

// Runs the external tracker command on its input folder (or takes its given output), reads its
// rows, draws the overlay if asked, and removes the input folder; throws InputError naming a failure.
std::vector<dataset::MotRow> RunExternalTracker(const Scenario& scenario, const RunOptions& options, const GeneratedRun& run,
                                                const dataset::SeqInfo& info, const RunPaths& paths, RunTimings* timings);

// Every evaluator field and harness figure of a tracker's rows against the ground truth, and the
// id timeline they come from. tracker_label names the rows' file in messages (a row of a class
// other than pedestrian is an InputError at its line).
struct RunScores {
  std::map<std::string, double> figures;
  metrics::IdTimeline timeline;
};
RunScores ScoreRun(const std::vector<dataset::MotRow>& gt, const std::vector<dataset::MotRow>& tracks, int seq_length,
                   const metrics::IdEventConfig& events, const std::string& tracker_label);

// Checks the scripted events on the ground truth, judges every criterion (figures on the whole
// run, event criteria on their windows) and sets the verdicts, events and outcome of `result`
// (whose figures and timeline are already set).
void JudgeRun(const Scenario& scenario, const GeneratedRun& run, RunResult* result);

// metrics.json of a run (criteria, figures, timings).
std::string FormatMetricsJson(const Scenario& scenario, const RunResult& result);

// id_timeline.png, events.csv and scenario.yaml of a run.
void WriteReportImages(const Scenario& scenario, const RunResult& result, const std::vector<FrameRecord>& frames,
                       const RunPaths& paths);

}  // namespace tgrsim::harness
