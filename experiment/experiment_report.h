#pragma once

// What `tgrsim experiment` writes once every sequence is scored: tables.md (each table of the
// experiment with the paper's figures beside ours), results.json and plots/*.png. Nothing in them
// depends on how much came from the cache, so a resumed run writes the same bytes as a fresh one.

#include <filesystem>
#include <string>

#include "experiment/experiment.h"

namespace tgrsim::experiment {

// Returns tables.md of a complete result.
std::string FormatExperimentTables(const Experiment& experiment, const ExperimentResult& result);

// Returns results.json of a complete result.
std::string FormatExperimentJson(const Experiment& experiment, const ExperimentResult& result);

// Writes tables.md, results.json and plots/ into out (each file atomically).
void WriteExperimentReport(const Experiment& experiment, const ExperimentResult& result, const std::filesystem::path& out);

}  // namespace tgrsim::experiment
