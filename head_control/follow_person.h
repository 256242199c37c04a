#pragma once

#include <memory>

#include "head_control/follow_group.h"

namespace tgrsim::head_control {

// Follows one person, the VIP (a ground-truth id of the group): until the VIP is first tracked it
// keeps the group in view (follow_group); from then on it follows the tracker id the VIP had then
// (HeadInput::vip_track_id), and only that id: when the tracker hands that id to someone else the
// head follows them, as a real robot would; while the id is not tracked the head holds its last
// target (where the id was last seen).
struct FollowPersonConfig {
  int vip{1};                 // ground-truth id of the person to follow (1..group size)
  double dead_band_deg{5.0};  // the followed box may move this far from the target first
  FollowGroupConfig group;    // until the VIP is tracked

  void Visit(FieldVisitor& v);
  void ValidateOrThrow(int group_size) const;
  int Vip() const { return vip; }
};

std::unique_ptr<HeadController> MakeHeadController(const FollowPersonConfig& config, const HeadContext& context);

}  // namespace tgrsim::head_control
