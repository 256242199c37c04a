#pragma once

// MJCF keyframes: a model's state written as <key> elements that MuJoCo reads back to the same
// doubles, and the check that an MJCF text stands alone (references no files).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

namespace tgrsim::sim {

// One MJCF <key>: a named state of a model's joints and mocap bodies.
struct Keyframe {
  std::string name;           // unique among the model's keys (MuJoCo refuses repeated names)
  double time_s{0.0};         // the state's time
  std::vector<double> qpos;   // nq joint positions (hinges: rad)
  std::vector<double> mpos;   // 3 x nmocap: the mocap bodies' positions in the world (m)
  std::vector<double> mquat;  // 4 x nmocap: their orientations in the world, MuJoCo's (w, x, y, z)
};

// Returns the keyframe of a model's current state: qpos, mocap_pos and mocap_quat of data.
Keyframe KeyframeOf(const mjModel& model, const mjData& data, std::string name, double time_s);

// Returns the MJCF text with a <keyframe> section holding keys, placed before its closing
// </mujoco>; numbers are written in their shortest round-trip form, so MuJoCo reads back the same
// doubles, and names are XML-escaped. Throws InputError when the text has no </mujoco>.
std::string AppendKeyframes(std::string_view mjcf, std::span<const Keyframe> keys);

// Returns what an MJCF text reads from files besides itself: the values of file attributes
// (file, fileright, ... of meshes, textures, hfields, skins) and of <include file>, in order of
// appearance; empty for a standalone model.
std::vector<std::string> FileReferences(std::string_view mjcf);

// Compiles MJCF text and returns its number of keys; throws InputError naming `name` with
// MuJoCo's message when it does not compile.
int CompiledKeyCount(std::string_view mjcf, std::string_view name);

}  // namespace tgrsim::sim
