// tgrsim-track: the commands that work on sequence folders without the simulator (`tgrsim track`,
// `draw`, `reid-eval`, `det-eval`): trackers, detectors, embedders and images, no MuJoCo, Mesa or video I/O.
#include "apps/command_main.h"
#include "apps/det_eval_command.h"
#include "apps/draw_command.h"
#include "apps/reid_eval_command.h"
#include "apps/track_command.h"

int main(int argc, char** argv) {
  return tgrsim::apps::RunCommandLine(argc, argv, [](CLI::App& app) {
    tgrsim::apps::AddTrackCommand(app);
    tgrsim::apps::AddDrawCommand(app);
    tgrsim::apps::AddReidEvalCommand(app);
    tgrsim::apps::AddDetEvalCommand(app);
  });
}
