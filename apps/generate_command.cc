#include "apps/generate_command.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "apps/command_main.h"
#include "apps/commands.h"
#include "camera_model/camera_intrinsics.h"
#include "common/input_error.h"
#include "dataset_builder/dataset_check.h"
#include "dataset_builder/dataset_plan.h"
#include "dataset_builder/det_data.h"
#include "dataset_builder/reid_data.h"
#include "harness/generate.h"
#include "harness/scenario.h"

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

// What `dataset` and `reid-data` share: the base scenario and the plan of groups x rounds.
struct PlanArguments {
  std::string scenario;
  std::string out;
  int groups{18};
  uint64_t seed{1};
  std::string shard{"1/1"};
  std::optional<double> duration_s;
};

struct DatasetArguments : PlanArguments {
  bool no_images{false};
  std::string check;  // --check DIR: verify a dataset instead of writing one
};

struct ReidDataArguments : PlanArguments {
  dataset_builder::ReidDataConfig config;
};

struct DetDataArguments : PlanArguments {
  dataset_builder::DetDataConfig config;
  std::optional<int> image_px;  // square frames of this size instead of the scenario's camera size
};

// The plan options of `dataset` and `reid-data`; the help texts say what each writes.
void AddPlanOptions(CLI::App* cmd, PlanArguments& args, const char* scenario_help, const char* out_help, const char* groups_help,
                    const char* shard_help, bool required = true) {
  cmd->add_option("scenario", args.scenario, scenario_help)->required(required);
  cmd->add_option("--out", args.out, out_help)->required(required);
  cmd->add_option("--groups", args.groups, groups_help);
  cmd->add_option("--seed", args.seed, "Seed of the whole dataset");
  cmd->add_option("--shard", args.shard, shard_help);
  cmd->add_option("--duration", args.duration_s, "Cut every tour to this many seconds");
}

// The plan of a dataset command, with every tour cut to --duration when given.
std::vector<dataset_builder::DatasetEntry> Plan(const harness::Scenario& base, const dataset_builder::DatasetConfig& config,
                                                const std::optional<double>& duration_s, const char* command) {
  std::vector<dataset_builder::DatasetEntry> plan = dataset_builder::PlanDataset(base, config);
  if (duration_s) {
    if (!(*duration_s > 0.0))
      throw InputError(std::string(command) + ": --duration must be positive, got " + ShortestText(*duration_s));
    for (dataset_builder::DatasetEntry& entry : plan) entry.scenario.duration_s = *duration_s;
  }
  return plan;
}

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

std::string Summary(const harness::WriteReport& r) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "%d frames in %.1f s (%.1f fps; simulate %.1f s, render %.1f s, ground truth %.1f s, waiting for the "
                "image writer %.1f s)",
                r.frames, r.total_s, r.frames / std::max(r.total_s, 1e-9), r.simulate_s, r.render_s, r.ground_truth_s,
                r.write_wait_s);
  return line;
}

void RunGenerate(const GenerateArguments& args) {
  harness::Scenario scenario = harness::ReadScenarioFile(args.scenario);
  if (args.seed) scenario.world.seed = *args.seed;
  if (args.duration_s) {
    if (!(*args.duration_s > 0.0)) {
      throw InputError("generate: --duration must be positive, got " + ShortestText(*args.duration_s));
    }
    scenario.duration_s = *args.duration_s;
  }
  harness::WriteOptions options;
  options.images = !args.no_images;
  options.overlay = args.overlay;
  options.video = args.video;
  options.progress = Progress("generate " + scenario.name);
  const harness::WriteReport report = harness::WriteSequence(scenario, args.out, options);
  EndProgress();
  std::cout << "Generated " << scenario.name << ": " << Summary(report) << "; wrote " << args.out << "\n";
}

// The base scenario's plan (groups, seed, shard, --duration) and its config.
std::vector<dataset_builder::DatasetEntry> PlanOf(const PlanArguments& args, const char* command,
                                                  dataset_builder::DatasetConfig* config, harness::Scenario* base_out = nullptr) {
  const harness::Scenario base = harness::ReadScenarioFile(args.scenario);
  if (base_out != nullptr) *base_out = base;
  config->groups = args.groups;
  config->seed = args.seed;
  ParseShard(args.shard, command, config);
  return Plan(base, *config, args.duration_s, command);
}

