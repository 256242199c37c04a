#pragma once

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Adds `tgrsim track SEQUENCE_DIR --out FILE [tracking flags: apps/tracking_flags.h]
// [--export-detections DIR] [--export-features DIR]`: one tracker over a sequence folder (or a
// folder of them), MOTChallenge tracker files.
void AddTrackCommand(CLI::App& app);

}  // namespace tgrsim::apps
