#pragma once

#include "tracker/detection.h"

namespace tgrsim::tracker {

// A track as a tracker reports it for one frame.
struct TrackBox {
  int id{0};
  Tlwh box;  // the tracker's box after this frame's update (0-based image pixels)
};

}  // namespace tgrsim::tracker
