#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <vector>

#include "harness/scenario.h"
#include "harness/sequence_files.h"
#include "sim/fisheye_renderer.h"
#include "sim/ground_truth.h"
#include "sim/world.h"

namespace tgrsim::harness {

// Returns the world config a scenario's sequence is generated from: the scenario's, validated
// (Scenario::ValidateOrThrow), with the camera's field of view handed to the script (its view
// triggers and places).
sim::WorldConfig SequenceWorldConfig(const Scenario& scenario);

// Advances a world built from SequenceWorldConfig to the scenario's next sequence frame, as
// SequenceGenerator::Next does: with frames_done 0 the world's start is the first frame, otherwise
// one StepFrame. Returns false when the tour is over or the scenario's duration is reached; throws
// InputError when the tour runs past an hour (sim::kMaxTourSeconds).
bool StepToNextFrame(const Scenario& scenario, int frames_done, sim::World& world);

// Runs a scenario's world frame by frame: steps the tour, renders the fisheye view and measures the
// ground truth. Owns the world, the renderer and the extractor.
class SequenceGenerator {
 public:
  // Validates the scenario, builds the world, the renderer and the extractor. With colour false
  // only the range and instance images are rendered (ground truth only).
  SequenceGenerator(const Scenario& scenario, bool colour);

  // Produces the next frame (the first call: frame 1 at time 0); false when the tour is over or
  // the scenario's duration is reached. Throws InputError when a tour runs past an hour. With
  // measure false the frame is only simulated: nothing is rendered, frame().people is empty and
  // images() keeps the last rendered frame's images.
  bool Next(bool measure = true);

  // Closed loop: hands the head to CommandHead's targets from the next frame on (sim::World).
  void EnableHeadControl(double accel_dps2) { world_.EnableHeadControl(accel_dps2); }
  void CommandHead(double pan_rad, double tilt_rad) { world_.CommandHead(pan_rad, tilt_rad); }

  // The current frame's record and images (after Next() returned true).
  const FrameRecord& frame() const { return frame_; }
  const sim::FisheyeImages& images() const { return images_; }
  const sim::World& world() const { return world_; }
  const Scenario& scenario() const { return scenario_; }

  // Seconds spent so far in each stage.
  double simulate_s() const { return simulate_s_; }
  double render_s() const { return render_s_; }
  double ground_truth_s() const { return ground_truth_s_; }

 private:
  Scenario scenario_;
  bool colour_{true};
  sim::World world_;
  camera_model::CameraModel camera_;
  sim::FisheyeRenderer renderer_;
  sim::GroundTruthExtractor extractor_;
  std::vector<char> person_geoms_;  // the extractor's: ids are rendered only where people can be
  FrameRecord frame_;
  sim::FisheyeImages images_;
  int frames_done_{0};
  double simulate_s_{0.0};
  double render_s_{0.0};
  double ground_truth_s_{0.0};
};

// What WriteSequence writes besides the ground truth.
struct WriteOptions {
  bool images{true};    // img1/ (false: ground truth only, nothing rendered in colour)
  bool overlay{false};  // overlay.mp4 with boxes and ids (needs images)
  bool video{false};    // video.mp4 of the frames (needs images)
  // Called after every frame with (frames done, tour time, tour length when known or 0).
  std::function<void(int, double)> progress;
  // Called with the staging folder once every file is in it, just before it is moved into place:
  // what it writes there (a dataset's manifest) appears with the sequence or not at all.
  std::function<void(const std::filesystem::path&)> before_commit;
};

// Figures of one WriteSequence run.
struct WriteReport {
  int frames{0};
  double total_s{0.0};
  double simulate_s{0.0};
  double render_s{0.0};
  double ground_truth_s{0.0};
  double write_wait_s{0.0};  // time the main thread waited for the image writer
};

// Generates a scenario's sequence into a MOTChallenge / TGRDB sequence folder (layout in
// docs/sequences.md), written into a staging folder and moved into place when complete. An existing
// folder is replaced only when it is a tgrsim sequence (or empty); anything else is refused.
WriteReport WriteSequence(const Scenario& scenario, const std::filesystem::path& out, const WriteOptions& options);

}  // namespace tgrsim::harness
