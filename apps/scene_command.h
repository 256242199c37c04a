#pragma once

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Adds `tgrsim scene SCENARIO --out FILE.xml [--keyframes-every S] [--seed N] [--duration S]`: the
// scenario's tour world as one standalone MJCF file with a keyframe every S seconds of the tour.
void AddSceneCommand(CLI::App& app);

}  // namespace tgrsim::apps