void CheckDatasetFolder(const DatasetArguments& args) {
  if (!args.scenario.empty() || !args.out.empty()) {
    throw InputError("dataset: --check DIR takes no scenario and no --out (it checks the folder it names)");
  }
  const dataset_builder::DatasetCheck check = dataset_builder::CheckDataset(args.check);
  std::cout << dataset_builder::FormatDatasetCheck(check, args.check);
  if (!check.Complete()) throw ScenarioFailed("dataset " + args.check + " is incomplete");
}

void RunDataset(const DatasetArguments& args) {
  if (!args.check.empty()) return CheckDatasetFolder(args);
  if (args.scenario.empty() || args.out.empty()) throw InputError("dataset: give a scenario and --out DIR (or --check DIR)");
  dataset_builder::DatasetConfig config;
  harness::Scenario base;
  const std::vector<dataset_builder::DatasetEntry> plan = PlanOf(args, "dataset", &config, &base);
  const fs::path out = args.out;
  // TrackEval's layout: <out>/TGRSIM-<split>/<sequence>/, <out>/seqmaps/TGRSIM-<split>.txt (all
  // sequences of the dataset, whichever shard this is, so that merged shards agree)
  std::string train_map = "name\n";
  std::string test_map = "name\n";
  for (const dataset_builder::DatasetEntry& entry : plan) (entry.split == "test" ? test_map : train_map) += entry.name + "\n";
  std::error_code error;
  fs::create_directories(out / "seqmaps", error);
  if (error) throw InputError(out.string() + ": cannot create folders (" + error.message() + ")");
  // the plan first (what --check verifies), identical from every shard
  dataset_builder::WriteDatasetPlan(out, base, config, plan);
  WriteFileAtomically(out / "seqmaps" / "TGRSIM-train.txt", train_map);
  WriteFileAtomically(out / "seqmaps" / "TGRSIM-test.txt", test_map);
  int done = 0;
  for (size_t k = 0; k < plan.size(); ++k) {
    if (!dataset_builder::InShard(config, k)) continue;
    const dataset_builder::DatasetEntry& entry = plan[k];
    const fs::path target = out / ("TGRSIM-" + entry.split) / entry.name;
    // this shard owns the sequence: a staging folder beside it is a killed attempt's
    if (const int removed = dataset_builder::RemoveStaleStaging(target); removed > 0) {
      std::cout << entry.split << "/" << entry.name << ": removed " << removed << " staging folder(s) of an unfinished run\n";
    }
    harness::WriteOptions options;
    options.images = !args.no_images;
    options.progress = Progress("dataset " + entry.name);
    options.before_commit = [&](const fs::path& staged) { dataset_builder::WriteSequenceManifest(staged, entry, config); };
    const harness::WriteReport report = harness::WriteSequence(entry.scenario, target, options);
    EndProgress();
    ++done;
    std::cout << entry.split << "/" << entry.name << ": " << Summary(report) << "\n";
  }
  std::cout << "Dataset shard " << config.shard_index << "/" << config.shard_count << ": " << done << " of " << plan.size()
            << " sequences written into " << out.string() << "\n";
}

void RunReidData(const ReidDataArguments& args) {
  dataset_builder::DatasetConfig config;
  const std::vector<dataset_builder::DatasetEntry> plan = PlanOf(args, "reid-data", &config);
  args.config.ValidateOrThrow();
  const bool terminal = isatty(fileno(stderr)) != 0;
  const dataset_builder::ReidDataReport report =
      dataset_builder::WriteReidData(plan, config, args.config, args.out, [terminal](const std::string& name, int frame) {
        if (terminal && frame % 50 == 0) std::fprintf(stderr, "\rreid-data %s: frame %d   ", name.c_str(), frame);
      });
  EndProgress();
  std::printf(
      "reid-data shard %d/%d: %d sequences, %d of %d frames rendered, %ld train / %ld query / %ld gallery crops "
      "(wb + hs) in %.1f s; wrote %s\n",
      config.shard_index, config.shard_count, report.sequences, report.frames_rendered, report.frames_simulated,
      report.train_crops, report.query_crops, report.gallery_crops, report.total_s, args.out.c_str());
}

