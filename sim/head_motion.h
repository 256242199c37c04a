#pragma once

namespace tgrsim::sim {

// Limits of one head axis (pan or tilt) in closed-loop control.
struct AxisLimits {
  double max_rate_rps{0.0};    // > 0
  double max_accel_rps2{0.0};  // > 0
  double min_rad{0.0};         // joint range
  double max_rad{0.0};
};

// The state of one head axis.
struct AxisState {
  double angle_rad{0.0};
  double rate_rps{0.0};
};

// Advances an axis by dt toward target_rad (clamped to the joint range) within its rate and
// acceleration limits: the rate changes by at most max_accel * dt per step, never exceeds
// max_rate, and stays on the discrete braking curve toward the target, so the axis stops at the
// target without overshooting it and never leaves the joint range (starting inside it).
AxisState StepAxis(const AxisState& state, double target_rad, const AxisLimits& limits, double dt_s);

}  // namespace tgrsim::sim
