#include "sim/head_motion.h"

#include <algorithm>
#include <cmath>

namespace tgrsim::sim {

AxisState StepAxis(const AxisState& state, double target_rad, const AxisLimits& limits, double dt_s) {
  const double target = std::clamp(target_rad, limits.min_rad, limits.max_rad);
  const double error = target - state.angle_rad;
  const double dv = limits.max_accel_rps2 * dt_s;  // the most the rate may change in one step
  AxisState next;
  // within reach: one step lands on the target at a rate from which the next step can stop
  const double landing = error / dt_s;
  if (std::fabs(landing) <= dv && std::fabs(landing - state.rate_rps) <= dv) {
    next.rate_rps = landing;
    next.angle_rad = target;
    return next;
  }
  // The fastest rate n dv from which braking by dv per step stops within |error| (the steps move
  // by n dv dt, (n - 1) dv dt, ..., dv dt: n (n + 1) / 2 dv dt <= |error|).
  const double n = std::sqrt(0.25 + 2.0 * std::fabs(error) / (dv * dt_s)) - 0.5;
  const double wanted = std::copysign(std::min(n * dv, limits.max_rate_rps), error);
  next.rate_rps = std::clamp(wanted, state.rate_rps - dv, state.rate_rps + dv);
  next.rate_rps = std::clamp(next.rate_rps, -limits.max_rate_rps, limits.max_rate_rps);
  next.angle_rad = state.angle_rad + next.rate_rps * dt_s;
  return next;
}

}  // namespace tgrsim::sim
