#include "apps/scene_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "apps/commands.h"
#include "common/input_error.h"
#include "harness/scenario.h"
#include "harness/scene_export.h"

namespace tgrsim::apps {
namespace {

namespace fs = std::filesystem;

// What an exported scene begins with (sim::World's MJCF): an --out file that begins otherwise is
// not replaced.
constexpr std::string_view kSceneStart = "<mujoco model=\"tgrsim_tour\">";

struct SceneArguments {
  std::string scenario;
  std::string out;
  double keyframes_every_s{harness::SceneExportConfig{}.keyframes_every_s};
  std::optional<uint64_t> seed;
  std::optional<double> duration_s;
};

// Refuses an --out that is a folder or a file other than an earlier export.
void CheckOutput(const fs::path& out) {
  std::error_code error;
  if (fs::is_directory(out, error))
    throw InputError("scene: --out " + out.string() + " is a folder; name the .xml file to write");
  if (fs::exists(out, error) && ReadTextFile(out).rfind(kSceneStart, 0) != 0) {
    throw InputError("scene: --out " + out.string() +
                     " exists and is not a scene tgrsim exported; remove it or pick another name");
  }
}

void RunScene(const SceneArguments& args) {
  if (!(args.keyframes_every_s > 0.0) || !std::isfinite(args.keyframes_every_s)) {
    throw InputError("scene: --keyframes-every must be a positive number of seconds, got " +
                     ShortestText(args.keyframes_every_s));
  }
  if (args.duration_s && !(*args.duration_s > 0.0)) {
    throw InputError("scene: --duration must be positive, got " + ShortestText(*args.duration_s));
  }
  const fs::path out = args.out;
  CheckOutput(out);
  harness::Scenario scenario = harness::ReadScenarioFile(args.scenario);
  if (args.seed) scenario.world.seed = *args.seed;
  if (args.duration_s) scenario.duration_s = *args.duration_s;
  harness::SceneExportConfig config;
  config.keyframes_every_s = args.keyframes_every_s;
  const harness::SceneExport scene = harness::ExportScene(scenario, config);
  WriteFileAtomically(out, scene.mjcf);

  char line[512];
  std::snprintf(line, sizeof(line),
                "Exported %s to %s: %d keys, one every %s s of tour from %.2f to %.2f s (%d frames, the last at %.2f s)\n"
                "  each key: time, qpos (%d values: the robot's pan and tilt, the people's joints), mpos and mquat of %d "
                "mocap bodies (the robot's base, %d people's roots)\n",
                scenario.name.c_str(), out.string().c_str(), scene.keys, ShortestText(config.keyframes_every_s).c_str(),
                scene.first_key_s, scene.last_key_s, scene.frames, scene.last_frame_s, scene.nq, scene.nmocap, scene.people);
  std::cout << line;
  std::cout << "  MuJoCo 2.2.2 sets no limit on keys (each: nq qpos, 3 x nmocap mpos, 4 x nmocap mquat values, a unique "
               "name), but compiles them in time growing with the square of their count: at most "
            << config.max_keys << " keys here\n";
  if (scenario.head.ClosedLoop()) {
    std::cout << "  note: head.controller " << scenario.head.controller.name
              << " steers from the tracker's output; the keys hold the tour's own head (open loop)\n";
  }
  std::cout << "  view: mujoco-simulate " << out.string() << "  (Simulation panel: Key slider, Load key)\n";
}

}  // namespace

void AddSceneCommand(CLI::App& app) {
  auto args = std::make_shared<SceneArguments>();
  CLI::App* cmd = app.add_subcommand("scene", std::string(CommandSummary("scene")));
  cmd->add_option("scenario", args->scenario, "Scenario YAML file (see scenarios/)")->required();
  cmd->add_option("--out", args->out, "MJCF file to write (replaced when it is an earlier export)")->required();
  cmd->add_option("--keyframes-every", args->keyframes_every_s, "A keyframe every this many seconds of tour (>= one frame)")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the round (tour, visitors); default: the scenario's");
  cmd->add_option("--duration", args->duration_s, "Stop after this many seconds of tour; default: the scenario's");
  cmd->callback([args] { RunScene(*args); });
}

}  // namespace tgrsim::apps
