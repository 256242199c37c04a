#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "harness/criteria.h"
#include "harness/head_figures.h"
#include "harness/scenario.h"
#include "harness/scripted_events.h"
#include "metrics/id_events.h"

namespace tgrsim::harness {

// How `tgrsim run` runs a scenario.
struct RunOptions {
  std::filesystem::path report_dir;  // the report folder (staged, moved into place when complete)
  bool video{true};                  // overlay.mp4 in the report
  int overlay_width_px{512};         // the overlay video's width (its height keeps the frame's aspect); 0: the frame's
  bool overlay_mpeg4{false};         // MPEG-4 part 2 (mp4v, the codec of earlier reports) instead of H.264
  // A tracker other than the built-in ones (at most one of the two):
  std::filesystem::path tracker_output;  // its MOTChallenge output for the generated sequence
  std::string tracker_command;           // run as: TRACKER_COMMAND SEQUENCE_DIR OUTPUT_FILE (docs/scenarios.md)
  // Called after every generated frame with (frames done, tour time, phase).
  std::function<void(int, double, const std::string&)> progress;

  // Whether an external tracker is under test.
  bool External() const { return !tracker_output.empty() || !tracker_command.empty(); }
};

// Wall time of a run's stages (s).
struct RunTimings {
  int frames{0};
  double simulate_s{0.0};
  double render_s{0.0};
  double ground_truth_s{0.0};
  double detect_s{0.0};
  double embed_s{0.0};
  double track_s{0.0};
  double external_s{0.0};  // the external tracker command, or writing its input
  double score_s{0.0};
  double report_s{0.0};  // overlay drawing and encoding waits, timeline, files
  double total_s{0.0};
};

// How a run ends: `tgrsim run` exits 0, 1 or 4.
enum class RunOutcome {
  kPassed,       // every criterion passed and every scripted event was realised
  kFailed,       // a criterion failed
  kNotRealised,  // none failed, but a scripted event did not happen or a criterion judged nothing
};
const NameTable<RunOutcome>& NamesOf(RunOutcome);  // "passed", "failed", "not_realised"

// What a run found.
struct RunResult {
  std::string tracker_name;               // "tgrmpt", "bytetrack", "external", ...
  std::map<std::string, double> figures;  // every evaluator field and harness figure by name
  std::vector<Verdict> verdicts;          // the scenario's criteria, in order
  std::vector<EventOutcome> events;       // every named scripted event, realised or not
  RunOutcome outcome{RunOutcome::kFailed};
  bool passed{false};  // outcome == kPassed
  metrics::IdTimeline timeline;
  HeadReport head;  // with a head section: what the robot saw (its figures are in `figures` too)
  RunTimings timings;
  // Fingerprints of the ground truth (gt.txt then gt_hs.txt) and of the tracker's output file, as
  // written: what a replay must reproduce (Scenario::replay).
  std::string ground_truth_hash;
  std::string tracks_hash;
  bool replay_differs{false};  // the scenario has a replay section and a fingerprint differs
};

// Generates the scenario's sequence in memory, tracks it (the built-in tracker of its tracker
// section, or an external tracker's output or command), scores it, judges the criteria and writes
// the report folder (docs/scenarios.md: metrics.json, summary.txt, events.csv, id_timeline.png,
// overlay.mp4, scenario.yaml, the ground truth and the tracker output in TrackEval's layout).
// Throws InputError for bad input (a missing or malformed tracker output, a failing command);
// nothing is left in report_dir then.
RunResult RunScenario(const Scenario& scenario, const RunOptions& options);

// The same run as RunScenario without a report: nothing is written (the search's runs). Only the
// built-in trackers (options.External() is refused); options.video and report_dir are not used.
RunResult RunInMemory(const Scenario& scenario, const RunOptions& options);

// The summary table and one verdict line per criterion, as `tgrsim run` prints them.
std::string FormatRunSummary(const Scenario& scenario, const RunResult& result);

}  // namespace tgrsim::harness
