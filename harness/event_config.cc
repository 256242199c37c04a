#include "harness/event_config.h"

#include <algorithm>
#include <cmath>

#include "common/input_error.h"

namespace tgrsim::harness {

void EventConfig::ValidateOrThrow() const {
  if (!(iou_threshold > 0.0 && iou_threshold <= 1.0)) {
    throw FieldError(iou_threshold, "events.iou_threshold must lie in (0, 1], got " + ShortestText(iou_threshold));
  }
  if (!(min_absence_s > 0.0 && min_absence_s < 3600.0)) {
    throw FieldError(min_absence_s, "events.min_absence_s must lie in (0, 3600), got " + ShortestText(min_absence_s));
  }
  if (!(grace_s >= 0.0 && grace_s < 3600.0))
    throw FieldError(grace_s, "events.grace_s must lie in [0, 3600), got " + ShortestText(grace_s));
  if (!(settle_s >= 0.0 && settle_s < 3600.0))
    throw FieldError(settle_s, "events.settle_s must lie in [0, 3600), got " + ShortestText(settle_s));
  if (!(entry_exit_s >= 0.0 && entry_exit_s < 3600.0)) {
    throw FieldError(entry_exit_s, "events.entry_exit_s must lie in [0, 3600), got " + ShortestText(entry_exit_s));
  }
}

metrics::IdEventConfig EventConfig::InFrames(double frame_rate_hz) const {
  metrics::IdEventConfig c;
  c.iou_threshold = iou_threshold;
  c.min_absence_frames = std::max(1, static_cast<int>(std::lround(min_absence_s * frame_rate_hz)));
  c.grace_frames = static_cast<int>(std::lround(grace_s * frame_rate_hz));
  c.settle_frames = static_cast<int>(std::lround(settle_s * frame_rate_hz));
  c.entry_exit_frames = static_cast<int>(std::lround(entry_exit_s * frame_rate_hz));
  return c;
}

}  // namespace tgrsim::harness
