#include "apps/run_command.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "apps/commands.h"
#include "apps/tracking_flags.h"
#include "common/input_error.h"
#include "harness/run.h"
#include "harness/scenario.h"
#include "head_control/registry.h"

namespace tgrsim::apps {
namespace {

namespace fs = std::filesystem;

struct RunArguments {
  std::string scenario;
  std::string out;
  std::string tracker_output;
  std::string tracker_command;
  bool no_video{false};
  int overlay_width_px{harness::RunOptions{}.overlay_width_px};
  bool overlay_mpeg4{false};
  std::optional<uint64_t> seed;
  std::optional<double> duration_s;
  std::string head;
  TrackingFlags flags;
};

// A progress line on stderr (rewritten on a terminal, every 500 frames otherwise): frames done,
// frames per second, tour time and phase, and the time left when the length is known.
std::function<void(int, double, const std::string&)> RunProgress(const harness::Scenario& scenario) {
  const bool terminal = isatty(fileno(stderr)) != 0;
  const auto start = std::chrono::steady_clock::now();
  const int expected = scenario.duration_s > 0.0 ? static_cast<int>(scenario.duration_s * scenario.world.frame_rate_hz) : 0;
  const std::string name = scenario.name;
  return [=](int frames, double time_s, const std::string& phase) {
    if (!(terminal ? frames % 10 == 0 : frames % 500 == 0)) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double fps = frames / std::max(elapsed, 1e-9);
    char line[200];
    if (expected > 0) {
      const int width = 24;
      const int filled = std::min(width, frames * width / expected);
      std::snprintf(line, sizeof(line), "%s [%s%s] %d/%d frames, %.1f fps, %.0f s left (%s)", name.c_str(),
                    std::string(static_cast<size_t>(filled), '#').c_str(),
                    std::string(static_cast<size_t>(width - filled), '.').c_str(), frames, expected, fps,
                    std::max(0, expected - frames) / std::max(fps, 1e-9), phase.c_str());
    } else {
      std::snprintf(line, sizeof(line), "%s: %d frames, %.1f fps, tour time %.0f s (%s; the whole tour)", name.c_str(), frames,
                    fps, time_s, phase.c_str());
    }
    std::fprintf(stderr, terminal ? "\r%-110s" : "%s\n", line);
  };
}

void RunRun(const RunArguments& args) {
  harness::Scenario scenario = harness::ReadScenarioFile(args.scenario);
  if (args.seed) scenario.world.seed = *args.seed;
  if (args.duration_s) {
    if (!(*args.duration_s > 0.0)) throw InputError("run: --duration must be positive, got " + ShortestText(*args.duration_s));
    scenario.duration_s = *args.duration_s;
  }
  scenario.tracking = args.flags.Apply(scenario.tracking);
  if (!args.head.empty()) {
    // another controller starts from its defaults; the scenario's own keeps its keys
    if (args.head != scenario.head.controller.name) scenario.head.controller = head_control::MakeHeadControllerSpec(args.head);
    scenario.head.given = true;
  }
  harness::RunOptions options;
  options.report_dir = args.out.empty() ? fs::path("tgrsim-runs") / scenario.name : fs::path(args.out);
  options.video = !args.no_video;
  options.overlay_width_px = args.overlay_width_px;
  options.overlay_mpeg4 = args.overlay_mpeg4;
  options.tracker_output = args.tracker_output;
  options.tracker_command = args.tracker_command;
  options.progress = RunProgress(scenario);
  const harness::RunResult result = harness::RunScenario(scenario, options);
  if (isatty(fileno(stderr)) != 0) std::fprintf(stderr, "\n");
  std::cout << harness::FormatRunSummary(scenario, result);
  const harness::RunTimings& t = result.timings;
  char line[400];
  std::snprintf(line, sizeof(line),
                "%d frames in %.1f s (%.1f fps): simulate %.1f s, render %.1f s, ground truth %.1f s, detect %.1f s, "
                "appearance %.1f s, track %.1f s, external tracker %.1f s, score %.1f s, report %.1f s\n",
                t.frames, t.total_s, t.frames / std::max(t.total_s, 1e-9), t.simulate_s, t.render_s, t.ground_truth_s, t.detect_s,
                t.embed_s, t.track_s, t.external_s, t.score_s, t.report_s);
  std::cout << line << "Report: " << options.report_dir.string() << " (metrics.json, summary.txt, events.csv, id_timeline.png"
            << (options.video ? ", overlay.mp4" : "") << ")\n";
  if (result.replay_differs) {
    throw ReplayDiffers(scenario.name +
                        ": the replay's ground truth or tracks differ from the fingerprints in its replay section");
  }
  if (result.outcome == harness::RunOutcome::kFailed) throw ScenarioFailed(scenario.name + ": a pass criterion failed");
  if (result.outcome == harness::RunOutcome::kNotRealised) {
    throw PremiseFailed(scenario.name +
                        ": a scripted event did not happen or a criterion judged nothing: the run tested nothing");
  }
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArguments>();
  CLI::App* cmd = app.add_subcommand("run", std::string(CommandSummary("run")));
  cmd->add_option("scenario", args->scenario, "Scenario YAML (docs/scenarios.md)")->required();
  cmd->add_option("--out", args->out, "Report folder (default: tgrsim-runs/<scenario name>)");
  cmd->add_option("--tracker-output", args->tracker_output,
                  "Score this MOTChallenge tracker file (another tracker's output for the generated sequence) "
                  "instead of running the built-in tracker");
  cmd->add_option("--tracker-command", args->tracker_command,
                  "Run this tracker instead: called as COMMAND SEQUENCE_DIR OUTPUT_FILE, it reads img1/, seqinfo.ini "
                  "and det/det_wb.txt, det/det_hs.txt and writes MOTChallenge tracks (docs/scenarios.md)");
  cmd->add_flag("--no-video", args->no_video, "Leave out overlay.mp4");
  cmd->add_option("--overlay-width", args->overlay_width_px,
                  "Width of overlay.mp4 in pixels (its height keeps the frame's aspect; 0: the frame's size)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("--overlay-mpeg4", args->overlay_mpeg4,
                "Write overlay.mp4 as MPEG-4 part 2 (mp4v, as reports before H.264 were) instead of H.264");
  cmd->add_option("--seed", args->seed, "Seed of the round (the scenario's seed otherwise)");
  cmd->add_option("--duration", args->duration_s, "Stop after this many seconds of the tour");
  cmd->add_option("--head", args->head,
                  "Head controller (replaces the scenario's head section's; " + JoinChoices(head_control::HeadControllerNames()) +
                      "): the run reports what the robot saw");
  args->flags.AddTo(cmd, "YAML with detector, embedder and tracker sections that replace the scenario's; flags override it");
  cmd->get_option("--tracker-output")->excludes(cmd->get_option("--tracker-command"));
  cmd->callback([args] { RunRun(*args); });
}

}  // namespace tgrsim::apps
