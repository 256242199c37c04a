#pragma once

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Adds `tgrsim track SEQUENCE_DIR --out FILE [--tracker tgrmpt|deepsort|sort] [--features
// both|wb|hs] [--detector default|perfect] [--detector-seed N] [--tau X] [--gallery N]
// [--distance mean|min] [--max-age N]`: simulated detections, built-in appearance, one tracker,
// a MOTChallenge tracker file.
void AddTrackCommand(CLI::App& app);

}  // namespace tgrsim::apps
