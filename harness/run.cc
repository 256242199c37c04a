#include "harness/run.h"

#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <tuple>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/child_process.h"
#include "common/fingerprint.h"
#include "common/input_error.h"
#include "common/ordered_worker.h"
#include "common/staged_folder.h"
#include "common/stopwatch.h"
#include "dataset/seqinfo.h"
#include "harness/generate.h"
#include "harness/h264_writer.h"
#include "harness/head_figures.h"
#include "harness/report_images.h"
#include "harness/run_stages.h"
#include "harness/sequence_files.h"
#include "harness/tracking_config.h"
#include "metrics/evaluator.h"
#include "metrics/report.h"
#include "tracker/mot_boxes.h"

namespace tgrsim::harness {
namespace fs = std::filesystem;

namespace {

constexpr const char* kBenchmark = "TGRSIM";
constexpr const char* kSplit = "test";

// The report's overlay video: each frame shrunk to width_px (0: the frame's size; both sides made
// even, as H.264's 4:2:0 frames need) and drawn on, written as H.264 (H264Writer: libx264,
// superfast, crf 26, one thread) or, asked for, as MPEG-4 part 2 (OpenCV's writer, mp4v, as reports
// were before). Opened on the first frame.
class OverlayVideo {
 public:
  OverlayVideo(fs::path path, double fps, const RunOptions& options)
      : path_(std::move(path)), fps_(fps), width_px_(options.overlay_width_px), mpeg4_(options.overlay_mpeg4) {
    if (!mpeg4_) h264_ = std::make_unique<H264Writer>(path_, fps_);
  }
  // Draws the frame's overlay on bgr (the caller's own copy of the frame; drawn on in place when
  // not shrunk) and appends it.
  void Write(cv::Mat bgr, const FrameRecord& record, const std::vector<dataset::MotRow>& tracks, double min_visibility) {
    const int width = (width_px_ > 0 && width_px_ < bgr.cols ? width_px_ : bgr.cols) & ~1;
    const double box_scale = static_cast<double>(width) / bgr.cols;
    const int height = static_cast<int>(std::lround(bgr.rows * box_scale)) & ~1;
    cv::Mat canvas;
    if (width == bgr.cols && height == bgr.rows) {
      canvas = bgr;
    } else {
      cv::resize(bgr, canvas, cv::Size(width, height), 0, 0, cv::INTER_AREA);
    }
    DrawRunOverlay(canvas, record, tracks, min_visibility, box_scale);
    if (h264_) {
      h264_->Write(canvas);
      return;
    }
    if (!mpeg4_writer_.isOpened() &&
        !mpeg4_writer_.open(path_.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps_, canvas.size())) {
      throw InputError(path_.string() + ": OpenCV cannot open an MPEG-4 video writer");
    }
    mpeg4_writer_.write(canvas);
  }
  void Close() {
    if (h264_) h264_->Close();
    mpeg4_writer_.release();
  }

