#pragma once

#include <memory>
#include <string>

#include "camera_model/camera_model.h"
#include "head_control/head_controller.h"

namespace tgrsim::head_control {

// An external controller: `command` runs through /bin/sh for the whole run; each frame it reads
// one line of JSON on stdin (the frame's tracks with their directions, the head's pose, time,
// phase; docs/scenarios.md has the protocol) and answers one line, {"pan_deg": P, "tilt_deg": T}
// and optionally "follow": ID. A command that cannot start, exits, dies, takes longer than
// timeout_s for an answer or answers anything else ends the run with an InputError naming why.
struct CommandControllerConfig {
  std::string command;
  double timeout_s{10.0};  // for each answer (the first one includes the command's start)

  void Visit(FieldVisitor& v);
  void ValidateOrThrow(int group_size) const;
};

std::unique_ptr<HeadController> MakeHeadController(const CommandControllerConfig& config, const HeadContext& context);

// The JSON line a command controller gets for one frame (also for tests and the example).
std::string FormatHeadInputLine(const HeadInput& input, const HeadContext& context, const camera_model::CameraModel& camera);

// Parses a command controller's answer; throws InputError naming what is wrong with it.
HeadTarget ParseHeadAnswer(const std::string& line);

}  // namespace tgrsim::head_control
