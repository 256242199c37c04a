// Per-frame association time of the trackers, side by side in one process: 6 people walking, one
// detection each per frame, 1024-d features (TGRMPT's fused [f_wb, f_hs] size), galleries full
// (TGRMPT 50, DeepSORT 100) after a warm-up. Also the built-in descriptor on one crop, 12 crops
// one after another (the baseline) and as one batch over OpenCV's threads, and the whole tracker
// (simulated detector, crops, built-in descriptor, pairing, TGRMPT) on a rendered tour frame with 6
// people, each with a wb and an hs box; the learned detector beside the simulated one.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "tracker/appearance.h"
#include "tracker/byte_tracker.h"
#include "tracker/deep_sort_tracker.h"
#include "tracker/learned_detector.h"
#include "tracker/simulated_detector.h"
#include "tracker/onnx_embedder.h"
#include "tracker/sequence_tracking.h"

namespace {

using tgrsim::tracker::Detection;

std::vector<std::vector<Detection>> Frames(int frames, int dimension) {
  std::mt19937_64 rng(7);
  std::normal_distribution<float> noise(0.0f, 1.0f);
  std::vector<Eigen::VectorXf> identity(6);
  for (Eigen::VectorXf& f : identity) {
    f.resize(dimension);
    for (int k = 0; k < dimension; ++k) f[k] = noise(rng);
  }
  std::vector<std::vector<Detection>> out(static_cast<size_t>(frames));
  for (int t = 0; t < frames; ++t) {
    for (int p = 0; p < 6; ++p) {
      Detection d;
      d.box = {100.0 + 130.0 * p + 0.5 * (t % 40), 300.0, 60.0, 180.0};
      d.confidence = 0.9;
      d.feature = identity[static_cast<size_t>(p)];
      for (int k = 0; k < dimension; ++k) d.feature[k] += 0.3f * noise(rng);
      out[static_cast<size_t>(t)].push_back(d);
    }
  }
  return out;
}

void DeepSortFamily(benchmark::State& state, tgrsim::tracker::DeepSortConfig config) {
  const auto frames = Frames(400, 1024);
  tgrsim::tracker::DeepSortTracker tracker(config);
  for (int t = 0; t < 200; ++t) tracker.Update(frames[static_cast<size_t>(t)]);  // galleries full
  size_t t = 200;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.Update(frames[t]));
    t = t + 1 < frames.size() ? t + 1 : 200;
  }
}

void ByteTrack(benchmark::State& state) {
  const auto frames = Frames(400, 1);
  tgrsim::tracker::ByteTracker tracker(tgrsim::tracker::ByteTrackConfig{});
  for (int t = 0; t < 200; ++t) tracker.Update(frames[static_cast<size_t>(t)]);
  size_t t = 200;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.Update(frames[t]));
    t = t + 1 < frames.size() ? t + 1 : 200;
  }
}

void BuiltinDescriptor(benchmark::State& state) {
  cv::Mat crop(180, 60, CV_8UC3);
  cv::randu(crop, 0, 255);
  const tgrsim::tracker::BuiltinEmbedder embedder;
  for (auto _ : state) benchmark::DoNotOptimize(embedder.Embed(crop));
}

std::vector<cv::Mat> TwelveCrops() {
  std::vector<cv::Mat> crops;
  std::mt19937_64 rng(3);
  for (int k = 0; k < 12; ++k) {
    cv::Mat crop(k % 2 == 0 ? 300 : 80, k % 2 == 0 ? 100 : 70, CV_8UC3);
    cv::randu(crop, 0, 255);
    crops.push_back(crop);
  }
  return crops;
}

void BuiltinDescriptor12CropsOneByOne(benchmark::State& state) {
  const std::vector<cv::Mat> crops = TwelveCrops();
  const tgrsim::tracker::BuiltinEmbedder embedder;
  for (auto _ : state) {
    for (const cv::Mat& crop : crops) benchmark::DoNotOptimize(embedder.Embed(crop));
  }
}

void BuiltinDescriptor12CropsBatch(benchmark::State& state) {
  const std::vector<cv::Mat> crops = TwelveCrops();
  const tgrsim::tracker::BuiltinEmbedder embedder;
  for (auto _ : state) benchmark::DoNotOptimize(embedder.EmbedBatch(crops));
}

// A frame's crops through the shipped learned models (6 wb + 6 hs crops, one batch per part, as
// SequenceTracker does), side by side with the built-in descriptor on the same crops.
void Learned12Crops(benchmark::State& state) {
  const std::vector<cv::Mat> crops = TwelveCrops();
  std::vector<cv::Mat> wb, hs;
  for (size_t k = 0; k < crops.size(); ++k) (k % 2 == 0 ? wb : hs).push_back(crops[k]);
  const tgrsim::tracker::OnnxEmbedder wb_model(tgrsim::tracker::ShippedWholeBodyModel());
  const tgrsim::tracker::OnnxEmbedder hs_model(tgrsim::tracker::ShippedHeadShoulderModel());
  cv::setNumThreads(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(wb_model.EmbedBatch(wb));
    benchmark::DoNotOptimize(hs_model.EmbedBatch(hs));
  }
  cv::setNumThreads(-1);
}

