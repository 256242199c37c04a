// Speed of `tgrsim generate` on the default tour (scenarios/tour_default.yaml, 1024 x 1024, 6 people),
// side by side in one process:
//   SimulateOnly:        the world alone (tour, crowd, gait, kinematics), no rendering
//   RenderOnly/*:        the renderer alone on the world's frames as the generator asks (colour + ids +
//                        range, or ids + range; ids only into the faces people reach), group in view
//                        (2 s into the greeting) or out of view (4 s into the first transit); colour:
//                        the colour pass alone (what the frame costs with a free segmentation pass)
//   Generate/images:     the whole pipeline writing a sequence folder with JPEG frames (20 s of tour:
//                        the greeting; images_60s: also the first transit and stop)
//   Generate/gt_only:    the same without images (ids and range rendered, no colour)
// With TGRSIM_BENCH_FULL=1 also the whole tour both ways (FullTour/*), about 3 minutes of video each.
// fps counters are frames per second of wall time; peak_rss_MiB is the process's peak so far.
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "harness/generate.h"
#include "harness/scenario.h"
#include "sim/ground_truth.h"
#include "sim/tour.h"

namespace {

namespace fs = std::filesystem;
using tgrsim::harness::Scenario;

Scenario DefaultTour(double duration_s) {
  Scenario scenario = tgrsim::harness::ReadScenarioFile(TGRSIM_SCENARIOS_DIR "/tour_default.yaml");
  scenario.duration_s = duration_s;
  return scenario;
}

double PeakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void SimulateOnly(benchmark::State& state) {
  const Scenario scenario = DefaultTour(20.0);
  int frames = 0;
  for (auto _ : state) {
    tgrsim::sim::World world(scenario.world);
    for (int k = 0; k < 500; ++k) world.StepFrame();
    frames += 500;
  }
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
}

void RenderOnly(benchmark::State& state, bool colour, bool ids, bool group_in_view) {
  const Scenario scenario = DefaultTour(20.0);
  tgrsim::sim::World world(scenario.world);
  tgrsim::sim::FisheyeRenderer renderer(world.model(), scenario.camera, scenario.renderer);
  const std::vector<char> people =
      tgrsim::sim::GroundTruthExtractor(world.model(), tgrsim::camera_model::CameraModel(scenario.camera), scenario.ground_truth)
          .PersonGeomMask();
  tgrsim::sim::FisheyeImages images;
  for (int k = 0; k < 50; ++k) world.StepFrame();  // the group gathered in view
  for (int transit_frames = 0; !group_in_view && transit_frames < 100;) {
    world.StepFrame();
    const tgrsim::sim::TourState& s = world.tour();
    if (s.phase == tgrsim::sim::TourPhase::kTransit && s.stop == 1 && !s.leaving) ++transit_frames;
  }
  // the first frame starts the segmentation pass's thread and compiles its shaders: not timed
  const tgrsim::sim::RenderOutputs outputs{colour, ids, ids, false, &people};
  renderer.RenderInto(world.data(), world.CameraPose(), outputs, images);
  for (auto _ : state) {
    renderer.RenderInto(world.data(), world.CameraPose(), outputs, images);
    benchmark::DoNotOptimize(images);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void Generate(benchmark::State& state, bool images, double duration_s) {
  const Scenario scenario = DefaultTour(duration_s);
  const fs::path out = fs::temp_directory_path() / "tgrsim_generate_bench";
  tgrsim::harness::WriteReport report;
  int frames = 0;
  for (auto _ : state) {
    tgrsim::harness::WriteOptions options;
    options.images = images;
    report = tgrsim::harness::WriteSequence(scenario, out, options);
    frames += report.frames;
  }
  std::error_code error;
  fs::remove_all(out, error);
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["frames"] = report.frames;
  state.counters["simulate_s"] = report.simulate_s;
  state.counters["render_s"] = report.render_s;
  state.counters["ground_truth_s"] = report.ground_truth_s;
  state.counters["write_wait_s"] = report.write_wait_s;
  state.counters["peak_rss_MiB"] = PeakRssMiB();
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("SimulateOnly", SimulateOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
  for (const bool in_view : {true, false}) {
    const std::string where = in_view ? "" : "_out_of_view";
    benchmark::RegisterBenchmark(("RenderOnly/colour_ids_range" + where).c_str(), RenderOnly, true, true, in_view)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("RenderOnly/ids_range" + where).c_str(), RenderOnly, false, true, in_view)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("RenderOnly/colour" + where).c_str(), RenderOnly, true, false, in_view)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark("Generate/images", Generate, true, 20.0)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
  benchmark::RegisterBenchmark("Generate/images_60s", Generate, true, 60.0)
      ->Unit(benchmark::kSecond)
      ->UseRealTime()
      ->Iterations(1);
  benchmark::RegisterBenchmark("Generate/gt_only", Generate, false, 20.0)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
  const char* full = std::getenv("TGRSIM_BENCH_FULL");
  if (full != nullptr && std::string(full) == "1") {
    benchmark::RegisterBenchmark("FullTour/gt_only", Generate, false, 0.0)
        ->Unit(benchmark::kSecond)
        ->UseRealTime()
        ->Iterations(1);
    benchmark::RegisterBenchmark("FullTour/images", Generate, true, 0.0)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
