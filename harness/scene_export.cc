#include "harness/scene_export.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "common/input_error.h"
#include "harness/generate.h"
#include "sim/keyframes.h"
#include "sim/world.h"

namespace tgrsim::harness {
namespace {

// The tour's clock adds one frame's dt at a time: a frame counts as at a key's time this close.
constexpr double kKeyTimeTolerance_s = 1e-6;

}  // namespace

void SceneExportConfig::ValidateOrThrow(double frame_rate_hz) const {
  if (!(keyframes_every_s > 0.0) || !std::isfinite(keyframes_every_s)) {
    throw FieldError(keyframes_every_s,
                     "a keyframe every " + ShortestText(keyframes_every_s) + " s: the period must be positive");
  }
  const double frame_s = 1.0 / frame_rate_hz;
  if (keyframes_every_s < frame_s * (1.0 - 1e-9)) {
    throw FieldError(keyframes_every_s, "a keyframe every " + ShortestText(keyframes_every_s) +
                                            " s is more often than the frames (one every " + ShortestText(frame_s) +
                                            " s at frame_rate_hz " + ShortestText(frame_rate_hz) +
                                            "): two keys would fall on one frame");
  }
  if (max_keys < 1) throw FieldError(max_keys, "max_keys must be at least 1, got " + std::to_string(max_keys));
}

std::string MillisecondText(double time_s) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.3f", time_s);
  std::string time = text;
  while (time.size() >= 2 && time.back() == '0' && time[time.size() - 2] != '.') time.pop_back();
  return time;
}

std::string KeyName(double time_s, const std::string& phase) { return "t" + MillisecondText(time_s) + " " + phase; }

SceneExport ExportScene(const Scenario& scenario, const SceneExportConfig& config) {
  const sim::WorldConfig world_config = SequenceWorldConfig(scenario);
  config.ValidateOrThrow(world_config.frame_rate_hz);
  sim::World world(world_config);

  // the frames of the sequence `tgrsim generate` writes; a key at the first frame at or after each
  // multiple of the period
  SceneExport out;
  std::vector<sim::Keyframe> keys;
  while (StepToNextFrame(scenario, out.frames, world)) {
    ++out.frames;
    const sim::TourState& tour = world.tour();
    out.last_frame_s = tour.time_s;
    const double next_key_s = static_cast<double>(keys.size()) * config.keyframes_every_s;
    if (tour.time_s < next_key_s - kKeyTimeTolerance_s) continue;
    if (static_cast<int>(keys.size()) >= config.max_keys) {
      throw InputError("scenario '" + scenario.name + "': a keyframe every " + ShortestText(config.keyframes_every_s) +
                       " s makes more than " + std::to_string(config.max_keys) + " keys (the tour reached " +
                       MillisecondText(tour.time_s) + " s); take a longer period or a shorter duration");
    }
    keys.push_back(sim::KeyframeOf(world.model(), world.data(), KeyName(tour.time_s, sim::PhaseLabel(tour, world_config.hall)),
                                   tour.time_s));
  }
  if (keys.empty()) throw InputError("scenario '" + scenario.name + "': the sequence has no frames");

  // the world is composed in memory from its configs; a file it read would not travel with the export
  const std::vector<std::string> files = sim::FileReferences(world.mjcf());
  if (!files.empty()) {
    throw std::logic_error("the tour world's MJCF reads " + files.front() + " (and " + std::to_string(files.size() - 1) +
                           " more files): the exported scene would not stand alone");
  }
  out.mjcf = sim::AppendKeyframes(world.mjcf(), keys);
  out.keys = static_cast<int>(keys.size());
  out.first_key_s = keys.front().time_s;
  out.last_key_s = keys.back().time_s;
  out.nq = static_cast<int>(keys.front().qpos.size());
  out.nmocap = static_cast<int>(keys.front().mpos.size() / 3);
  out.people = static_cast<int>(world.people().size());

  // MuJoCo compiles the text with its keys, or nothing is handed out
  int compiled_keys = 0;
  try {
    compiled_keys = sim::CompiledKeyCount(out.mjcf, "scene.xml");
  } catch (const InputError& error) {
    throw std::logic_error(std::string("the exported scene does not compile: ") + error.what());
  }
  if (compiled_keys != out.keys) {
    throw std::logic_error("the exported scene compiles to " + std::to_string(compiled_keys) + " keys, not " +
                           std::to_string(out.keys));
  }
  return out;
}

}  // namespace tgrsim::harness
