#include "apps/generate_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "common/input_error.h"
#include "scenarios/dataset_plan.h"
#include "scenarios/generate.h"
#include "scenarios/scenario.h"

namespace tgrsim::apps {
namespace {

namespace fs = std::filesystem;

struct GenerateArguments {
  std::string scenario;
  std::string out;
  std::optional<uint64_t> seed;
  std::optional<double> duration_s;
  bool no_images{false};
  bool overlay{false};
  bool video{false};
};

struct DatasetArguments {
  std::string scenario;
  std::string out;
  int groups{18};
  uint64_t seed{1};
  std::string shard{"1/1"};
  std::optional<double> duration_s;
  bool no_images{false};
};

// Prints progress on stderr: one rewritten line on a terminal, a line every 1000 frames otherwise.
std::function<void(int, double)> Progress(const std::string& what) {
  const bool terminal = isatty(fileno(stderr)) != 0;
  return [terminal, what](int frames, double time_s) {
    if (terminal && frames % 10 == 0) {
      std::fprintf(stderr, "\r%s: %d frames, tour time %.1f s", what.c_str(), frames, time_s);
    } else if (!terminal && frames % 1000 == 0) {
      std::fprintf(stderr, "%s: %d frames, tour time %.1f s\n", what.c_str(), frames, time_s);
    }
  };
}

void EndProgress() {
  if (isatty(fileno(stderr)) != 0) std::fprintf(stderr, "\n");
}

std::string Summary(const scenarios::WriteReport& r) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "%d frames in %.1f s (%.1f fps; simulate %.1f s, render %.1f s, ground truth %.1f s, waiting for the "
                "image writer %.1f s)",
                r.frames, r.total_s, r.frames / std::max(r.total_s, 1e-9), r.simulate_s, r.render_s, r.ground_truth_s,
                r.write_wait_s);
  return line;
}

void RunGenerate(const GenerateArguments& args) {
  scenarios::Scenario scenario = scenarios::ReadScenarioFile(args.scenario);
  if (args.seed) scenario.world.seed = *args.seed;
  if (args.duration_s) {
    if (!(*args.duration_s > 0.0)) {
      throw InputError("generate: --duration must be positive, got " + ShortestText(*args.duration_s));
    }
    scenario.duration_s = *args.duration_s;
  }
  scenarios::WriteOptions options;
  options.images = !args.no_images;
  options.overlay = args.overlay;
  options.video = args.video;
  options.progress = Progress("generate " + scenario.name);
  const scenarios::WriteReport report = scenarios::WriteSequence(scenario, args.out, options);
  EndProgress();
  std::cout << "Generated " << scenario.name << ": " << Summary(report) << "; wrote " << args.out << "\n";
}

void RunDataset(const DatasetArguments& args) {
  const scenarios::Scenario base = scenarios::ReadScenarioFile(args.scenario);
  scenarios::DatasetConfig config;
  config.groups = args.groups;
  config.seed = args.seed;
  int index = 0;
  int count = 0;
  char tail = 0;
  if (std::sscanf(args.shard.c_str(), "%d/%d%c", &index, &count, &tail) != 2) {
    throw InputError("dataset: --shard must be i/N (for example 2/4), got '" + args.shard + "'");
  }
  config.shard_index = index;
  config.shard_count = count;
  std::vector<scenarios::DatasetEntry> plan = scenarios::PlanDataset(base, config);
  if (args.duration_s) {
    if (!(*args.duration_s > 0.0)) {
      throw InputError("dataset: --duration must be positive, got " + ShortestText(*args.duration_s));
    }
    for (scenarios::DatasetEntry& entry : plan) entry.scenario.duration_s = *args.duration_s;
  }
  const fs::path out = args.out;
  // TrackEval's layout: <out>/TGRSIM-<split>/<sequence>/, <out>/seqmaps/TGRSIM-<split>.txt (all
  // sequences of the dataset, whichever shard this is, so that merged shards agree)
  std::string train_map = "name\n";
  std::string test_map = "name\n";
  for (const scenarios::DatasetEntry& entry : plan) (entry.split == "test" ? test_map : train_map) += entry.name + "\n";
  std::error_code error;
  fs::create_directories(out / "seqmaps", error);
  if (error) throw InputError(out.string() + ": cannot create folders (" + error.message() + ")");
  WriteFileAtomically(out / "seqmaps" / "TGRSIM-train.txt", train_map);
  WriteFileAtomically(out / "seqmaps" / "TGRSIM-test.txt", test_map);
  int done = 0;
  for (size_t k = 0; k < plan.size(); ++k) {
    if (!scenarios::InShard(config, k)) continue;
    const scenarios::DatasetEntry& entry = plan[k];
    scenarios::WriteOptions options;
    options.images = !args.no_images;
    options.progress = Progress("dataset " + entry.name);
    const scenarios::WriteReport report =
        scenarios::WriteSequence(entry.scenario, out / ("TGRSIM-" + entry.split) / entry.name, options);
    EndProgress();
    ++done;
    std::cout << entry.split << "/" << entry.name << ": " << Summary(report) << "\n";
  }
  std::cout << "Dataset shard " << config.shard_index << "/" << config.shard_count << ": " << done << " of "
            << plan.size() << " sequences written into " << out.string() << "\n";
}

}  // namespace

void AddGenerateCommand(CLI::App& app) {
  auto args = std::make_shared<GenerateArguments>();
  CLI::App* cmd = app.add_subcommand("generate", "Generate one synthetic tour sequence (MOTChallenge / TGRDB layout)");
  cmd->add_option("scenario", args->scenario, "Scenario YAML file (see scenarios/)")->required();
  cmd->add_option("--out", args->out, "Sequence folder to write (replaced when it is a tgrsim sequence)")->required();
  cmd->add_option("--seed", args->seed, "Seed of the round (tour, visitors); default: the scenario's");
  cmd->add_option("--duration", args->duration_s, "Stop after this many seconds of tour; default: the whole tour");
  cmd->add_flag("--no-images", args->no_images, "Ground truth only: no img1/ (renders range and ids only)");
  cmd->add_flag("--overlay", args->overlay, "Also write overlay.mp4 with the ground-truth boxes and ids drawn");
  cmd->add_flag("--video", args->video, "Also write video.mp4 of the frames");
  cmd->callback([args] { RunGenerate(*args); });
}

void AddDatasetCommand(CLI::App& app) {
  auto args = std::make_shared<DatasetArguments>();
  CLI::App* cmd = app.add_subcommand("dataset", "Generate a TGRDB-like dataset: groups x 5 rounds, train/test split");
  cmd->add_option("scenario", args->scenario, "Base scenario YAML file (world, camera, output)")->required();
  cmd->add_option("--out", args->out, "Dataset folder (TrackEval layout)")->required();
  cmd->add_option("--groups", args->groups, "Number of groups (TGRDB: 18)");
  cmd->add_option("--seed", args->seed, "Seed of the whole dataset");
  cmd->add_option("--shard", args->shard, "Generate shard i of N (1-based), e.g. 2/4");
  cmd->add_option("--duration", args->duration_s, "Cut every tour to this many seconds");
  cmd->add_flag("--no-images", args->no_images, "Ground truth only");
  cmd->callback([args] { RunDataset(*args); });
}

}  // namespace tgrsim::apps
