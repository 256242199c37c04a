// tgrsim-sim: the commands that simulate and render (`tgrsim run`, `generate`, `dataset`,
// `reid-data`, `experiment`, `search`, `render`, `scene`): MuJoCo, the OSMesa renderer, video output.
#include "apps/command_main.h"
#include "apps/experiment_command.h"
#include "apps/generate_command.h"
#include "apps/render_command.h"
#include "apps/run_command.h"
#include "apps/scene_command.h"
#include "apps/search_command.h"
#include "sim/mujoco_guard.h"

int main(int argc, char** argv) {
  // MuJoCo's default error handler would wait for Enter on stdin: route errors from the start
  tgrsim::sim::InstallMujocoHandlers();
  return tgrsim::apps::RunCommandLine(argc, argv, [](CLI::App& app) {
    tgrsim::apps::AddRenderCommand(app);
    tgrsim::apps::AddGenerateCommand(app);
    tgrsim::apps::AddDatasetCommand(app);
    tgrsim::apps::AddReidDataCommand(app);
    tgrsim::apps::AddDetDataCommand(app);
    tgrsim::apps::AddRunCommand(app);
    tgrsim::apps::AddExperimentCommand(app);
    tgrsim::apps::AddSearchCommand(app);
    tgrsim::apps::AddSceneCommand(app);
  });
}
