#pragma once

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Adds `tgrsim reid-eval DIR [--embedder builtin|learned] [--wb-model M] [--hs-model M]
// [--json FILE]`: rank-1, rank-5, mAP and mINP of an embedder on the test split of a reid-data
// folder, for wb, hs and [wb, hs], casual and same-cloth rounds apart, in fast-reid's cross-round
// protocol and in the within-round protocol a tour tracker faces (metrics/reid_metrics.h).
void AddReidEvalCommand(CLI::App& app);

}  // namespace tgrsim::apps
