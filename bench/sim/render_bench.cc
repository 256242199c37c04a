// Fisheye rendering speed on the test room (scenes/test_room.xml), side by side in one process:
//   FisheyeRgb:          1024 x 1024 fisheye colour (front + 4 half faces of W = 512, one remap)
//   FisheyeRgbInstance:  the same plus the instance (segmentation) pass and id decoding
//   FisheyeAll:          colour, range and instance
//   PinholeRgb:          one pinhole colour render with as many pixels (1024 x 1024)
//   FisheyeRgb/face256:  colour from W = 256 faces (cheaper, blurrier)
//   Tour*:               the tour world (hall, robot, six people), 1024 x 1024 from W = 512 faces,
//                        colour + range + instance as `tgrsim generate` renders them, with the group in
//                        view (greeting, 6 s in) and out of view (following the robot, transit to E1),
//                        each with per-face culling (the default) and with every geom drawn in every face
//   TourProfile*:        the tour frame's render split into its stages (RenderProfile)
//   AtlasRead*:          one 1024 x 768 read of the off-screen buffer: MuJoCo's (RGB bytes, float
//                        depth) against the renderer's (RGBA bytes, packed depth; sim/offscreen_read.h)
//   Startup:             what a generating process pays before its frames: the tour renderer and
//                        the ground-truth extractor made, and the first frame rendered
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "sim/fisheye_renderer.h"
#include "sim/frames.h"
#include "sim/ground_truth.h"
#include "sim/mujoco_model.h"
#include "sim/offscreen_read.h"
#include "sim/osmesa_context.h"
#include "sim/world.h"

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

// The tour world stepped to a moment of the default tour, with its renderer; one alive at a time.
struct TourFixture {
  explicit TourFixture(bool group_in_view) : world(Config()) {
    while (true) {
      world.StepFrame();
      const tgrsim::sim::TourState& s = world.tour();
      if (group_in_view && s.time_s >= 6.0) break;
      if (!group_in_view && s.phase == tgrsim::sim::TourPhase::kTransit && s.stop == 1 && !s.leaving) {
        if (++transit_frames >= 100) break;  // 4 s into the transit: the group walks behind the robot
      }
    }
    const tgrsim::camera_model::CameraModel camera(tgrsim::camera_model::DefaultFisheye(1024, 1024, 180.0));
    renderer = std::make_unique<FisheyeRenderer>(world.model(), camera.intrinsics(), tgrsim::sim::RendererConfig{512});
    person_geoms = tgrsim::sim::GroundTruthExtractor(world.model(), camera, tgrsim::sim::GroundTruthConfig{}).PersonGeomMask();
  }
  static tgrsim::sim::WorldConfig Config() {
    tgrsim::sim::WorldConfig config;
    config.group_size = 6;
    return config;
  }
  tgrsim::sim::World world;
  int transit_frames{0};
  std::unique_ptr<FisheyeRenderer> renderer;
  std::vector<char> person_geoms;  // the generator's geom mask (RenderOutputs::ids_near_geoms)
};

// A MuJoCo context of its own on the test room, one colour frame drawn into a 1024 x 768 buffer.
struct ReadFixture {
  ReadFixture() : model(tgrsim::sim::LoadModelFromFile(TGRSIM_SCENES_DIR "/test_room.xml")) {
    model->vis.global.offwidth = kWidthPx;
    model->vis.global.offheight = kHeightPx;
    model->vis.quality.offsamples = 0;
    data = tgrsim::sim::MakeData(*model);
    mj_forward(model.get(), data.get());
    mjv_defaultOption(&option);
    mjv_defaultCamera(&camera);
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
    mjv_makeScene(model.get(), &scene, 200);
    mjr_makeContext(model.get(), &context, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &context);
    mjv_updateScene(model.get(), data.get(), &option, nullptr, &camera, mjCAT_ALL, &scene);
    mjr_render(kRect, &scene, &context);
  }
  ~ReadFixture() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
  static constexpr int kWidthPx = 1024;
  static constexpr int kHeightPx = 768;
  static constexpr mjrRect kRect{0, 0, kWidthPx, kHeightPx};
  tgrsim::sim::OsMesaContext gl;  // current before MuJoCo's context is made
  tgrsim::sim::ModelPtr model;
  tgrsim::sim::DataPtr data;
  mjvOption option{};
  mjvCamera camera{};
  mjvScene scene{};
  mjrContext context{};
};

