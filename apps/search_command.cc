#include "apps/search_command.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

#include "apps/commands.h"
#include "apps/tracking_flags.h"
#include "common/input_error.h"
#include "search/sampler.h"
#include "search/search.h"
#include "search/space.h"

namespace tgrsim::apps {
namespace {

struct SearchArguments {
  std::string space;
  search::SearchOptions options;
  std::string out;
  std::string shard;
  bool quiet{false};
  bool no_failure_files{false};
  bool check{false};
  TrackingFlags flags;
};

// "2/4" -> shard 2 of 4.
void ParseShard(const std::string& text, search::SearchOptions* options) {
  const size_t slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    size_t used = 0;
    options->shard = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing");
    options->shards = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::logic_error&) {
    throw InputError("search: --shard must look like 2/4 (shard i of N), got '" + text + "'");
  }
}

void RunSearchCommand(SearchArguments& args) {
  search::SearchOptions& options = args.options;
  options.out = args.check && args.out.empty() ? "-" : args.out;  // --check writes nothing
  options.failure_files = !args.no_failure_files;
  if (!args.shard.empty()) ParseShard(args.shard, &options);
  options.ValidateOrThrow();
  const search::SearchSpace space = search::ReadSearchSpace(args.space);
  const TrackingFlags flags = args.flags;
  options.adjust = [flags](harness::Scenario& scenario) { scenario.tracking = flags.Apply(scenario.tracking); };
  options.adjust_text = flags.Text();
  if (args.check) {
    // the space and the flags checked, nothing run or written
    (void)search::ScenarioOf(space, options, search::Point(space.parameters.size(), 0.5));
    std::cout << "Search space " << space.name << " on " << space.base_file.string() << ": " << space.parameters.size()
              << " parameters, " << space.objective.size() << " objective terms: valid\n";
    for (const search::Parameter& p : space.parameters) {
      std::cout << "  " << p.key << " (" << search::NamesOf(p.kind).Name(p.kind) << "): " << p.TextAt(0.0) << " .. "
                << p.TextAt(std::nextafter(1.0, 0.0)) << "\n";
    }
    return;
  }
  if (!args.quiet) options.log = [](const std::string& line) { std::cerr << line << "\n"; };
  const search::SearchStatus status = search::RunSearch(space, options);
  if (!status.finished) {
    std::cout << "Search " << space.name << ": " << status.rounds_done << " of " << status.rounds << " rounds merged"
              << (options.shard != 0 ? " (shard " + args.shard + " done; merge with --merge once every shard is)" : "") << "\n";
    return;
  }
  std::cout << "Search " << space.name << " (" << options.sampler << ", seed " << options.seed << "): " << status.runs_done
            << " runs, " << status.failures << " failures, " << status.distinct_failures << " distinct\n"
            << "Results: " << (options.out / "results.csv").string() << ", failures/, report.md, plots/\n";
}

}  // namespace

void AddSearchCommand(CLI::App& app) {
  auto args = std::make_shared<SearchArguments>();
  CLI::App* cmd = app.add_subcommand("search", std::string(CommandSummary("search")));
  cmd->add_option("space", args->space, "Search space YAML (docs/search.md)")->required();
  cmd->add_option("--out", args->out,
                  "Search folder (runs/, search.json, results.csv, failures/, report.md); required but with --check");
  cmd->add_option("--budget", args->options.budget, "Runs in all (default 40)");
  cmd->add_option("--sampler", args->options.sampler, JoinChoices(search::SamplerNames()) + " (default cross_entropy)");
  cmd->add_option("--seed", args->options.seed, "Seed of the sampler (default 1)");
  cmd->add_option("--round-size", args->options.round_size, "Runs per round: the sampler learns after each (default 10)");
  cmd->add_option("--elite-share", args->options.elite_share, "cross_entropy: the share of a round it refits to (default 0.2)");
  cmd->add_option("--shrink-steps", args->options.shrink_steps, "Runs each failure's shrinking may take (default 6; 0: none)");
  cmd->add_option("--shard", args->shard, "i/N: run only shard i of the current round's runs (then --merge)");
  cmd->add_flag("--merge", args->options.merge,
                "Merge the current round once every shard is done; after the last, write the results");
  cmd->add_flag("--quiet", args->quiet, "No progress lines on stderr");
  cmd->add_flag("--check", args->check, "Check the space and the flags, print its parameters, run nothing");
  cmd->add_flag("--no-failure-files", args->no_failure_files,
                "Count the failures only: no failure files, shrinking or replays (sampler comparisons)");
  args->flags.AddTo(cmd, "YAML with detector, embedder and tracker sections for every run; flags override it");
  cmd->get_option("--shard")->excludes(cmd->get_option("--merge"));
  cmd->callback([args] { RunSearchCommand(*args); });
}

}  // namespace tgrsim::apps
