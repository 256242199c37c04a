#pragma once

// `tgrsim scene`: a scenario's tour world as one standalone MJCF file with the tour's state as
// keyframes, for MuJoCo's own viewer (scenes/README.md).

#include <string>

#include "harness/scenario.h"

namespace tgrsim::harness {

// How often the exported scene keeps the tour's state.
struct SceneExportConfig {
  double keyframes_every_s{1.0};  // a key at the first frame at or after each multiple of this (s)
  // MuJoCo 2.2.2 sets no limit on the number of keys, but its compile time grows about with the
  // square of it: 20000 named keys of a small model compile in 0.6 s, 200000 in 200 s (measured
  // with Debian's libmujoco 2.2.2-3).
  int max_keys{20000};

  // Throws InputError naming the period unless it is finite, positive and at least one frame at
  // frame_rate_hz (two keys could otherwise fall on one frame), or max_keys when below 1.
  void ValidateOrThrow(double frame_rate_hz) const;
};

// An exported scene and what it holds.
struct SceneExport {
  std::string mjcf;  // the world's MJCF (sim::World::mjcf()) with a <keyframe> section
  int keys{0};
  int frames{0};             // frames of the sequence the keys were taken from
  double last_frame_s{0.0};  // tour time of its last frame
  double first_key_s{0.0};   // tour time of the first and the last key
  double last_key_s{0.0};
  int nq{0};      // each key's qpos values (the robot's pan and tilt, the people's joints)
  int nmocap{0};  // each key's mocap bodies (the robot's base, one root per person)
  int people{0};  // the group and the strangers
};

// Builds the scenario's world (SequenceWorldConfig), steps it frame by frame as SequenceGenerator
// does with no head controller (the tour's own head, the scenario's scripted actions; nothing is
// rendered) and keeps a key at the first frame at or after each multiple of
// config.keyframes_every_s: floor(last_frame_s / keyframes_every_s) + 1 keys, the first at time 0.
// Each key is named by its time and the tour's phase ("t12.0 greeting", "t40.04 dwell_E1") and holds
// qpos, mpos and mquat. The text is checked to reference no files and to compile with its keys.
// Throws InputError naming a bad value (the scenario's or the config's).
SceneExport ExportScene(const Scenario& scenario, const SceneExportConfig& config);

// Returns a time in seconds to the millisecond without trailing zeros, one decimal kept ("12.0",
// "40.04").
std::string MillisecondText(double time_s);

// Returns a key's name: "t" MillisecondText(time_s), a space and the phase ("t12.0 greeting").
std::string KeyName(double time_s, const std::string& phase);

}  // namespace tgrsim::harness
