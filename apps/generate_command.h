#pragma once

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Adds `tgrsim generate SCENARIO --out DIR [--seed N] [--duration S] [--no-images] [--overlay]
// [--video]`: one synthetic tour sequence in MOTChallenge / TGRDB layout.
void AddGenerateCommand(CLI::App& app);

// Adds `tgrsim dataset SCENARIO --out DIR [--groups N] [--seed N] [--shard i/N] [--duration S]
// [--no-images]`: many groups x 5 rounds in TrackEval's layout with a train/test split.
void AddDatasetCommand(CLI::App& app);

// Adds `tgrsim reid-data SCENARIO --out DIR [--groups N] [--seed N] [--shard i/N] [--duration S]
// [--every K] [--min-visibility V]`: re-identification crops in the Market-1501 layout.
void AddReidDataCommand(CLI::App& app);

}  // namespace tgrsim::apps
