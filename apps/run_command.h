#pragma once

#include <stdexcept>

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Thrown when a scenario ran but a pass criterion failed: the CLI exits with code 1.
class ScenarioFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `tgrsim run SCENARIO.yaml [--out DIR] ...`: generate, track, score, judge, report.
void AddRunCommand(CLI::App& app);

}  // namespace tgrsim::apps