void RunDetData(const DetDataArguments& args) {
  dataset_builder::DatasetConfig config;
  std::vector<dataset_builder::DatasetEntry> plan = PlanOf(args, "det-data", &config);
  if (args.image_px) {
    if (*args.image_px < 64 || *args.image_px > 4096) {
      throw InputError("det-data: --image-px must lie in 64..4096, got " + std::to_string(*args.image_px));
    }
    for (dataset_builder::DatasetEntry& entry : plan) {
      // as an experiment's scale: focal length and centre follow the size
      entry.scenario.camera.width_px = *args.image_px;
      entry.scenario.camera.height_px = *args.image_px;
      camera_model::UseDefaultFocalAndCentre(entry.scenario.camera);
    }
  }
  args.config.ValidateOrThrow();
  const bool terminal = isatty(fileno(stderr)) != 0;
  const dataset_builder::DetDataReport report =
      dataset_builder::WriteDetData(plan, config, args.config, args.out, [terminal](const std::string& name, int frame) {
        if (terminal && frame % 50 == 0) std::fprintf(stderr, "\rdet-data %s: frame %d   ", name.c_str(), frame);
      });
  EndProgress();
  std::printf("det-data shard %d/%d: %d sequences, %d of %d frames rendered, %ld annotations (wb + hs) in %.1f s; %s; wrote %s\n",
              config.shard_index, config.shard_count, report.sequences, report.frames_rendered, report.frames_simulated,
              report.annotations, report.total_s,
              report.merged ? "annotations/train.json and test.json written (every sequence present)"
                            : "other shards' sequences missing: train.json and test.json not yet written",
              args.out.c_str());
}

}  // namespace

// Parses "i/N" into the dataset config; `command` names the command in the message.
void ParseShard(const std::string& text, const char* command, dataset_builder::DatasetConfig* config) {
  int index = 0;
  int count = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &tail) != 2) {
    throw InputError(std::string(command) + ": --shard must be i/N (for example 2/4), got '" + text + "'");
  }
  config->shard_index = index;
  config->shard_count = count;
}

void AddGenerateCommand(CLI::App& app) {
  auto args = std::make_shared<GenerateArguments>();
  CLI::App* cmd = app.add_subcommand("generate", std::string(CommandSummary("generate")));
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
  CLI::App* cmd = app.add_subcommand("dataset", std::string(CommandSummary("dataset")));
  AddPlanOptions(cmd, *args, "Base scenario YAML file (world, camera, output)", "Dataset folder (TrackEval layout)",
                 "Number of groups (TGRDB: 18)", "Generate shard i of N (1-based), e.g. 2/4", false);
  cmd->add_flag("--no-images", args->no_images, "Ground truth only");
  cmd->add_option("--check", args->check,
                  "Verify the dataset in DIR instead: every planned sequence present with a manifest matching its "
                  "files; rewrites the seqmaps when complete, else names the shards to rerun (exit 1)");
  cmd->callback([args] { RunDataset(*args); });
}

void AddReidDataCommand(CLI::App& app) {
  auto args = std::make_shared<ReidDataArguments>();
  CLI::App* cmd = app.add_subcommand("reid-data", std::string(CommandSummary("reid-data")));
  AddPlanOptions(cmd, *args, "Base scenario YAML file (world, camera, detector)",
                 "Output folder (wb/ and hs/, each with bounding_box_train, query, bounding_box_test)",
                 "Number of groups (TGRDB: 18; more give more identities)", "Write shard i of N (1-based), e.g. 2/4");
  cmd->add_option("--every", args->config.every_frames, "Render and crop every K-th frame");
  cmd->add_option("--min-visibility", args->config.min_visibility, "Crops of people at least this visible");
  cmd->callback([args] { RunReidData(*args); });
}

void AddDetDataCommand(CLI::App& app) {
  auto args = std::make_shared<DetDataArguments>();
  CLI::App* cmd = app.add_subcommand("det-data", std::string(CommandSummary("det-data")));
  AddPlanOptions(cmd, *args, "Base scenario YAML file (world, camera)",
                 "Output folder (images/<sequence>/, annotations/{train,test}.json and sequences/)",
                 "Number of groups (TGRDB: 18)", "Write shard i of N (1-based), e.g. 2/4");
  cmd->add_option("--every", args->config.every_frames, "Render and keep every K-th frame");
  cmd->add_option("--image-px", args->image_px,
                  "Square frames of this size (focal length and centre follow, as an experiment's scale); default: the "
                  "scenario's camera");
  cmd->callback([args] { RunDetData(*args); });
}

}  // namespace tgrsim::apps
