#pragma once

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Adds `tgrsim det-eval DIR [--split test] [--detector learned|sim|hog] [--model M] [--results FILE]
// [--min-visibility 0.5] [--recall-confidence C] [--every K] [--threads N] [--json FILE]
// [--detections FILE]`: COCO AP50, AP50:95, AP75 and AR100 per class (pycocotools' COCOeval),
// and recall by visibility and box height, of a detector on a det-data split.
void AddDetEvalCommand(CLI::App& app);

}  // namespace tgrsim::apps
