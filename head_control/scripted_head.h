#pragma once

#include <memory>

#include "head_control/head_controller.h"

namespace tgrsim::head_control {

// Today's head, blind to the tracker: the tour's own poses (forward, or turning at random at stops,
// as in the paper's recordings; sim::TourScript). The default: a scenario with it behaves as one
// without a head section.
struct ScriptedHeadConfig {
  static constexpr bool kClosedLoop = false;
  void Visit(FieldVisitor&) {}
  void ValidateOrThrow(int) const {}
};

inline std::unique_ptr<HeadController> MakeHeadController(const ScriptedHeadConfig&, const HeadContext&) { return nullptr; }

}  // namespace tgrsim::head_control
