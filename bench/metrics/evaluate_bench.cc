// Evaluates TrackEval-layout cases the size of real benchmarks, from files on disk to scores.
//
//   evaluate_bench [--benchmark_filter=...]
//
// Cases (generated once into a temporary folder, then read and scored on every iteration):
//   TrackEval4x5000: 4 sequences x 5000 frames x 6 people, the case TrackEval needs about 7 s for.
//   TGRDBTest: the TGRDB test split's size, 40 sequences, 232K frames, 1.4M gt boxes.
// Each runs with HOTA, CLEAR, Identity and TGR_HOTA on 1 and on 2 threads. Counters: boxes read
// (gt + tracker) and the process's peak resident memory.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include "dataset/mot_file.h"
#include "dataset/seqinfo.h"
#include "dataset/trackeval_layout.h"
#include "metrics/evaluator.h"

namespace {

namespace fs = std::filesystem;
using tgrsim::dataset::MotFileKind;
using tgrsim::dataset::MotRow;

struct CaseSize {
  const char* name;
  int num_sequences;
  int frames_per_sequence;
  int num_people;
};

double Round2(double value) { return std::round(value * 100.0) / 100.0; }

// People walking across a 1024 x 1024 view; the tracker output jitters, misses, switches ids and
// adds false positives, so every metric has real work to do.
void WriteSequence(const fs::path& gt_root, const fs::path& tracker_root, const std::string& name, const CaseSize& size,
                   uint64_t seed, size_t* num_boxes) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 1.0);
  struct Person {
    double x, y, vx, vy, w, h;
    int tracker_id;
  };
  std::vector<Person> people;
  int next_tracker_id = 1;
  for (int p = 0; p < size.num_people; ++p) {
    people.push_back({unit(rng) * 900, 300 + unit(rng) * 300, noise(rng), noise(rng) * 0.3, 60 + 40 * unit(rng),
                      180 + 80 * unit(rng), next_tracker_id++});
  }
  std::vector<MotRow> gt;
  std::vector<MotRow> tracker;
  for (int t = 1; t <= size.frames_per_sequence; ++t) {
    for (int p = 0; p < size.num_people; ++p) {
      Person& person = people[static_cast<size_t>(p)];
      person.x += person.vx;
      person.y += person.vy;
      if (person.x < 0 || person.x > 900) person.vx = -person.vx;
      if (person.y < 200 || person.y > 700) person.vy = -person.vy;
      // as real files: integer gt boxes, tracker boxes with 2 decimals
      MotRow g;
      g.frame_index = t;
      g.id = p + 1;
      g.x = std::round(person.x);
      g.y = std::round(person.y);
      g.width = std::round(person.w);
      g.height = std::round(person.h);
      g.visibility = 1.0;
      gt.push_back(g);
      if (unit(rng) < 0.1) continue;
      if (unit(rng) < 0.002) person.tracker_id = next_tracker_id++;
      MotRow r = g;
      r.id = person.tracker_id;
      r.x = Round2(r.x + noise(rng) * 0.05 * person.w);
      r.y = Round2(r.y + noise(rng) * 0.05 * person.h);
      r.width = Round2(person.w * (1.0 + 0.05 * noise(rng)));
      r.height = Round2(person.h * (1.0 + 0.05 * noise(rng)));
      r.confidence = Round2(unit(rng));
      tracker.push_back(r);
    }
    if (unit(rng) < 0.1) {
      MotRow fp;
      fp.frame_index = t;
      fp.id = next_tracker_id++;
      fp.x = Round2(unit(rng) * 900);
      fp.y = Round2(unit(rng) * 700);
      fp.width = 60;
      fp.height = 180;
      tracker.push_back(fp);
    }
  }
  const fs::path sequence = gt_root / name;
  fs::create_directories(sequence / "gt");
  tgrsim::dataset::SeqInfo info;
  info.name = name;
  info.seq_length = size.frames_per_sequence;
  info.frame_rate = 15.0;
  info.image_width_px = 1024;
  info.image_height_px = 1024;
  std::ofstream(sequence / "seqinfo.ini") << tgrsim::dataset::FormatSeqInfo(info);
  std::ofstream(sequence / "gt" / "gt.txt") << tgrsim::dataset::FormatMotText(gt, MotFileKind::kGroundTruth);
  std::ofstream(tracker_root / (name + ".txt")) << tgrsim::dataset::FormatMotText(tracker, MotFileKind::kTracker);
  *num_boxes += gt.size() + tracker.size();
}

// Writes a case (under the temporary folder unless a root is given); returns its layout.
tgrsim::dataset::EvalLayoutConfig MakeCase(const CaseSize& size, size_t* num_boxes, fs::path root = {}) {
  if (root.empty()) root = fs::temp_directory_path() / ("tgrsim_bench_" + std::string(size.name));
  fs::remove_all(root);
  const fs::path gt_root = root / "gt" / "BENCH-test";
  const fs::path tracker_root = root / "trackers" / "BENCH-test" / "bench_tracker" / "data";
  fs::create_directories(gt_root);
  fs::create_directories(tracker_root);
  fs::create_directories(root / "gt" / "seqmaps");
  std::ofstream seqmap(root / "gt" / "seqmaps" / "BENCH-test.txt");
  seqmap << "name\n";
  for (int s = 0; s < size.num_sequences; ++s) {
    char name[32];
    std::snprintf(name, sizeof(name), "seq%02d", s + 1);
    seqmap << name << "\n";
    WriteSequence(gt_root, tracker_root, name, size, 1000 + static_cast<uint64_t>(s), num_boxes);
  }
  tgrsim::dataset::EvalLayoutConfig layout;
  layout.gt_folder = root / "gt";
  layout.trackers_folder = root / "trackers";
  layout.benchmark = "BENCH";
  layout.split = "test";
  return layout;
}

double PeakResidentMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

void BM_Evaluate(benchmark::State& state, CaseSize size) {
  size_t num_boxes = 0;
  const tgrsim::dataset::EvalLayoutConfig layout = MakeCase(size, &num_boxes);
  tgrsim::metrics::EvalOptions options;
  options.metrics = tgrsim::metrics::MetricSelection::Parse("HOTA,CLEAR,Identity,TGR_HOTA");
  options.num_threads = static_cast<int>(state.range(0));
  double hota = 0.0;
  for (auto _ : state) {
    const auto plan = tgrsim::dataset::ResolveEvalPlan(layout);
    const auto evaluations = tgrsim::metrics::EvaluatePlan(plan, options);
    hota = evaluations.front().combined.hota->hota_0;  // keeps the work observable
    benchmark::DoNotOptimize(hota);
  }
  state.counters["boxes"] = static_cast<double>(num_boxes);
  state.counters["frames"] = static_cast<double>(size.num_sequences) * size.frames_per_sequence;
  state.counters["peak_MiB"] = PeakResidentMiB();
  fs::remove_all(layout.gt_folder.parent_path());
}

// Parsing alone, to show how the time splits between reading files and scoring.
void BM_ParseOnly(benchmark::State& state, CaseSize size) {
  size_t num_boxes = 0;
  const tgrsim::dataset::EvalLayoutConfig layout = MakeCase(size, &num_boxes);
  for (auto _ : state) {
    const auto plan = tgrsim::dataset::ResolveEvalPlan(layout);
    size_t rows = 0;
    for (const auto& sequence : plan.sequences) {
      rows += tgrsim::dataset::ReadMotFile(sequence.gt_file, MotFileKind::kGroundTruth, sequence.seq_length).size();
      rows += tgrsim::dataset::ReadMotFile(tgrsim::dataset::EvalPlan::TrackerFile(plan.trackers[0], sequence),
                                           MotFileKind::kTracker, sequence.seq_length)
                  .size();
    }
    benchmark::DoNotOptimize(rows);
  }
  state.counters["boxes"] = static_cast<double>(num_boxes);
  fs::remove_all(layout.gt_folder.parent_path());
}

// Scoring alone (sequences read and prepared before timing), single thread.
void BM_ScoreOnly(benchmark::State& state, CaseSize size) {
  size_t num_boxes = 0;
  const tgrsim::dataset::EvalLayoutConfig layout = MakeCase(size, &num_boxes);
  const auto plan = tgrsim::dataset::ResolveEvalPlan(layout);
  std::vector<tgrsim::metrics::EvalSequence> sequences;
  for (const auto& sequence : plan.sequences) {
    const auto gt = tgrsim::dataset::ReadMotFile(sequence.gt_file, MotFileKind::kGroundTruth, sequence.seq_length);
    const auto tracker = tgrsim::dataset::ReadMotFile(tgrsim::dataset::EvalPlan::TrackerFile(plan.trackers[0], sequence),
                                                      MotFileKind::kTracker, sequence.seq_length);
    sequences.push_back(tgrsim::metrics::PrepareSequence(gt, tracker, sequence.seq_length, {}, "gt", "tracker"));
  }
  const auto metrics = tgrsim::metrics::MetricSelection::Parse("HOTA,CLEAR,Identity,TGR_HOTA");
  for (auto _ : state) {
    for (const auto& sequence : sequences) {
      auto scores = tgrsim::metrics::ScoreSequence(sequence, metrics);
      benchmark::DoNotOptimize(scores);
    }
  }
  state.counters["boxes"] = static_cast<double>(num_boxes);
  fs::remove_all(layout.gt_folder.parent_path());
}

constexpr CaseSize kTrackEval4x5000{"TrackEval4x5000", 4, 5000, 6};
constexpr CaseSize kTgrdbTest{"TGRDBTest", 40, 5800, 6};

BENCHMARK_CAPTURE(BM_ParseOnly, TrackEval4x5000, kTrackEval4x5000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ScoreOnly, TrackEval4x5000, kTrackEval4x5000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Evaluate, TrackEval4x5000, kTrackEval4x5000)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ParseOnly, TGRDBTest, kTgrdbTest)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK_CAPTURE(BM_Evaluate, TGRDBTest, kTgrdbTest)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(2);

}  // namespace

// `evaluate_bench --write-case NAME DIR` writes a case and exits, so that whole programs (tgrsim
// eval, TrackEval) can be timed on it side by side (bench/metrics/trackeval_side_by_side.sh).
int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--write-case") {
    for (const CaseSize& size : {kTrackEval4x5000, kTgrdbTest}) {
      if (size.name != std::string(argv[2])) continue;
      size_t num_boxes = 0;
      MakeCase(size, &num_boxes, argv[3]);
      std::printf("wrote %s (%zu boxes) to %s\n", size.name, num_boxes, argv[3]);
      return 0;
    }
    std::fprintf(stderr, "evaluate_bench: no case '%s' (TrackEval4x5000, TGRDBTest)\n", argv[2]);
    return 2;
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
