#include "apps/experiment_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "apps/command_main.h"
#include "apps/commands.h"
#include "apps/generate_command.h"
#include "experiment/experiment.h"

namespace tgrsim::apps {
namespace {

struct ExperimentArguments {
  std::string file;
  std::string out;
  std::string scale;
  std::string detections;
  std::string shard{"1/1"};
};

void RunExperimentCommand(const ExperimentArguments& args) {
  const experiment::Experiment experiment = experiment::ReadExperimentFile(args.file);
  experiment::ExperimentOptions options;
  options.scale = args.scale;
  options.detections = args.detections;
  options.out = args.out;
  ParseShard(args.shard, "experiment", &options.shard);
  options.progress = [](const std::string& line) { std::fprintf(stderr, "experiment %s\n", line.c_str()); };
  const experiment::ExperimentResult result = experiment::RunExperiment(experiment, options);
  std::printf(
      "experiment %s, scale %s: %d sequences (%d rendered, %d feature sets and %d tracker runs computed, the rest "
      "reused) in %.1f s\n",
      experiment.name.c_str(), result.scale.c_str(), result.sequences, result.sequences_rendered, result.feature_sets_computed,
      result.tracker_runs, result.wall_s);
  if (!result.complete) {
    std::printf("shard %s done; run without --shard (or with every shard done) to score and write the tables\n",
                args.shard.c_str());
    return;
  }
  int failed = 0;
  for (const experiment::CheckOutcome& check : result.checks) {
    if (!check.passed) {
      ++failed;
      std::printf("ordering does not hold: %s (%s): %.3f vs %.3f\n", check.text.c_str(), check.where.c_str(), check.left,
                  check.right);
    }
  }
  std::printf("%zu orderings checked, %d hold; wrote %s/tables.md, results.json, plots/\n", result.checks.size(),
              static_cast<int>(result.checks.size()) - failed, args.out.c_str());
  if (failed > 0) throw ScenarioFailed(experiment.name + ": " + std::to_string(failed) + " of the paper's orderings do not hold");
}

}  // namespace

void AddExperimentCommand(CLI::App& app) {
  auto args = std::make_shared<ExperimentArguments>();
  CLI::App* cmd = app.add_subcommand("experiment", std::string(CommandSummary("experiment")));
  cmd->add_option("experiment", args->file, "Experiment YAML file (see experiments/)")->required();
  cmd->add_option("--out", args->out,
                  "Experiment folder: cached sequences, features and tracks, then tables.md, "
                  "results.json and plots/ (a rerun reuses what is there)")
      ->required();
  cmd->add_option("--scale", args->scale, "One of the file's scales (ci, medium, paper); default: the file's");
  cmd->add_option("--detections", args->detections,
                  "Detection source the variants track on: sim, hog or learned (models/detector.onnx); default: the "
                  "scenario's. Features and tracks are kept per source beside the shared rendered sequences");
  cmd->add_option("--shard", args->shard,
                  "Do only the sequences k with k % N == i - 1 (i/N); the run that finds every "
                  "sequence done writes the tables");
  cmd->callback([args] { RunExperimentCommand(*args); });
}

}  // namespace tgrsim::apps