void Builtin12CropsThreads(benchmark::State& state) {
  const std::vector<cv::Mat> crops = TwelveCrops();
  const tgrsim::tracker::BuiltinEmbedder embedder;
  cv::setNumThreads(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(embedder.EmbedBatch(crops));
  cv::setNumThreads(-1);
}

// tests/data/hog's rendered tour frame (1024 x 1024) and the ground truth of its 6 people, with
// head-shoulder boxes the top 30% of each body box.
bool HogFixture(cv::Mat* frame, std::vector<tgrsim::tracker::TruthBox>* truth) {
  const std::string dir = std::string(TGRSIM_TEST_DATA_DIR) + "/hog/";
  *frame = cv::imread(dir + "tour_default_frame100.jpg", cv::IMREAD_COLOR);
  std::ifstream in(dir + "tour_default_frame100_gt.txt");
  std::string line;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream f(line);
    double fr, id, x, y, w, h;
    f >> fr >> id >> x >> y >> w >> h;
    truth->push_back({static_cast<int>(id), {x - 1, y - 1, w, h}, {x - 1 + 0.15 * w, y - 1, 0.7 * w, 0.3 * h}, 1.0, 1.0});
  }
  return !frame->empty() && truth->size() == 6;
}

// Detection sources side by side on one frame: the learned detector (models/detector.onnx, or
// TGRSIM_DETECTOR_MODEL) on the frame at 512 x 512 (a dataset's size) and at 1024 x 1024 (the
// tours': resized first), at 1 and 2 OpenCV threads; the simulated detector on the same people.
void LearnedDetector(benchmark::State& state) {
  cv::Mat frame;
  std::vector<tgrsim::tracker::TruthBox> truth;
  if (!HogFixture(&frame, &truth)) {
    state.SkipWithError("tests/data/hog fixture missing");
    return;
  }
  if (state.range(0) == 512) cv::resize(frame, frame, cv::Size(512, 512), 0, 0, cv::INTER_AREA);
  tgrsim::tracker::LearnedDetectorConfig config;
  if (const char* model = std::getenv("TGRSIM_DETECTOR_MODEL")) config.model = model;
  if (!std::filesystem::is_regular_file(config.model)) {
    state.SkipWithError("no detector model (models/detector.onnx or TGRSIM_DETECTOR_MODEL)");
    return;
  }
  cv::setNumThreads(static_cast<int>(state.range(1)));
  const tgrsim::tracker::LearnedDetector detector(config);
  for (int k = 0; k < 3; ++k) detector.Detect(frame);  // warm-up
  size_t boxes = 0;
  for (auto _ : state) {
    const tgrsim::tracker::FrameDetections d = detector.Detect(frame);
    boxes = d.wb.size() + d.hs.size();
    benchmark::DoNotOptimize(boxes);
  }
  state.counters["boxes"] = static_cast<double>(boxes);
  cv::setNumThreads(-1);
}

void SimulatedDetector(benchmark::State& state) {
  cv::Mat frame;
  std::vector<tgrsim::tracker::TruthBox> truth;
  if (!HogFixture(&frame, &truth)) {
    state.SkipWithError("tests/data/hog fixture missing");
    return;
  }
  tgrsim::tracker::SimulatedDetector detector(tgrsim::tracker::SimulatedDetectorConfig{}, frame.cols, frame.rows);
  for (auto _ : state) benchmark::DoNotOptimize(detector.Detect(truth));
}

// The whole tracker per frame on tests/data/hog's rendered frame (1024 x 1024): the ground truth of
// its 6 people with head-shoulder boxes (the top 30% of each body box), the default simulated
// detector, crops and the built-in descriptor, pairing, fusion and TGRMPT.
void WholeTgrmptBuiltin(benchmark::State& state) {
  cv::Mat frame;
  std::vector<tgrsim::tracker::TruthBox> truth;
  if (!HogFixture(&frame, &truth)) {
    state.SkipWithError("tests/data/hog fixture missing");
    return;
  }
  cv::setNumThreads(static_cast<int>(state.range(0)));  // 1: the serial baseline; 2: both cores
  tgrsim::tracker::SequenceTracker tracker(tgrsim::tracker::TrackingOptions{}, {frame.cols, frame.rows, 25.0});
  int k = 1;
  for (; k <= 60; ++k) tracker.Step(k, truth, frame);  // galleries filling
  for (auto _ : state) benchmark::DoNotOptimize(tracker.Step(k++, truth, frame));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  cv::setNumThreads(-1);
}

}  // namespace

BENCHMARK_CAPTURE(DeepSortFamily, Tgrmpt_gallery50_mean, tgrsim::tracker::DeepSortConfig::Tgrmpt())
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(DeepSortFamily, DeepSort_gallery100_min, tgrsim::tracker::DeepSortConfig::DeepSort())
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(DeepSortFamily, Sort, tgrsim::tracker::DeepSortConfig::Sort())->Unit(benchmark::kMicrosecond);
BENCHMARK(ByteTrack)->Unit(benchmark::kMicrosecond);
BENCHMARK(BuiltinDescriptor)->Unit(benchmark::kMicrosecond);
BENCHMARK(BuiltinDescriptor12CropsOneByOne)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BuiltinDescriptor12CropsBatch)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(Builtin12CropsThreads)->ArgName("opencv_threads")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(Learned12Crops)->ArgName("opencv_threads")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(WholeTgrmptBuiltin)->ArgName("opencv_threads")->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(SimulatedDetector)->Unit(benchmark::kMicrosecond);
BENCHMARK(LearnedDetector)
    ->ArgNames({"frame_px", "opencv_threads"})
    ->Args({512, 1})
    ->Args({512, 2})
    ->Args({1024, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