 private:
  fs::path path_;
  double fps_;
  int width_px_;
  bool mpeg4_;
  std::unique_ptr<H264Writer> h264_;
  cv::VideoWriter mpeg4_writer_;
};

// MOTChallenge detection rows (id -1, 1-based boxes) of one frame's boxes.
void AppendDetectionRows(int frame, const std::vector<tracker::Tlwh>& boxes, const std::vector<double>& confidences,
                         std::vector<dataset::MotRow>* rows) {
  for (size_t k = 0; k < boxes.size(); ++k) rows->push_back(tracker::ToMotRow(frame, boxes[k], confidences[k]));
}

std::string Quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs the external tracker: COMMAND SEQUENCE_DIR OUTPUT_FILE through /bin/sh in a process group
// of its own, within the scenario's time and output-size limits. Throws InputError when it cannot
// start, exits non-zero, dies, runs out of time or writes no (or too large an) output file; returns
// the tail of what it printed.
std::string RunTrackerCommand(const std::string& command, const Scenario& scenario, const fs::path& sequence,
                              const fs::path& output) {
  const std::string line = command + " " + Quoted(sequence.string()) + " " + Quoted(output.string());
  std::fflush(nullptr);
  ChildLimits limits;
  limits.timeout_s = scenario.tracker_timeout_s;
  limits.max_file_bytes = scenario.TrackerMaxOutputBytes();
  const ChildResult result = RunBoundedCommand(line, limits);
  const std::string said = result.output_bytes == 0 ? std::string()
                                                    : "; it printed " + std::to_string(result.output_bytes) +
                                                          " bytes, ending:\n" + PrintableTail(result.output_tail, 5);
  const std::string name = "tracker command '" + command + "'";
  // a write past RLIMIT_FSIZE raises SIGXFSZ: the command dies of it, or its shell reports 128 + it
  if ((result.end == ChildResult::End::kSignaled && result.signal == SIGXFSZ) ||
      (result.end == ChildResult::End::kExited && result.exit_status == 128 + SIGXFSZ)) {
    throw InputError(name + " wrote a file larger than tracker_max_output_mb = " +
                     std::to_string(scenario.tracker_max_output_mb) + " MB and was stopped" + said);
  }
  switch (result.end) {
    case ChildResult::End::kNotStarted: throw InputError(name + ": cannot be started (" + result.error + ")");
    case ChildResult::End::kTimedOut:
      throw InputError(name + " did not end within tracker_timeout_s = " + ShortestText(scenario.tracker_timeout_s) +
                       " s; its process group was ended" + said);
    case ChildResult::End::kSignaled: throw InputError(name + " was killed by signal " + std::to_string(result.signal) + said);
    case ChildResult::End::kExited:
      if (result.exit_status != 0) {
        throw InputError(name + " exited with status " + std::to_string(result.exit_status) +
                         (result.exit_status == 127 ? " (command not found?)" : "") + said);
      }
  }
  std::error_code error;
  if (!fs::is_regular_file(output, error)) throw InputError(name + " wrote no output file " + output.string() + said);
  const uintmax_t bytes = fs::file_size(output, error);
  if (!error && bytes >= static_cast<uintmax_t>(scenario.TrackerMaxOutputBytes())) {
    throw InputError(name + ": its output " + output.string() +
                     " reached tracker_max_output_mb = " + std::to_string(scenario.tracker_max_output_mb) + " MB");
  }
  return result.output_tail;
}

nlohmann::json NumberOrNull(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

// The id events, and with a script the scripted events' starts and ends (rows scripted_start /
// scripted_end naming the event in a last column, scripted_event, that only runs with a script have).
std::string FormatEventsCsv(const metrics::IdTimeline& timeline, const std::vector<FrameRecord>& frames,
                            const std::vector<EventOutcome>& scripted, bool with_script) {
  std::string out =
      "frame,time_s,phase,event,gt_id,previous_tracker_id,tracker_id,recovered,absent_frames,settled_tracker_id,"
      "settled_recovered,near_entry_exit" +
      std::string(with_script ? ",scripted_event" : "") + "\n";
  struct Row {
    int frame;
    int order;
    std::string text;
  };
  std::vector<Row> rows;
  for (const metrics::IdEvent& e : timeline.events) {
    const FrameRecord& f = frames[static_cast<size_t>(e.frame - 1)];
    const bool reappearance = e.kind == metrics::IdEventKind::kReappearance;
    char line[256];
    std::snprintf(line, sizeof(line), "%d,%.2f,%s,%s,%d,%d,%d,%d,%d,%d,%d,%d%s\n", e.frame, f.time_s, f.phase.c_str(),
                  metrics::IdEventName(e.kind).c_str(), e.gt_id, e.previous_tracker_id, e.tracker_id,
                  reappearance && e.recovered ? 1 : 0, e.absent_frames, reappearance ? e.settled_tracker_id : -1,
                  reappearance && e.settled_recovered ? 1 : 0, e.near_entry_exit ? 1 : 0, with_script ? "," : "");
    rows.push_back({e.frame, 1, line});
  }
  for (const EventOutcome& e : scripted) {
    for (const auto& [frame, what] : {std::pair{e.start_frame, "scripted_start"}, std::pair{e.end_frame, "scripted_end"}}) {
      if (frame <= 0) continue;
      const FrameRecord& f = frames[static_cast<size_t>(frame - 1)];
      char line[256];
      std::snprintf(line, sizeof(line), "%d,%.2f,%s,%s,%d,-1,-1,0,0,-1,0,0,%s\n", frame, f.time_s, f.phase.c_str(), what,
                    e.people.empty() ? 0 : e.people.front(), e.name.c_str());
      rows.push_back({frame, std::string(what) == "scripted_start" ? 0 : 2, line});
    }
  }
  std::stable_sort(rows.begin(), rows.end(),
                   [](const Row& a, const Row& b) { return std::tie(a.frame, a.order) < std::tie(b.frame, b.order); });
  for (const Row& row : rows) out += row.text;
  return out;
}

std::vector<head_control::HeadTrack> HeadTracksOf(const std::vector<dataset::MotRow>& rows) {
  std::vector<head_control::HeadTrack> out;
  for (const dataset::MotRow& row : rows) {
    const tracker::Tlwh box = tracker::FromMotRow(row);
    out.push_back({row.id, box.left, box.top, box.width, box.height, row.confidence});
  }
  return out;
}

// The tracker id that covers the VIP in this frame (IoU >= kHeadMatchIou, the largest), or 0.
int VipTrackId(const FrameRecord& record, const std::vector<dataset::MotRow>& rows, int vip) {
  for (const auto& [track, person] : MatchFrame(record, rows)) {
    if (person == vip) return track;
  }
  return 0;
}

}  // namespace

RunPaths RunPaths::Of(const fs::path& dir, const std::string& name) {
  RunPaths p;
  p.dir = dir;
  p.sequence_dir = dir / "gt" / (std::string(kBenchmark) + "-" + kSplit) / name;
  p.input_dir = dir / "tracker_input" / name;
  return p;
}

namespace {

// What any run of a scenario needs, with a report or without: a valid scenario whose detections
// come from the generated tour.
void CheckScenarioRunnable(const Scenario& scenario) {
  scenario.ValidateOrThrow();
  if (scenario.tracking.detector.config->ReadsSequenceFiles()) {
    throw InputError("run: detector.source " + scenario.tracking.detector.name +
                     " reads a sequence's files; a generated tour has none (use a source that detects, such as sim or hog)");
  }
  if (scenario.tracking.boxes != tracker::TrackedBoxes::kWholeBody) {
    throw InputError(std::string("run: tracker.boxes ") + NamesOf(scenario.tracking.boxes).Name(scenario.tracking.boxes) +
                     ": a scenario's criteria score whole-body tracks; track head-shoulders with tgrsim track or an "
                     "experiment (scored against gt_hs.txt)");
  }
}

}  // namespace

void CheckRunInput(const Scenario& scenario, const RunOptions& options) {
  CheckScenarioRunnable(scenario);
  if (!options.tracker_output.empty() && !options.tracker_command.empty()) {
    throw InputError("run: give a tracker output or a tracker command, not both");
  }
  if (!options.tracker_output.empty() && !fs::is_regular_file(options.tracker_output)) {
    throw InputError(options.tracker_output.string() + ": no such tracker output file");
  }
  CheckReplaceableFolder(options.report_dir, {"metrics.json", "scenario.yaml"}, "tgrsim run report");
}

GeneratedRun GenerateAndTrack(const Scenario& scenario, const RunOptions& options, const RunPaths& paths) {
  const bool external = options.External();
  const double fps = scenario.world.frame_rate_hz;
  const double min_visibility = scenario.output.min_visibility;
  const tracker::SequenceContext context{scenario.camera.width_px, scenario.camera.height_px, fps};
  std::error_code error;
  // external trackers read frames and detections from a sequence folder of their own
  if (external) fs::create_directories(paths.input_dir / "img1", error);
  if (external) fs::create_directories(paths.input_dir / "det", error);

  GeneratedRun run;
  std::unique_ptr<tracker::SequenceTracker> tracker;
  if (!external) tracker = std::make_unique<tracker::SequenceTracker>(scenario.tracking, context);
  // an external tracker gets the scenario's detections
  const std::unique_ptr<tracker::DetectionSource> detector = scenario.tracking.detector.config->Make(context);
  const bool colour = external || options.video || (tracker && tracker->NeedsImages());
  SequenceGenerator generator(scenario, colour);
  // closed loop: the head controller sees each frame's tracks and steers the head for the next
  std::unique_ptr<head_control::HeadController> head;
  if (scenario.head.ClosedLoop()) {
    if (external) {
      throw InputError("head.controller " + scenario.head.controller.name +
                       " steers the head from the tracker's output frame by frame, but an external tracker runs after the "
                       "sequence is generated: use a built-in tracker, or head.controller scripted");
    }
    const double kRad = std::numbers::pi / 180.0;
    head = scenario.head.controller.config->Make(
        {scenario.camera, scenario.world.robot.pan_limit_deg * kRad, scenario.world.robot.tilt_limit_deg * kRad, fps});
    generator.EnableHeadControl(scenario.head.accel_dps2);
  }
  const int vip = scenario.head.Vip();
  int vip_track_id = 0;
  {
    OverlayVideo overlay(paths.dir / "overlay.mp4", fps, options);
    OrderedWorker worker;  // after what its tasks use: it stops first
    double report_s = 0.0;
    while (generator.Next()) {
      const FrameRecord& record = generator.frame();
      run.frames.push_back(record);
      const std::vector<tracker::TruthBox> truth = DetectorTruth(record, min_visibility);
      cv::Mat bgr;
      if (colour) cv::cvtColor(generator.images().color_rgb, bgr, cv::COLOR_RGB2BGR);
      if (tracker) {
        std::vector<dataset::MotRow> rows = tracker->Step(record.frame, truth, bgr);
        if (options.video) {
          const Stopwatch draw;
          worker.Push([&overlay, frame = bgr, record, rows, min_visibility] {  // bgr is this frame's own
            overlay.Write(frame, record, rows, min_visibility);
          });
          report_s += draw.Seconds();
        }
        if (head) {
          if (vip > 0 && vip_track_id == 0) vip_track_id = VipTrackId(record, rows, vip);
          head_control::HeadInput input;
          input.frame = record.frame;
          input.time_s = record.time_s;
          input.phase = record.phase;
          input.at_stop = AtStop(record);
          input.pan_rad = record.pan_rad;
          input.tilt_rad = record.tilt_rad;
          input.tracks = HeadTracksOf(rows);
          input.vip_track_id = vip_track_id;
          const std::optional<head_control::HeadTarget> target = head->Step(input);
          if (target) generator.CommandHead(target->pan_rad, target->tilt_rad);
          run.head_log.push_back(
              {record.frame, target ? target->followed_id : 0, target ? target->pan_rad : 0.0, target ? target->tilt_rad : 0.0});
        }
        run.tracks.insert(run.tracks.end(), rows.begin(), rows.end());
      } else {
        const Stopwatch write;
        const tracker::FrameDetections d = detector->Detect({record.frame, truth, bgr});
        AppendDetectionRows(record.frame, d.wb, d.wb_confidence, &run.det_wb);
        AppendDetectionRows(record.frame, d.hs, d.hs_confidence, &run.det_hs);
        char name[32];
        std::snprintf(name, sizeof(name), "%06d.jpg", record.frame);
        worker.Push([path = paths.input_dir / "img1" / name, bgr]() {
          if (!cv::imwrite(path.string(), bgr, {cv::IMWRITE_JPEG_QUALITY, 95}))
            throw InputError(path.string() + ": cannot be written");
        });
        run.timings.external_s += write.Seconds();
      }
      if (options.progress) options.progress(static_cast<int>(run.frames.size()), record.time_s, record.phase);
    }
    const Stopwatch wait;
    worker.Finish();
    overlay.Close();
    report_s += wait.Seconds();
    run.timings.report_s += report_s;
  }
  if (run.frames.empty()) throw InputError("scenario '" + scenario.name + "': the sequence has no frames");
  if (tracker) {
    const tracker::TrackingReport& r = tracker->Report();
    run.timings.detect_s = r.detect_s;
    run.timings.embed_s = r.embed_s;
    run.timings.track_s = r.track_s;
  }
  run.script_records = generator.world().script_records();
  run.timings.frames = static_cast<int>(run.frames.size());
  run.timings.simulate_s = generator.simulate_s();
  run.timings.render_s = generator.render_s();
  run.timings.ground_truth_s = generator.ground_truth_s();
  return run;
}

GroundTruthLayout WriteGroundTruthLayout(const Scenario& scenario, const std::vector<FrameRecord>& frames,
                                         const RunPaths& paths) {
  const double min_visibility = scenario.output.min_visibility;
  std::error_code error;
  fs::create_directories(paths.sequence_dir / "gt", error);
  if (error) throw InputError(paths.dir.string() + ": cannot create folders (" + error.message() + ")");
  GroundTruthLayout layout;
  layout.gt = GroundTruthRows(frames, GtBox::kWholeBody, min_visibility);
  WriteFileAtomically(paths.sequence_dir / "gt" / "gt.txt",
                      dataset::FormatMotText(layout.gt, dataset::MotFileKind::kGroundTruth));
  WriteFileAtomically(
      paths.sequence_dir / "gt" / "gt_hs.txt",
      dataset::FormatMotText(GroundTruthRows(frames, GtBox::kHeadShoulder, min_visibility), dataset::MotFileKind::kGroundTruth));
  dataset::SeqInfo& info = layout.info;
  info.name = scenario.name;
  info.seq_length = static_cast<int>(frames.size());
  info.frame_rate = scenario.world.frame_rate_hz;
  info.image_width_px = scenario.camera.width_px;
  info.image_height_px = scenario.camera.height_px;
  info.image_ext = ".jpg";
  WriteFileAtomically(paths.sequence_dir / "seqinfo.ini", dataset::FormatSeqInfo(info));
  fs::create_directories(paths.dir / "gt" / "seqmaps", error);
  WriteFileAtomically(paths.dir / "gt" / "seqmaps" / (std::string(kBenchmark) + "-" + kSplit + ".txt"),
                      "name\n" + scenario.name + "\n");
  return layout;
}

std::vector<dataset::MotRow> RunExternalTracker(const Scenario& scenario, const RunOptions& options, const GeneratedRun& run,
                                                const dataset::SeqInfo& info, const RunPaths& paths, RunTimings* timings) {
  const Stopwatch stopwatch;
  fs::path output = options.tracker_output;
  if (!options.tracker_command.empty()) {
    WriteFileAtomically(paths.input_dir / "seqinfo.ini", dataset::FormatSeqInfo(info));
    WriteFileAtomically(paths.input_dir / "det" / "det_wb.txt",
                        dataset::FormatMotText(run.det_wb, dataset::MotFileKind::kDetection));
    WriteFileAtomically(paths.input_dir / "det" / "det_hs.txt",
                        dataset::FormatMotText(run.det_hs, dataset::MotFileKind::kDetection));
    output = paths.dir / "tracker_input" / (scenario.name + ".txt");
    const std::string printed = RunTrackerCommand(options.tracker_command, scenario, paths.input_dir, output);
    WriteFileAtomically(paths.dir / "tracker_log.txt", printed);
  }
  std::vector<dataset::MotRow> tracks = dataset::ReadMotFile(output, dataset::MotFileKind::kTracker, info.seq_length);
  timings->external_s += stopwatch.Seconds();
  if (options.video) {
    const Stopwatch draw;
    std::vector<std::vector<dataset::MotRow>> by_frame(static_cast<size_t>(info.seq_length) + 1);
    for (const dataset::MotRow& row : tracks) by_frame[static_cast<size_t>(row.frame_index)].push_back(row);
    OverlayVideo overlay(paths.dir / "overlay.mp4", scenario.world.frame_rate_hz, options);
    for (const FrameRecord& record : run.frames) {
      char name[32];
      std::snprintf(name, sizeof(name), "%06d.jpg", record.frame);
      cv::Mat bgr = cv::imread((paths.input_dir / "img1" / name).string(), cv::IMREAD_COLOR);
      overlay.Write(bgr, record, by_frame[static_cast<size_t>(record.frame)], scenario.output.min_visibility);
    }
    overlay.Close();
    timings->report_s += draw.Seconds();
  }
  std::error_code error;
  fs::remove_all(paths.dir / "tracker_input", error);  // the frames are large; the report keeps the tracker's rows
  return tracks;
}

RunScores ScoreRun(const std::vector<dataset::MotRow>& gt, const std::vector<dataset::MotRow>& tracks, int seq_length,
                   const metrics::IdEventConfig& events, const std::string& tracker_label) {
  RunScores out;
  const metrics::EvalSequence prepared = metrics::PrepareSequence(gt, tracks, seq_length, {}, "gt.txt", tracker_label);
  const metrics::SequenceScores scores = metrics::ScoreSequence(prepared, {});
  for (const metrics::FieldGroup& group : metrics::SummaryFields(scores)) {
    for (const metrics::NamedValue& field : group.fields) out.figures[field.name] = field.value;
  }
  out.timeline = metrics::ComputeIdTimeline(prepared, events);
  const metrics::IdTimeline& t = out.timeline;
  out.figures["REAPPEARANCES"] = t.reappearances;
  out.figures["REAPPEAR_SAME_ID"] = t.ReappearSameIdShare();
  out.figures["LOST_TRACKS"] = t.lost;
  out.figures["EVENT_IDSW"] = t.id_switches;
  out.figures["REAPPEAR_SAME_ID_1S"] = t.ReappearSettledSameIdShare();
  out.figures["ENTRY_EXIT_IDSW"] = t.id_switches_near_entry_exit;
  out.figures["SETTLED_IDSW"] = t.id_switches - t.id_switches_near_entry_exit;
  return out;
}

std::string FormatMetricsJson(const Scenario& scenario, const RunResult& result) {
  nlohmann::json json;
  json["scenario"] = scenario.name;
  json["tracker"] = result.tracker_name;
  json["passed"] = result.passed;
  json["outcome"] = NamesOf(result.outcome).Name(result.outcome);
  json["frames"] = result.timings.frames;
  nlohmann::json criteria = nlohmann::json::array();
  for (const Verdict& v : result.verdicts) {
    nlohmann::json c = {{"criterion", v.criterion.Text()},
                        {"value", NumberOrNull(v.value)},
                        {"passed", v.passed},
                        {"status", NamesOf(v.status).Name(v.status)},
                        {"first_frame", v.first_frame},
                        {"last_frame", v.last_frame},
                        {"frames_judged", v.frames_judged}};
    if (v.criterion.OnEvent()) {
      c["margin_s"] = NumberOrNull(v.margin_s);
      c["detail"] = v.detail;
    }
    criteria.push_back(c);
  }
  json["criteria"] = criteria;
  nlohmann::json events = nlohmann::json::array();
  for (const EventOutcome& e : result.events) {
    events.push_back({{"event", e.name},
                      {"action", sim::NamesOf(e.kind).Name(e.kind)},
                      {"line", e.line},
                      {"people", e.people},
                      {"start_frame", e.start_frame},
                      {"end_frame", e.end_frame},
                      {"window_first_frame", e.hold_first},
                      {"window_last_frame", e.hold_last},
                      {"realised", e.realised},
                      {"finding", e.finding},
                      {"premise_slack", NumberOrNull(e.premise_slack)}});
  }
  json["events"] = events;
  if (scenario.head.given) {
    const HeadReport& h = result.head;
    nlohmann::json head = {{"controller", scenario.head.controller.name}, {"closed_loop", scenario.head.ClosedLoop()}};
    if (h.vip > 0) {
      head["vip"] = h.vip;
      head["vip_track_id"] = h.vip_track_id;
      head["vip_track_frame"] = h.vip_track_frame;
      head["wrong_person_frame"] = h.wrong_frame;
      head["wrong_person"] = h.wrong_person;
    }
    json["head"] = head;
  }
  nlohmann::json figures;
  for (const auto& [name, value] : result.figures) figures[name] = NumberOrNull(value);
  json["metrics"] = figures;
  const RunTimings& t = result.timings;
  json["timings_s"] = {
      {"total", t.total_s},   {"simulate", t.simulate_s}, {"render", t.render_s}, {"ground_truth", t.ground_truth_s},
      {"detect", t.detect_s}, {"embed", t.embed_s},       {"track", t.track_s},   {"external_tracker", t.external_s},
      {"score", t.score_s},   {"report", t.report_s}};
  json["fps"] = t.frames / std::max(t.total_s, 1e-9);
  return json.dump(2) + "\n";
}

void WriteReportImages(const Scenario& scenario, const RunResult& result, const std::vector<FrameRecord>& frames,
                       const RunPaths& paths) {
  std::vector<std::string> phases;
  for (const FrameRecord& f : frames) phases.push_back(f.phase);
  std::vector<TimelineMark> marks;
  std::vector<HallPlace> places;
  for (const EventOutcome& e : result.events) {
    marks.push_back(
        {e.name, e.people, e.start_frame, e.end_frame > 0 ? e.end_frame : static_cast<int>(frames.size()), e.realised});
    for (const Eigen::Vector2d& p : e.places_W) places.push_back({e.name, p, e.realised});
  }
  HeadRow head;
  if (result.head.vip_track_frame > 0) {
    head.person = result.head.followed_person;
    head.vip = result.head.vip;
    if (result.head.wrong_frame > 0) {
      marks.push_back(
          {"head on P" + std::to_string(result.head.wrong_person), {0}, result.head.wrong_frame, result.head.wrong_frame, true});
    }
  }
  const cv::Mat timeline =
      DrawIdTimeline(result.timeline, phases, scenario.world.frame_rate_hz,
                     scenario.name + ": tracker " + result.tracker_name + " - id per ground-truth person", marks, head);
  if (!cv::imwrite((paths.dir / "id_timeline.png").string(), timeline)) {
    throw InputError((paths.dir / "id_timeline.png").string() + ": cannot be written");
  }
  if (!scenario.world.script.Empty()) {
    const cv::Mat hall =
        DrawHallPaths(scenario.world.hall, frames, places,
                      scenario.name + ": paths from the ground truth (thick: in the camera's view), scripted places");
    if (!cv::imwrite((paths.dir / "paths.png").string(), hall)) {
      throw InputError((paths.dir / "paths.png").string() + ": cannot be written");
    }
  }
  WriteFileAtomically(paths.dir / "events.csv",
                      FormatEventsCsv(result.timeline, frames, result.events, !scenario.world.script.Empty()));
  WriteFileAtomically(paths.dir / "scenario.yaml", FormatScenarioYaml(scenario));
}

const NameTable<RunOutcome>& NamesOf(RunOutcome) {
  static const NameTable<RunOutcome> kNames = {
      {RunOutcome::kPassed, "passed"}, {RunOutcome::kFailed, "failed"}, {RunOutcome::kNotRealised, "not_realised"}};
  return kNames;
}

void JudgeRun(const Scenario& scenario, const GeneratedRun& run, RunResult* result) {
  const double fps = scenario.world.frame_rate_hz;
  result->events = CheckEvents(scenario.world.script, run.script_records, run.frames, scenario.world.group_size,
                               scenario.output.min_visibility);
  const std::vector<Verdict> figures = Judge(scenario.pass, result->figures);
  const std::vector<Verdict> events = JudgeEvents(scenario.pass, result->events, result->timeline, fps,
                                                  scenario.events.grace_s + scenario.events.settle_s, scenario.world.group_size);
  // in the scenario's order
  result->verdicts.clear();
  size_t next_figure = 0;
  size_t next_event = 0;
  for (const Criterion& c : scenario.pass) {
    Verdict v = c.OnEvent() ? events[next_event++] : figures[next_figure++];
    if (!c.OnEvent()) {
      v.first_frame = 1;
      v.last_frame = static_cast<int>(run.frames.size());
      v.frames_judged = v.last_frame;
    }
    result->verdicts.push_back(v);
  }
  bool failed = false;
  bool unrealised = false;
  for (const Verdict& v : result->verdicts) {
    failed = failed || v.status == Verdict::Status::kFail;
    unrealised = unrealised || v.status == Verdict::Status::kInconclusive || v.status == Verdict::Status::kNotJudged;
  }
  for (const EventOutcome& e : result->events) unrealised = unrealised || !e.realised;
  result->outcome = failed ? RunOutcome::kFailed : unrealised ? RunOutcome::kNotRealised : RunOutcome::kPassed;
  result->passed = result->outcome == RunOutcome::kPassed;
}

namespace {

// Steps 3 and 4 of a run, shared by RunScenario and RunInMemory: the fingerprints, the scores, the
// head figures, the verdicts.
void ScoreAndJudge(const Scenario& scenario, const GeneratedRun& run, const std::vector<dataset::MotRow>& gt,
                   const std::vector<dataset::MotRow>& tracks, const std::string& tracker_label, RunResult* result) {
  const double min_visibility = scenario.output.min_visibility;
  result->ground_truth_hash =
      Fingerprint(dataset::FormatMotText(gt, dataset::MotFileKind::kGroundTruth) +
                  dataset::FormatMotText(GroundTruthRows(run.frames, GtBox::kHeadShoulder, min_visibility),
                                         dataset::MotFileKind::kGroundTruth));
  result->tracks_hash = Fingerprint(dataset::FormatMotText(tracks, dataset::MotFileKind::kTracker));
  result->replay_differs = scenario.replay.Given() && (result->ground_truth_hash != scenario.replay.ground_truth_hash ||
                                                       result->tracks_hash != scenario.replay.tracks_hash);
  RunScores scores = ScoreRun(gt, tracks, static_cast<int>(run.frames.size()),
                              scenario.events.InFrames(scenario.world.frame_rate_hz), tracker_label);
  result->figures = std::move(scores.figures);
  result->timeline = std::move(scores.timeline);
  if (scenario.head.given) {
    result->head = ComputeHeadReport(run.frames, tracks, run.head_log, scenario.world.group_size, scenario.head.Vip(),
                                     scenario.world.frame_rate_hz);
    for (const auto& [name, value] : result->head.figures) result->figures[name] = value;
  }
  JudgeRun(scenario, run, result);
}

}  // namespace

RunResult RunInMemory(const Scenario& scenario, const RunOptions& options) {
  const Stopwatch start;
  if (options.External()) throw InputError("a run in memory takes a built-in tracker, not an external one");
  CheckScenarioRunnable(scenario);
  RunOptions quiet = options;
  quiet.video = false;
  const GeneratedRun run = GenerateAndTrack(scenario, quiet, RunPaths{});
  RunResult result;
  result.tracker_name = scenario.tracking.tracker.name;
  result.timings = run.timings;
  const Stopwatch score;
  ScoreAndJudge(scenario, run, GroundTruthRows(run.frames, GtBox::kWholeBody, scenario.output.min_visibility), run.tracks,
                result.tracker_name, &result);
  result.timings.score_s = score.Seconds();
  result.timings.total_s = start.Seconds();
  return result;
}

RunResult RunScenario(const Scenario& scenario, const RunOptions& options) {
  const Stopwatch start;
  CheckRunInput(scenario, options);
  StagedFolder folder(options.report_dir);
  const RunPaths paths = RunPaths::Of(folder.path(), scenario.name);

  // 1. generate and track (or collect the external tracker's input)
  GeneratedRun run = GenerateAndTrack(scenario, options, paths);
  RunResult result;
  result.tracker_name = options.External() ? "external" : scenario.tracking.tracker.name;
  result.timings = run.timings;
  // 2. the ground truth in TrackEval's layout, and the tracker's output beside it
  const GroundTruthLayout layout = WriteGroundTruthLayout(scenario, run.frames, paths);
  const std::vector<dataset::MotRow> tracks =
      options.External() ? RunExternalTracker(scenario, options, run, layout.info, paths, &result.timings)
                         : std::move(run.tracks);
  const fs::path tracker_data = paths.dir / "trackers" / (std::string(kBenchmark) + "-" + kSplit) / result.tracker_name / "data";
  std::error_code error;
  fs::create_directories(tracker_data, error);
  WriteFileAtomically(tracker_data / (scenario.name + ".txt"), dataset::FormatMotText(tracks, dataset::MotFileKind::kTracker));
  // 3. score, 4. judge
  const Stopwatch score;
  // a message about a row names the file it came from
  const std::string tracker_label = !options.tracker_output.empty() ? options.tracker_output.string()
                                    : options.External() ? "output of tracker command '" + options.tracker_command + "'"
                                                         : result.tracker_name;
  ScoreAndJudge(scenario, run, layout.gt, tracks, tracker_label, &result);
  result.timings.score_s = score.Seconds();
  // 5. the report
  const Stopwatch files;
  WriteReportImages(scenario, result, run.frames, paths);
  result.timings.report_s += files.Seconds();
  result.timings.total_s = start.Seconds();
  WriteFileAtomically(paths.dir / "metrics.json", FormatMetricsJson(scenario, result));
  WriteFileAtomically(paths.dir / "summary.txt", FormatRunSummary(scenario, result));
  folder.Commit();
  return result;
}

std::string FormatRunSummary(const Scenario& scenario, const RunResult& result) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof(line), "Scenario %s, tracker %s, %d frames\n", scenario.name.c_str(), result.tracker_name.c_str(),
                result.timings.frames);
  out += line;
  auto figure = [&](const char* name) {
    const auto it = result.figures.find(name);
    return it == result.figures.end() ? std::nan("") : it->second;
  };
  std::snprintf(line, sizeof(line), "  %-9s %-9s %-9s %-9s %-9s %-6s %-6s %-13s %-13s %-9s %-6s\n", "HOTA", "TGR_HOTA", "MOTA",
                "IDF1", "AssA", "IDSW", "Frag", "re-id back", "held at 1 s", "IDSW e/x", "lost");
  out += line;
  std::snprintf(line, sizeof(line),
                "  %-9.3f %-9.3f %-9.3f %-9.3f %-9.3f %-6.0f %-6.0f %3.0f of %-6.0f %3.0f of %-6.0f %-9.0f %-6.0f\n",
                figure("HOTA"), figure("TGR_HOTA"), figure("MOTA"), figure("IDF1"), figure("AssA"), figure("IDSW"),
                figure("Frag"), static_cast<double>(result.timeline.reappearances_recovered), figure("REAPPEARANCES"),
                static_cast<double>(result.timeline.reappearances_settled_recovered), figure("REAPPEARANCES"),
                figure("ENTRY_EXIT_IDSW"), figure("LOST_TRACKS"));
  out += line;
  if (scenario.head.given) {
    const HeadReport& h = result.head;
    std::snprintf(line, sizeof(line),
                  "  Head %s: GROUP_IN_VIEW %.3f, GROUP_IN_FIELD %.3f, members in view %.2f, REACQUIRE_S %.2f\n",
                  scenario.head.controller.name.c_str(), figure("GROUP_IN_VIEW"), figure("GROUP_IN_FIELD"),
                  figure("GROUP_MEMBERS_IN_VIEW"), figure("REACQUIRE_S"));
    out += line;
    if (h.vip > 0) {
      std::snprintf(line, sizeof(line),
                    "  VIP P%d: VIP_ID_KEPT %.3f, VIP_IN_VIEW %.3f, VIP_CENTRED %.3f, followed someone else %.3f\n", h.vip,
                    figure("VIP_ID_KEPT"), figure("VIP_IN_VIEW"), figure("VIP_CENTRED"), figure("VIP_FOLLOWED_OTHER"));
      out += line;
      if (h.vip_track_frame == 0) {
        out += "    the VIP was never tracked: the head followed no one\n";
      } else {
        std::snprintf(line, sizeof(line), "    the head follows tracker id %d from frame %d (the VIP's id then)\n",
                      h.vip_track_id, h.vip_track_frame);
        out += line;
      }
      if (h.wrong_frame > 0) {
        const double t = result.head.wrong_frame > 0 ? (h.wrong_frame - 1) / scenario.world.frame_rate_hz : 0.0;
        std::snprintf(line, sizeof(line),
                      "    WRONG PERSON: from frame %d (%.2f s) tracker id %d is on P%d, and the head follows them\n",
                      h.wrong_frame, t, h.vip_track_id, h.wrong_person);
        out += line;
      }
    }
  }
  if (!result.events.empty()) out += "  Scripted events (premises checked on the ground truth):\n";
  const int window =
      static_cast<int>(std::lround((scenario.events.grace_s + scenario.events.settle_s) * scenario.world.frame_rate_hz));
  for (const EventOutcome& e : result.events) {
    std::string people;
    for (int id : e.people) people += (people.empty() ? "P" : ",P") + std::to_string(id);
    std::snprintf(line, sizeof(line), "    EVENT %s (%s%s%s, frames %d-%d) %s: %s", e.name.c_str(),
                  sim::NamesOf(e.kind).Name(e.kind), people.empty() ? "" : " ", people.c_str(), e.start_frame, e.end_frame,
                  e.realised ? "REALISED" : "NOT REALISED", e.finding.c_str());
    out += line;
    if (e.realised) out += "; ids " + IdsAround(e, result.timeline, window);
    out += "\n";
  }
  for (const Verdict& v : result.verdicts) {
    const char* status = NamesOf(v.status).Name(v.status);
    if (v.criterion.OnEvent()) {
      std::snprintf(line, sizeof(line), "  %s  %-28s frames %d-%d, %d judged, margin %s s; %s\n", status,
                    v.criterion.Text().c_str(), v.first_frame, v.last_frame, v.frames_judged,
                    std::isnan(v.margin_s) ? "n/a" : ShortestText(std::round(v.margin_s * 100) / 100).c_str(), v.detail.c_str());
    } else {
      std::snprintf(line, sizeof(line), "  %s  %-28s measured %s\n", status, v.criterion.Text().c_str(),
                    std::isnan(v.value) ? "n/a" : ShortestText(std::round(v.value * 1e4) / 1e4).c_str());
    }
    out += line;
  }
  if (scenario.replay.Given()) {
    std::snprintf(line, sizeof(line), "  REPLAY %s: ground truth %s (recorded %s), tracks %s (recorded %s)\n",
                  result.replay_differs ? "DIFFERS" : "reproduced", result.ground_truth_hash.c_str(),
                  scenario.replay.ground_truth_hash.c_str(), result.tracks_hash.c_str(), scenario.replay.tracks_hash.c_str());
    out += line;
  }
  const char* verdict = result.outcome == RunOutcome::kPassed ? "PASSED"
                        : result.outcome == RunOutcome::kFailed
                            ? "FAILED"
                            : "NOT REALISED (a scripted event did not happen, or a criterion judged nothing)";
  std::snprintf(line, sizeof(line), "%s: %s\n", scenario.name.c_str(),
                result.verdicts.empty() && result.events.empty() ? "no criteria (passes)" : verdict);
  out += line;
  return out;
}

}  // namespace tgrsim::harness
