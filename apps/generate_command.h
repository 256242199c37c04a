#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "dataset_builder/dataset_plan.h"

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

// Adds `tgrsim det-data SCENARIO --out DIR [--groups N] [--seed N] [--shard i/N] [--duration S]
// [--every K]`: detector training frames with COCO json annotations (dataset_builder/det_data.h).
void AddDetDataCommand(CLI::App& app);

// Parses --shard "i/N" into the config (`command` names the command in the message); the config's
// ValidateOrThrow then checks that it partitions.
void ParseShard(const std::string& text, const char* command, dataset_builder::DatasetConfig* config);

}  // namespace tgrsim::apps
