// Per-frame association time of the trackers, side by side in one process: 6 people walking, one
// detection each per frame, 1024-d features (TGRMPT's fused [f_wb, f_hs] size), galleries full
// (TGRMPT 50, DeepSORT 100) after a warm-up. Also the built-in descriptor on one 256 x 128 crop.
#include <random>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>

#include "tracker/appearance.h"
#include "tracker/byte_tracker.h"
#include "tracker/deep_sort_tracker.h"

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
  for (int t = 0; t < 200; ++t) tracker.Step(frames[static_cast<size_t>(t)]);  // galleries full
  size_t t = 200;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.Step(frames[t]));
    t = t + 1 < frames.size() ? t + 1 : 200;
  }
}

void ByteTrack(benchmark::State& state) {
  const auto frames = Frames(400, 1);
  tgrsim::tracker::ByteTracker tracker(tgrsim::tracker::ByteTrackConfig{});
  for (int t = 0; t < 200; ++t) tracker.Step(frames[static_cast<size_t>(t)]);
  size_t t = 200;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.Step(frames[t]));
    t = t + 1 < frames.size() ? t + 1 : 200;
  }
}

void BuiltinDescriptor(benchmark::State& state) {
  cv::Mat crop(180, 60, CV_8UC3);
  cv::randu(crop, 0, 255);
  const tgrsim::tracker::BuiltinEmbedder embedder;
  for (auto _ : state) benchmark::DoNotOptimize(embedder.Embed(crop));
}

}  // namespace

BENCHMARK_CAPTURE(DeepSortFamily, Tgrmpt_gallery50_mean, tgrsim::tracker::DeepSortConfig::Tgrmpt())->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(DeepSortFamily, DeepSort_gallery100_min, tgrsim::tracker::DeepSortConfig::DeepSort())->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(DeepSortFamily, Sort, tgrsim::tracker::DeepSortConfig::Sort())->Unit(benchmark::kMicrosecond);
BENCHMARK(ByteTrack)->Unit(benchmark::kMicrosecond);
BENCHMARK(BuiltinDescriptor)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