// OSMesa makes one context current per thread, so one renderer is alive at a time: asking for
// another fixture releases the one before.
std::unique_ptr<Fixture> room_fixture;
std::unique_ptr<TourFixture> tour_fixture;
std::unique_ptr<ReadFixture> read_fixture;
int room_face_size_px = 0;
bool tour_in_view = false;

Fixture& Shared(int face_size_px) {
  if (!room_fixture || room_face_size_px != face_size_px) {
    read_fixture.reset();
    tour_fixture.reset();
    room_fixture.reset();
    room_fixture = std::make_unique<Fixture>(face_size_px);
    room_face_size_px = face_size_px;
  }
  return *room_fixture;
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

TourFixture& SharedTour(bool group_in_view) {
  if (!tour_fixture || tour_in_view != group_in_view) {
    read_fixture.reset();
    room_fixture.reset();
    tour_fixture.reset();
    tour_fixture = std::make_unique<TourFixture>(group_in_view);
    tour_in_view = group_in_view;
  }
  return *tour_fixture;
}

// How a tour frame is rendered: the default, and the earlier ways side by side in one process.
enum class TourMode {
  kGenerator,  // as the sequence generator asks: no body ids, ids only into the faces people reach
  kDefault,    // per-face culling, the segmentation pass on a second thread
  kOneThread,  // per-face culling, both passes on the calling thread (before the parallel passes)
  kEveryGeom,  // every geom in every face, both passes on the calling thread (before culling)
};

void Tour(benchmark::State& state, bool group_in_view, TourMode mode) {
  TourFixture& f = SharedTour(group_in_view);
  f.renderer->SetCullPerFace(mode != TourMode::kEveryGeom);
  f.renderer->SetParallelPasses(mode == TourMode::kDefault || mode == TourMode::kGenerator);
  tgrsim::sim::FisheyeImages images;
  RenderOutputs outputs;
  if (mode == TourMode::kGenerator) outputs = RenderOutputs{true, true, true, false, &f.person_geoms};
  // the first frame of a mode may start the segmentation pass's thread and compile shaders: not timed
  f.renderer->RenderInto(f.world.data(), f.world.CameraPose(), outputs, images);
  for (auto _ : state) {
    f.renderer->RenderInto(f.world.data(), f.world.CameraPose(), outputs, images);
    benchmark::DoNotOptimize(images);
  }
  const FisheyeRenderer::DrawCounts counts = f.renderer->last_draw_counts();
  f.renderer->SetCullPerFace(true);
  f.renderer->SetParallelPasses(true);
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["geom_draws"] = static_cast<double>(counts.drawn);
  state.counters["geom_draws_all"] = static_cast<double>(counts.all);
}

BENCHMARK_CAPTURE(Tour, TourGroupInView_generator, true, TourMode::kGenerator)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Tour, TourGroupOutOfView_generator, false, TourMode::kGenerator)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Tour, TourGroupInView, true, TourMode::kDefault)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Tour, TourGroupInView_oneThread, true, TourMode::kOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Tour, TourGroupInView_everyGeom, true, TourMode::kEveryGeom)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Tour, TourGroupOutOfView, false, TourMode::kDefault)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Tour, TourGroupOutOfView_oneThread, false, TourMode::kOneThread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(Tour, TourGroupOutOfView_everyGeom, false, TourMode::kEveryGeom)->Unit(benchmark::kMillisecond)->UseRealTime();

