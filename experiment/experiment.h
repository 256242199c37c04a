#pragma once

// `tgrsim experiment`: the paper's evaluation on a synthetic TGRDB test split. An experiment file
// (docs/experiments.md; experiments/paper.yaml) names a base scenario, scales (how many groups, how
// long, how large), the embedders, the tracker variants of the paper's tables (a key given a list
// is a sweep) and the orderings to check. Each sequence is rendered once, its detections embedded
// once per embedder (deep_sort's feature layout), and every variant then tracks on those features;
// each stage is kept in the output folder with a stamp of its settings, so a rerun redoes only
// what changed and a killed run resumes.

#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dataset_builder/dataset_plan.h"
#include "harness/scenario.h"

namespace tgrsim::experiment {

// How big a run is.
struct ExperimentScale {
  std::string name;
  int groups{2};            // groups of the dataset plan (test groups: 8 of 18, in proportion)
  std::vector<int> rounds;  // rounds kept (0: casual, 1..4: same cloth); empty: all five
  double duration_s{0.0};   // tour seconds per sequence; 0: the whole tour
  int image_px{1024};       // camera width and height

  void ValidateOrThrow() const;
};

// One tracker variant (after sweeps are expanded): the overrides it applies to the base scenario's
// tracking options.
struct ExperimentVariant {
  std::string name;                                // unique: "alpha_30", "fig4_tau0.85_mean"
  std::string table;                               // which table or figure it belongs to ("II", "fig4", ...)
  std::string tracker;                             // a registered tracker name; empty: the scenario's
  std::optional<std::string> features;             // both, wb or hs
  std::optional<std::string> boxes;                // wb or hs: the boxes tracked and scored (hs: against gt_hs.txt)
  std::optional<std::string> embedder;             // one of the experiment's embedders; unset: each of them
  std::optional<double> tau;                       // max_cosine_distance
  std::optional<int> max_age;                      // alpha; 0: never deleted (the paper's infinity)
  std::optional<std::string> distance;             // mean or min
  std::optional<int> gallery;                      // gallery_budget
  std::map<std::string, double> sweep;             // the swept keys' values (tau, max_age), for plots
  std::map<std::string, std::string> sweep_names;  // the swept keys' text values (distance, features)
  // the paper's figures for this variant (percent, as printed): subset -> metric -> value
  std::map<std::string, std::map<std::string, double>> paper;
};

// An ordering the paper claims: left > right (or >=), in one subset and embedder or in all.
struct ExperimentCheck {
  std::string text;      // as written, for reports
  std::string subset;    // "casual", "same_cloth" or "" (both)
  std::string embedder;  // an embedder or "" (each the variants ran with)
  std::string left;      // variant name
  std::string left_metric;
  std::string op;     // ">", ">="
  std::string right;  // variant name
  std::string right_metric;
  std::vector<std::string> scales;  // scales it is checked at; empty: all
  int line{0};
};

struct Experiment {
  std::string name;
  std::filesystem::path scenario_file;  // the base scenario (relative paths: to the experiment file)
  std::map<std::string, ExperimentScale> scales;
  std::string default_scale;
  uint64_t seed{1};
  std::vector<std::string> embedders;  // learned, builtin
  std::vector<ExperimentVariant> variants;
  std::vector<ExperimentCheck> checks;
  std::string file_label;
};

// Reads an experiment file; throws InputError naming the file, line and key for an unknown key, a
// sweep with no values, an unknown scale, tracker, embedder or variant, a repeated variant name.
Experiment ReadExperimentFile(const std::filesystem::path& path);
Experiment ParseExperimentYaml(std::string_view text, std::string_view file_label, const std::filesystem::path& folder);

struct ExperimentOptions {
  std::string scale;                                 // empty: the file's default
  std::string detections;                            // a detection source (sim, hog, learned); empty: the scenario's
  std::filesystem::path out;                         // the experiment folder (cache and results)
  dataset_builder::DatasetConfig shard;              // shard_index / shard_count (groups and seed come from the file)
  std::function<void(const std::string&)> progress;  // one line per step, with a time estimate
};

// One variant's figures on one subset with one embedder.
struct VariantScores {
  std::map<std::string, double> combined;                          // TrackEval field -> value
  std::map<std::string, std::map<std::string, double>> sequences;  // sequence -> field -> value
};

struct CheckOutcome {
  std::string text;
  std::string where;  // "same_cloth/learned"
  double left{0.0};
  double right{0.0};
  bool passed{false};
};

struct ExperimentResult {
  std::string scale;
  std::string detections;  // the detection source the features were computed on
  bool complete{false};    // every sequence of the plan is done (false for a shard's partial run)
  int sequences{0};
  int sequences_rendered{0};  // this run (the rest came from the cache)
  int feature_sets_computed{0};
  int tracker_runs{0};
  // subset -> embedder -> variant -> scores
  std::map<std::string, std::map<std::string, std::map<std::string, VariantScores>>> scores;
  std::vector<CheckOutcome> checks;
  double wall_s{0.0};
  bool Passed() const;
};

// Runs (or resumes) an experiment; writes OUT/tables.md, results.json and plots/ when complete.
ExperimentResult RunExperiment(const Experiment& experiment, const ExperimentOptions& options);

}  // namespace tgrsim::experiment
