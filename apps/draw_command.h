#pragma once

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Adds `tgrsim draw SEQUENCE_DIR --frame N --out PNG [--tracker FILE]`: one frame of a sequence with
// the boxes of its gt/gt.txt and gt/gt_hs.txt (and optionally a tracker file) drawn, read back
// from the files.
void AddDrawCommand(CLI::App& app);

}  // namespace tgrsim::apps