// The tour frame's render split into its stages (RenderProfile: each stage waits for the GL work it
// queued), mean milliseconds per frame as counters; both passes on one thread, so that the stages
// do not overlap and add up to the frame. _generator: the outputs the sequence generator asks for.
void TourProfile(benchmark::State& state, bool group_in_view, bool generator) {
  TourFixture& f = SharedTour(group_in_view);
  f.renderer->SetParallelPasses(false);
  f.renderer->SetProfiling(true);
  tgrsim::sim::FisheyeImages images;
  std::map<std::string, double> sum_ms;
  const RenderOutputs outputs = generator ? RenderOutputs{true, true, true, false, &f.person_geoms} : RenderOutputs{};
  for (auto _ : state) {
    f.renderer->RenderInto(f.world.data(), f.world.CameraPose(), outputs, images);
    benchmark::DoNotOptimize(images);
    const tgrsim::sim::RenderProfile& p = f.renderer->last_profile();
    sum_ms["update_scene"] += p.update_scene_ms;
    sum_ms["cull"] += p.cull_ms;
    for (size_t k = 0; k < p.colour_draw_ms.size(); ++k) sum_ms["colour_face" + std::to_string(k)] += p.colour_draw_ms[k];
    sum_ms["colour_read"] += p.colour_read_ms;
    for (size_t k = 0; k < p.segment_draw_ms.size(); ++k) sum_ms["segment_face" + std::to_string(k)] += p.segment_draw_ms[k];
    sum_ms["segment_read"] += p.segment_read_ms;
    sum_ms["remap"] += p.remap_ms;
    sum_ms["decode"] += p.decode_ms;
    sum_ms["sum"] += p.total_ms();
  }
  f.renderer->SetProfiling(false);
  f.renderer->SetParallelPasses(true);
  for (const auto& [stage, ms] : sum_ms) state.counters[stage] = ms / static_cast<double>(state.iterations());
}

BENCHMARK_CAPTURE(TourProfile, TourGroupInView_stages, true, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(TourProfile, TourGroupOutOfView_stages, false, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(TourProfile, TourGroupInView_generator_stages, true, true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(TourProfile, TourGroupOutOfView_generator_stages, false, true)->Unit(benchmark::kMillisecond)->UseRealTime();

// One whole-buffer read, MuJoCo's way (mjr_readPixels: RGB bytes and float depth, which Mesa
// converts pixel by pixel) or the renderer's (RGBA bytes and packed 24-bit depth, which it copies).
void AtlasRead(benchmark::State& state, bool mujocos) {
  if (!read_fixture) {
    room_fixture.reset();
    tour_fixture.reset();
    read_fixture = std::make_unique<ReadFixture>();
  }
  ReadFixture& f = *read_fixture;
  const size_t n = static_cast<size_t>(ReadFixture::kWidthPx) * ReadFixture::kHeightPx;
  std::vector<unsigned char> colour(4 * n);
  std::vector<float> depth(n);
  std::vector<uint32_t> packed(n);
  for (auto _ : state) {
    if (mujocos) {
      mjr_readPixels(colour.data(), depth.data(), ReadFixture::kRect, &f.context);
    } else {
      tgrsim::sim::ReadOffscreenRgba(ReadFixture::kRect, f.context, colour.data());
      tgrsim::sim::ReadOffscreenDepthStencil(ReadFixture::kRect, f.context, packed.data());
    }
    benchmark::DoNotOptimize(colour.data());
  }
}

BENCHMARK_CAPTURE(AtlasRead, AtlasRead_mujoco_rgb_float, true)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(AtlasRead, AtlasRead_rgba_packed, false)->Unit(benchmark::kMillisecond)->UseRealTime();

// A generating process's start: the tour renderer (both GL contexts, the tables) and the extractor
// made, then the first frame rendered as the generator asks (its shaders compiled on first use).
void Startup(benchmark::State& state) {
  room_fixture.reset();
  tour_fixture.reset();
  read_fixture.reset();
  tgrsim::sim::World world(TourFixture::Config());
  const tgrsim::camera_model::CameraModel camera(tgrsim::camera_model::DefaultFisheye(1024, 1024, 180.0));
  for (auto _ : state) {
    FisheyeRenderer renderer(world.model(), camera.intrinsics(), tgrsim::sim::RendererConfig{512});
    const tgrsim::sim::GroundTruthExtractor extractor(world.model(), camera, tgrsim::sim::GroundTruthConfig{});
    const std::vector<char> person_geoms = extractor.PersonGeomMask();
    const tgrsim::sim::FisheyeImages images =
        renderer.Render(world.data(), world.CameraPose(), RenderOutputs{true, true, true, false, &person_geoms});
    benchmark::DoNotOptimize(images);
  }
}

BENCHMARK(Startup)->Name("Startup")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace

BENCHMARK_MAIN();
