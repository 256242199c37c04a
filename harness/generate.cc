#include "harness/generate.h"

#include <cerrno>
#include <chrono>
#include <cstring>
#include <numbers>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/input_error.h"
#include "common/ordered_worker.h"
#include "common/staged_folder.h"
#include "common/stopwatch.h"
#include "dataset/seqinfo.h"
#include "harness/report_images.h"

namespace tgrsim::harness {
namespace fs = std::filesystem;

namespace {

// The scenario, validated, with the world SequenceWorldConfig makes of it.
Scenario Prepared(const Scenario& scenario) {
  Scenario out = scenario;
  out.world = SequenceWorldConfig(scenario);
  return out;
}

// Encodes and writes frames (and videos) on a thread of its own, in order, so that JPEG encoding
// overlaps the next frame's simulation and rendering.
class FrameWriter {
 public:
  struct Job {
    int frame{0};
    cv::Mat rgb;
    cv::Mat overlay_bgr;  // empty unless an overlay video is written
  };

  FrameWriter(const fs::path& folder, const Scenario& scenario, const WriteOptions& options)
      : folder_(folder), scenario_(scenario), options_(options) {}

  // Queues a frame; waits while the queue is full. Rethrows a writer error.
  void Push(Job job) {
    worker_.Push([this, job = std::move(job)] { Write(job); });
  }

  // Waits for every queued frame, closes the videos; rethrows a writer error.
  void Finish() {
    worker_.Finish();
    video_.release();
    overlay_.release();
  }

 private:
  void Write(const Job& job) {
    cv::Mat bgr;
    cv::cvtColor(job.rgb, bgr, cv::COLOR_RGB2BGR);
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.%s", job.frame, std::string(ImageExtension(scenario_.output.image_format)).c_str());
    const fs::path path = folder_ / "img1" / name;
    std::vector<int> params;
    if (scenario_.output.image_format == ImageFormat::kJpeg) {
      params = {cv::IMWRITE_JPEG_QUALITY, scenario_.output.jpeg_quality};
    } else {
      params = {cv::IMWRITE_PNG_COMPRESSION, 1};
    }
    errno = 0;
    if (!cv::imwrite(path.string(), bgr, params)) {
      throw InputError(path.string() + ": cannot be written" +
                       (errno != 0 ? " (" + std::string(std::strerror(errno)) + ")" : ""));
    }
    if (options_.video) Append(video_, "video.mp4", bgr);
    if (!job.overlay_bgr.empty()) Append(overlay_, "overlay.mp4", job.overlay_bgr);
  }

  void Append(cv::VideoWriter& writer, const char* file, const cv::Mat& bgr) {
    if (!writer.isOpened()) {
      const fs::path path = folder_ / file;
      writer.open(path.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), scenario_.world.frame_rate_hz, bgr.size());
      if (!writer.isOpened()) throw InputError(path.string() + ": OpenCV cannot open an MPEG-4 video writer");
    }
    writer.write(bgr);
  }

  fs::path folder_;
  const Scenario& scenario_;
  WriteOptions options_;
  cv::VideoWriter video_;
  cv::VideoWriter overlay_;
  OrderedWorker worker_;  // last: its thread stops before the writers it uses go
};

}  // namespace

sim::WorldConfig SequenceWorldConfig(const Scenario& scenario) {
  scenario.ValidateOrThrow();
  sim::WorldConfig world = scenario.world;
  world.script.view_half_angle_rad = 0.5 * std::min(scenario.camera.fov_deg, 180.0) * std::numbers::pi / 180.0;
  return world;
}

bool StepToNextFrame(const Scenario& scenario, int frames_done, sim::World& world) {
  if (frames_done > 0) {
    if (world.Finished()) return false;
    world.StepFrame();
    if (world.Finished()) return false;
  }
  const sim::TourState& tour = world.tour();
  if (scenario.duration_s > 0.0 && tour.time_s >= scenario.duration_s - 1e-9) return false;
  if (tour.time_s > sim::kMaxTourSeconds) {
    throw InputError("scenario '" + scenario.name + "': the tour did not finish within " + ShortestText(sim::kMaxTourSeconds) +
                     " s (is the group able to follow the robot?)");
  }
  return true;
}

SequenceGenerator::SequenceGenerator(const Scenario& scenario, bool colour)
    : scenario_(Prepared(scenario)),
      colour_(colour),
      world_(scenario_.world),
      camera_(scenario_.camera),
      renderer_(world_.model(), scenario_.camera, scenario_.renderer),
      extractor_(world_.model(), camera_, scenario_.ground_truth),
      person_geoms_(extractor_.PersonGeomMask()) {}

