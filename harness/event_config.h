#pragma once

#include "metrics/id_events.h"

namespace tgrsim::harness {

// How a run's identity events are found (metrics/id_events.h), in seconds.
struct EventConfig {
  double iou_threshold{0.5};
  double min_absence_s{1.0};  // a re-appearance follows at least this long out of the ground truth
  double grace_s{2.0};        // the first tracker id within this long after it is judged
  double settle_s{1.0};       // ... and the id it holds this long after it
  double entry_exit_s{1.0};   // id switches this close to an entry or exit count as border transients

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
  // In frames at the given rate.
  metrics::IdEventConfig InFrames(double frame_rate_hz) const;
};

}  // namespace tgrsim::harness
