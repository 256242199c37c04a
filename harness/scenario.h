#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "camera_model/camera_intrinsics.h"
#include "harness/criteria.h"
#include "harness/event_config.h"
#include "head_control/registry.h"
#include "metrics/id_events.h"
#include "sim/fisheye_renderer.h"
#include "sim/ground_truth.h"
#include "sim/world.h"
#include "tracker/sequence_tracking.h"

namespace tgrsim::harness {

// Image formats a sequence's img1/ can hold.
enum class ImageFormat { kJpeg, kPng };

// "jpg", "png".
const NameTable<ImageFormat>& NamesOf(ImageFormat);

// "jpg", "png".
const NameTable<ImageFormat>& NamesOf(ImageFormat);

// What a generated sequence folder contains.
struct OutputConfig {
  ImageFormat image_format{ImageFormat::kJpeg};
  int jpeg_quality{95};
  double min_visibility{0.1};  // gt.txt's consider flag is set when visibility >= this
  bool video{false};           // video.mp4 of the frames
  bool overlay{false};         // overlay.mp4 with ground-truth boxes and ids drawn

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// Section `head`: what steers the robot's head (docs/scenarios.md). A scenario without the section
// runs the tour's own head and reports what it always did; with it (even `controller: scripted`)
// the run reports the head figures (GROUP_IN_VIEW, ...).
struct HeadSection {
  bool given{false};  // the scenario has a head section
  head_control::HeadControllerSpec controller{head_control::MakeHeadControllerSpec("scripted")};
  double accel_dps2{120.0};  // closed loop: the head's acceleration limit (its rate: tour.head_rate_dps)

  bool ClosedLoop() const { return controller.config->ClosedLoop(); }
  int Vip() const { return controller.config->Vip(); }
  // Throws InputError naming a bad value (a VIP outside the group, ...).
  void ValidateOrThrow(int group_size) const;
};

// Section `replay`: the fingerprints a run of this scenario must reproduce (docs/scenarios.md,
// "Replays"). `tgrsim search` writes it into every failure it keeps; `tgrsim run` compares and exits
// 5 when either differs.
struct ReplaySection {
  std::string ground_truth_hash;  // Fingerprint of gt.txt and gt_hs.txt as written (16 hex digits)
  std::string tracks_hash;        // Fingerprint of the tracker's output file as written

  bool Given() const { return !ground_truth_hash.empty() || !tracks_hash.empty(); }
  // Throws InputError unless both or neither are given, each 16 hex digits.
  void ValidateOrThrow() const;
};

// One scenario: the world of one tour round, the camera and renderer, what is written, and (for
// `tgrsim run`) the tracker under test, its detections and the criteria it must pass.
struct Scenario {
  std::string name{"tour"};
  double duration_s{0.0};  // 0: the whole tour; otherwise the sequence stops after this long
  sim::WorldConfig world;
  camera_model::CameraIntrinsics camera{camera_model::DefaultFisheye()};
  sim::RendererConfig renderer;
  sim::GroundTruthConfig ground_truth;
  OutputConfig output;
  tracker::TrackingOptions tracking;  // sections detector, embedder, tracker
  std::vector<Criterion> pass;        // all must hold for the run to pass
  EventConfig events;
  HeadSection head;
  ReplaySection replay;
  bool long_run{false};  // key `long`: a full-length run, ctest label `full` as well
  // Tracking flags of a weakened tracker the scenario must catch (`tgrsim run ... FLAGS` exits 1):
  // ctest's scenario_weakened.<name>, label weakened (docs/scenarios.md). Not used by the run itself.
  std::string weakened;
  int timeout_s{900};  // ctest's timeout for the scenario's test
  // `tgrsim run --tracker-command`: the command's process group is ended after this long, and a
  // file it writes may not reach this size (a larger write fails; a larger output is refused).
  double tracker_timeout_s{1800.0};
  int tracker_max_output_mb{256};

  int64_t TrackerMaxOutputBytes() const { return int64_t{tracker_max_output_mb} << 20; }

  // Throws InputError naming the first bad value (dotted key names, as in the YAML file).
  void ValidateOrThrow() const;
};

// Reads a scenario YAML file (schema: docs/scenarios.md). Every key is optional and defaults to the
// values above; unknown or repeated keys, wrong types and invalid values throw InputError naming the
// file, the line and the key.
Scenario ReadScenarioFile(const std::filesystem::path& path);

// Parses scenario YAML text; file_label names it in messages.
Scenario ParseScenarioYaml(std::string_view text, std::string_view file_label);

// Parses the YAML text of the scenario file `path` (its text, or a changed copy of it): as
// ParseScenarioYaml, with paths the file names relative to itself (an ONNX model) taken from
// the file's folder, as ReadScenarioFile takes them.
Scenario ParseScenarioYamlOfFile(std::string_view text, std::string_view file_label, const std::filesystem::path& path);

// Returns the scenario as YAML with every value spelled out (the "scenario as run" beside each
// generated sequence); ParseScenarioYaml reads it back to the same scenario.
std::string FormatScenarioYaml(const Scenario& scenario);

// Returns "jpg" or "png".
std::string_view ImageExtension(ImageFormat format);

}  // namespace tgrsim::harness
