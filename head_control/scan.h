#pragma once

#include <memory>

#include "head_control/follow_group.h"

namespace tgrsim::head_control {

// Looks for people: when no confirmed track has been in view for lost_s, the head sweeps between
// -sweep_deg and +sweep_deg (each end in turn, from the nearer one); as soon as someone is tracked
// again it hands over to follow_group.
struct ScanConfig {
  double sweep_deg{90.0};   // the sweep's ends (within the joint range)
  double lost_s{1.0};       // nothing tracked for this long starts a sweep
  FollowGroupConfig group;  // once someone is tracked

  void Visit(FieldVisitor& v);
  void ValidateOrThrow(int group_size) const;
};

std::unique_ptr<HeadController> MakeHeadController(const ScanConfig& config, const HeadContext& context);

}  // namespace tgrsim::head_control