bool SequenceGenerator::Next(bool measure) {
  {
    const Stopwatch stopwatch;
    const bool more = StepToNextFrame(scenario_, frames_done_, world_);
    simulate_s_ += stopwatch.Seconds();
    if (!more) return false;
  }
  const sim::TourState& tour = world_.tour();
  const Eigen::Isometry3d X_WC = world_.CameraPose();
  Stopwatch stopwatch;
  if (measure) renderer_.RenderInto(world_.data(), X_WC, {colour_, true, true, false, &person_geoms_}, images_);
  render_s_ += stopwatch.Lap();
  frame_.frame = ++frames_done_;
  frame_.time_s = tour.time_s;
  frame_.phase = sim::PhaseLabel(tour, scenario_.world.hall);
  frame_.X_WC = X_WC;
  frame_.base_p_W = tour.p_W;
  frame_.base_heading_rad = tour.heading_rad;
  frame_.pan_rad = tour.pan_rad;
  frame_.tilt_rad = tour.tilt_rad;
  if (measure) {
    frame_.people = extractor_.Extract(world_.data(), X_WC, images_.geom_id, images_.range_m);
  } else {
    frame_.people.clear();
  }
  ground_truth_s_ += stopwatch.Lap();
  return true;
}

WriteReport WriteSequence(const Scenario& scenario, const fs::path& out, const WriteOptions& options) {
  const Stopwatch start;
  scenario.ValidateOrThrow();
  if ((options.overlay || options.video) && !options.images) {
    throw InputError("generate: videos need the images (drop --no-images)");
  }
  CheckReplaceableFolder(out, {"seqinfo.ini", "scenario.yaml"}, "tgrsim sequence");
  StagedFolder folder(out);
  std::error_code error;
  fs::create_directories(folder.path() / "gt", error);
  if (options.images) fs::create_directories(folder.path() / "img1", error);
  if (error) throw InputError(out.string() + ": cannot create folders (" + error.message() + ")");

  SequenceGenerator generator(scenario, options.images);
  std::vector<FrameRecord> frames;
  WriteReport report;
  {
    std::unique_ptr<FrameWriter> writer;
    if (options.images) writer = std::make_unique<FrameWriter>(folder.path(), generator.scenario(), options);
    while (generator.Next()) {
      frames.push_back(generator.frame());
      if (writer) {
        FrameWriter::Job job;
        job.frame = generator.frame().frame;
        job.rgb = generator.images().color_rgb.clone();
        if (options.overlay) {
          cv::cvtColor(job.rgb, job.overlay_bgr, cv::COLOR_RGB2BGR);
          DrawGroundTruth(job.overlay_bgr, generator.frame(), scenario.output.min_visibility);
        }
        const Stopwatch wait;
        writer->Push(std::move(job));
        report.write_wait_s += wait.Seconds();
      }
      if (options.progress) options.progress(static_cast<int>(frames.size()), generator.frame().time_s);
    }
    if (writer) {
      const Stopwatch wait;
      writer->Finish();
      report.write_wait_s += wait.Seconds();
    }
  }
  if (frames.empty()) throw InputError("scenario '" + scenario.name + "': the sequence has no frames");

  const fs::path& dir = folder.path();
  const double min_visibility = scenario.output.min_visibility;
  const std::string gt_body =
      dataset::FormatMotText(GroundTruthRows(frames, GtBox::kWholeBody, min_visibility), dataset::MotFileKind::kGroundTruth);
  WriteFileAtomically(dir / "gt" / "gt.txt", gt_body);
  WriteFileAtomically(dir / "gt" / "gt_body.txt", gt_body);
  WriteFileAtomically(
      dir / "gt" / "gt_hs.txt",
      dataset::FormatMotText(GroundTruthRows(frames, GtBox::kHeadShoulder, min_visibility), dataset::MotFileKind::kGroundTruth));
  WriteFileAtomically(dir / "gt" / "ground_truth.csv", FormatTruthCsv(frames));
  WriteFileAtomically(dir / "gt" / "frames.csv", FormatFramesCsv(frames));
  dataset::SeqInfo info;
  info.name = out.filename().empty() ? out.parent_path().filename().string() : out.filename().string();
  info.seq_length = static_cast<int>(frames.size());
  info.frame_rate = scenario.world.frame_rate_hz;
  info.image_width_px = scenario.camera.width_px;
  info.image_height_px = scenario.camera.height_px;
  info.image_ext = "." + std::string(ImageExtension(scenario.output.image_format));
  WriteFileAtomically(dir / "seqinfo.ini", dataset::FormatSeqInfo(info));
  WriteFileAtomically(dir / "camera.yaml", camera_model::FormatCameraYaml(scenario.camera));
  WriteFileAtomically(dir / "scenario.yaml", FormatScenarioYaml(scenario));
  if (options.before_commit) options.before_commit(dir);
  folder.Commit();

  report.frames = static_cast<int>(frames.size());
  report.simulate_s = generator.simulate_s();
  report.render_s = generator.render_s();
  report.ground_truth_s = generator.ground_truth_s();
  report.total_s = start.Seconds();
  return report;
}

}  // namespace tgrsim::harness
