#pragma once

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Registers `tgrsim eval` on the application; the callback runs the evaluation.
void AddEvalCommand(CLI::App& app);

}  // namespace tgrsim::apps
