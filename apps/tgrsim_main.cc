// tgrsim: simulation-driven test harness for multi-person trackers on a tour-guide robot.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "apps/draw_command.h"
#include "apps/eval_command.h"
#include "apps/generate_command.h"
#include "apps/reid_eval_command.h"
#include "apps/render_command.h"
#include "apps/run_command.h"
#include "apps/track_command.h"
#include "common/input_error.h"
#include "sim/mujoco_guard.h"

namespace {
constexpr int kExitFailed = 1;       // a scenario ran and a pass criterion failed
constexpr int kExitBadInput = 2;     // bad input: a file, a flag
constexpr int kExitInternal = 3;     // a bug: an invariant broke
}  // namespace

int main(int argc, char** argv) {
  // MuJoCo's default error handler would wait for Enter on stdin: route errors from the start
  tgrsim::sim::InstallMujocoHandlers();
  CLI::App app{"tgrsim: synthetic tour-guide-robot tracking scenarios, tracker and evaluator"};
  app.require_subcommand(1);
  tgrsim::apps::AddEvalCommand(app);
  tgrsim::apps::AddRenderCommand(app);
  tgrsim::apps::AddGenerateCommand(app);
  tgrsim::apps::AddDatasetCommand(app);
  tgrsim::apps::AddReidDataCommand(app);
  tgrsim::apps::AddReidEvalCommand(app);
  tgrsim::apps::AddDrawCommand(app);
  tgrsim::apps::AddTrackCommand(app);
  tgrsim::apps::AddRunCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    std::cerr << "tgrsim: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const tgrsim::apps::ScenarioFailed& failed) {
    std::cerr << "tgrsim: " << failed.what() << "\n";
    return kExitFailed;
  } catch (const tgrsim::InputError& error) {
    std::cerr << "tgrsim: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const tgrsim::sim::MujocoError& error) {
    std::cerr << "tgrsim: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& error) {
    std::cerr << "tgrsim: internal error: " << error.what() << "\n";
    return kExitInternal;
  }
  return 0;
}
