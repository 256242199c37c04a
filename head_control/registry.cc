#include "head_control/registry.h"

#include "common/input_error.h"
#include "head_control/command_controller.h"
#include "head_control/follow_group.h"
#include "head_control/follow_person.h"
#include "head_control/scan.h"
#include "head_control/scripted_head.h"

namespace tgrsim::head_control {

const std::vector<HeadControllerEntry>& RegisteredHeadControllers() {
  static const std::vector<HeadControllerEntry> kControllers = {
      {"scripted", "the tour's own head, blind to the tracker (forward, or random at stops)",
       [] { return HeadConfigOf(ScriptedHeadConfig{}); }},
      {"follow_group", "keeps the tracked group in view and centred (dead band)",
       [] { return HeadConfigOf(FollowGroupConfig{}); }},
      {"follow_person", "follows the tracker id the VIP had when first tracked",
       [] { return HeadConfigOf(FollowPersonConfig{}); }},
      {"scan", "sweeps to find people when no one is tracked, then follows the group", [] { return HeadConfigOf(ScanConfig{}); }},
      {"command", "an external process: one JSON line per frame in, pan and tilt out",
       [] { return HeadConfigOf(CommandControllerConfig{}); }},
  };
  return kControllers;
}

std::vector<std::string> HeadControllerNames() {
  std::vector<std::string> names;
  for (const HeadControllerEntry& entry : RegisteredHeadControllers()) names.emplace_back(entry.name);
  return names;
}

HeadControllerSpec MakeHeadControllerSpec(std::string_view name) {
  for (const HeadControllerEntry& entry : RegisteredHeadControllers()) {
    if (name == entry.name) return {entry.name, Cloned<HeadControllerConfig>(entry.make_config())};
  }
  throw InputError("head.controller must be " + JoinChoices(HeadControllerNames()) + ", got '" + std::string(name) + "'");
}

}  // namespace tgrsim::head_control
