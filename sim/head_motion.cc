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
  if (std::fabs(landing) <= std::min(dv, limits.max_rate_rps) && std::fabs(landing - state.rate_rps) <= dv) {
    next.rate_rps = landing;
    next.angle_rad = target;
    return next;
  }
  // The fastest rate n dv from which braking by dv per step still stops within |error|: from
  // n = m + f (m whole, 0 <= f <= 1) the steps move by (m + f) dv dt, (m - 1 + f) dv dt, ..., f dv dt,
  // together ((m + 1) f + m (m + 1) / 2) dv dt, which must not pass |error| = E dv dt. So m is the
  // largest whole number with m (m + 1) / 2 <= E and f = min((E - m (m + 1) / 2) / (m + 1), 1).
  const double e = std::fabs(error) / (dv * dt_s);
  double m = std::floor(std::sqrt(0.25 + 2.0 * e) - 0.5);
  if ((m + 1.0) * (m + 2.0) / 2.0 <= e) m += 1.0;  // rounding of the square root, either way
  if (m * (m + 1.0) / 2.0 > e) m -= 1.0;
  const double n = m + std::min((e - m * (m + 1.0) / 2.0) / (m + 1.0), 1.0);
  const double wanted = std::copysign(std::min(n * dv, limits.max_rate_rps), error);
  next.rate_rps = std::clamp(wanted, state.rate_rps - dv, state.rate_rps + dv);
  next.rate_rps = std::clamp(next.rate_rps, -limits.max_rate_rps, limits.max_rate_rps);
  next.angle_rad = state.angle_rad + next.rate_rps * dt_s;
  return next;
}

}  // namespace tgrsim::sim
