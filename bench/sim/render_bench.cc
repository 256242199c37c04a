// Fisheye rendering speed on the test room (scenes/test_room.xml), side by side in one process:
//   FisheyeRgb:          1024 x 1024 fisheye colour (front + 4 half faces of W = 512, one remap)
//   FisheyeRgbInstance:  the same plus the instance (segmentation) pass and id decoding
//   FisheyeAll:          colour, range and instance
//   PinholeRgb:          one pinhole colour render with as many pixels (1024 x 1024)
//   FisheyeRgb/face256:  colour from W = 256 faces (cheaper, blurrier)
#include <benchmark/benchmark.h>

#include "sim/fisheye_renderer.h"
#include "sim/frames.h"
#include "sim/mujoco_model.h"

namespace {

using tgrsim::sim::FisheyeRenderer;
using tgrsim::sim::RenderOutputs;

Eigen::Isometry3d CameraPose() {
  const Eigen::Matrix3d R_WC = tgrsim::sim::ForwardLookingOpticalRotation();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_WC;
  X_WC.translation() = Eigen::Vector3d(-0.4, 0.3, 1.3);
  return X_WC;
}

// One model and renderer per face size for the whole run: OSMesa allows one current context per thread.
struct Fixture {
  explicit Fixture(int face_size_px)
      : model(tgrsim::sim::LoadModelFromFile(TGRSIM_SCENES_DIR "/test_room.xml")),
        data(tgrsim::sim::MakeData(*model)),
        renderer(*model, tgrsim::camera_model::DefaultFisheye(1024, 1024, 180.0), tgrsim::sim::RendererConfig{face_size_px}) {}
  tgrsim::sim::ModelPtr model;
  tgrsim::sim::DataPtr data;
  FisheyeRenderer renderer;
};

Fixture& Shared(int face_size_px) {
  static Fixture* f512 = nullptr;
  static Fixture* f256 = nullptr;
  Fixture*& slot = face_size_px == 512 ? f512 : f256;
  // contexts are switched by recreating: keep one alive at a time
  if (slot == nullptr) {
    delete (face_size_px == 512 ? f256 : f512);
    (face_size_px == 512 ? f256 : f512) = nullptr;
    slot = new Fixture(face_size_px);
  }
  return *slot;
}

void Fisheye(benchmark::State& state, RenderOutputs outputs, int face_size_px) {
  Fixture& f = Shared(face_size_px);
  for (auto _ : state) {
    auto images = f.renderer.Render(*f.data, CameraPose(), outputs);
    benchmark::DoNotOptimize(images);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void Pinhole(benchmark::State& state) {
  Fixture& f = Shared(512);
  for (auto _ : state) {
    auto image = f.renderer.RenderPinhole(*f.data, CameraPose(), 90.0, 1024, 1024);
    benchmark::DoNotOptimize(image);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(Fisheye, FisheyeRgb, RenderOutputs{true, false, false}, 512)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Pinhole)->Name("PinholeRgb")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Fisheye, FisheyeRgbInstance, RenderOutputs{true, false, true}, 512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Fisheye, FisheyeAll, RenderOutputs{true, true, true}, 512)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Fisheye, FisheyeInstanceOnly, RenderOutputs{false, false, true}, 512)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(Fisheye, FisheyeRgb_face256, RenderOutputs{true, false, false}, 256)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
