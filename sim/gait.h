#pragma once

namespace tgrsim::sim {

// Joint angles of one body pose (rad); positive hip, shoulder and elbow angles swing forward,
// knees bend backward (negative).
struct GaitPose {
  double hip_left{0.0}, hip_right{0.0};
  double knee_left{0.0}, knee_right{0.0};
  double shoulder_left{0.0}, shoulder_right{0.0};
  double elbow_left{0.1}, elbow_right{0.1};
};

// Parameters of the walking gait.
struct GaitConfig {
  double step_length_ratio{0.415};  // step length / height at normal speed (about 0.4 H)
  double normal_speed_mps{1.3};     // speed of that step length
  double hip_amplitude_rad{0.35};   // at normal speed
  double knee_amplitude_rad{0.9};   // swing-phase knee flexion at normal speed
  double arm_ratio{0.6};            // arm swing relative to the opposite leg
  double standing_speed_mps{0.05};  // below this a person stands

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// Returns the stride length (two steps, m) of a person of a height walking at a speed.
double StrideLength(const GaitConfig& config, double height_m, double speed_mps);

// Returns how far the gait phase (rad) advances when a person walks a distance: 2 pi per stride.
double PhaseAdvance(const GaitConfig& config, double height_m, double speed_mps, double distance_m);

// Returns the joint angles at a gait phase for a walking speed; the standing pose below
// standing_speed_mps, amplitudes growing with speed up to 1.2x normal.
GaitPose GaitAngles(const GaitConfig& config, double phase_rad, double speed_mps);

}  // namespace tgrsim::sim
