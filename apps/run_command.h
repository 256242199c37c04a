#pragma once

#include <CLI/CLI.hpp>

#include "apps/command_main.h"

namespace tgrsim::apps {

// `tgrsim run SCENARIO.yaml [--out DIR] ...`: generate, track, score, judge, report.
void AddRunCommand(CLI::App& app);

}  // namespace tgrsim::apps
