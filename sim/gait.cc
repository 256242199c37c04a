#include "sim/gait.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {
constexpr double kMaxSpeedScale = 1.2;
constexpr double kMinStrideScale = 0.4;                    // short steps when strolling
constexpr double kKneePhaseLead = std::numbers::pi / 3.0;  // the knee flexes early in the swing
}  // namespace

void GaitConfig::ValidateOrThrow() const {
  const std::pair<const char*, double> positive[] = {{"gait.step_length_ratio", step_length_ratio},
                                                     {"gait.normal_speed_mps", normal_speed_mps},
                                                     {"gait.hip_amplitude_rad", hip_amplitude_rad},
                                                     {"gait.knee_amplitude_rad", knee_amplitude_rad},
                                                     {"gait.arm_ratio", arm_ratio},
                                                     {"gait.standing_speed_mps", standing_speed_mps}};
  for (const auto& [name, value] : positive) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw InputError(std::string(name) + " must be positive, got " + ShortestText(value));
    }
  }
}

double StrideLength(const GaitConfig& c, double height_m, double speed_mps) {
  const double scale = std::clamp(speed_mps / c.normal_speed_mps, kMinStrideScale, kMaxSpeedScale);
  return 2.0 * c.step_length_ratio * height_m * std::sqrt(scale);
}

double PhaseAdvance(const GaitConfig& c, double height_m, double speed_mps, double distance_m) {
  if (speed_mps < c.standing_speed_mps) return 0.0;
  return 2.0 * std::numbers::pi * distance_m / StrideLength(c, height_m, speed_mps);
}

GaitPose GaitAngles(const GaitConfig& c, double phase_rad, double speed_mps) {
  GaitPose pose;
  if (speed_mps < c.standing_speed_mps) return pose;
  const double s = std::min(speed_mps / c.normal_speed_mps, kMaxSpeedScale);
  const double hip = c.hip_amplitude_rad * s * std::sin(phase_rad);
  pose.hip_left = hip;
  pose.hip_right = -hip;
  // each knee flexes while its leg swings forward
  pose.knee_left = -c.knee_amplitude_rad * s * std::max(0.0, std::sin(phase_rad + kKneePhaseLead));
  pose.knee_right = -c.knee_amplitude_rad * s * std::max(0.0, std::sin(phase_rad + kKneePhaseLead + std::numbers::pi));
  // arms swing against the legs
  pose.shoulder_left = -c.arm_ratio * hip;
  pose.shoulder_right = c.arm_ratio * hip;
  pose.elbow_left = 0.1 + 0.25 * s * std::max(0.0, -std::sin(phase_rad));
  pose.elbow_right = 0.1 + 0.25 * s * std::max(0.0, std::sin(phase_rad));
  return pose;
}

}  // namespace tgrsim::sim
