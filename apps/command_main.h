#pragma once

#include <functional>
#include <stdexcept>

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Thrown when a scenario ran but a pass criterion failed: the program exits with code 1.
class ScenarioFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown when a scenario ran but a scripted event it names did not happen (or a criterion found
// nothing to judge): the program exits with code 4, never 0.
class PremiseFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Thrown when a scenario with a replay section ran but its ground truth or tracks differ from the
// recorded fingerprints: the program exits with code 5.
class ReplayDiffers : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The main function of a tgrsim program: `add` registers its subcommands on an app named tgrsim,
// then the command line is parsed and the subcommand runs. Returns the exit code: 0 done, 1 a
// scenario criterion failed, 2 bad input (one message on stderr), 3 an internal error, 4 a scripted event
// of a scenario did not happen, 5 a replay did not reproduce its fingerprints.
int RunCommandLine(int argc, char** argv, const std::function<void(CLI::App&)>& add);

}  // namespace tgrsim::apps
