#pragma once

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Adds `tgrsim experiment EXPERIMENT.yaml --out DIR [--scale NAME] [--shard i/N]`: the paper's
// tables on a synthetic TGRDB test split (experiment/experiment.h); exit 1 when an ordering fails.
void AddExperimentCommand(CLI::App& app);

}  // namespace tgrsim::apps
