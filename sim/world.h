#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/gait.h"
#include "sim/hall.h"
#include "sim/mujoco_model.h"
#include "sim/person.h"
#include "sim/robot.h"
#include "sim/script.h"
#include "sim/social_force.h"
#include "sim/tour.h"
#include "sim/visitors.h"

namespace tgrsim::sim {

// Everything that makes one tour round.
struct WorldConfig {
  HallConfig hall;
  RobotConfig robot;
  TourConfig tour;
  VisitorConfig visitors;
  SocialForceConfig crowd;
  GaitConfig gait;
  int group_size{5};       // 5 or 6, as TGRDB
  bool same_cloth{false};  // everyone wears shared_outfit (else each their own clothes)
  int shared_outfit{0};    // index into SharedOutfits()
  double frame_rate_hz{25.0};
  int crowd_substeps{4};   // social force steps per frame (stiff contact forces)
  uint64_t seed{1};        // the round's draws (tour, visitors) come from here
  uint64_t group_seed{1};  // the people's looks and casual clothes: one group, many rounds
  ScriptConfig script;     // scripted actions and strangers (empty: the crowd model alone)

  // Throws InputError naming a bad value (group size outside 5-6, ...), and validates the parts.
  void ValidateOrThrow() const;
};

// One visitor.
struct Person {
  int id{0};  // 1-based, never changes
  PersonLook look;
  Outfit outfit;
  Walker walker;            // crowd state (position, velocity, goal)
  double heading_rad{0.0};  // body facing about +z
  double gait_phase_rad{0.0};
  double neck_yaw_rad{0.0};  // head turned left (+) or right (-) of the body's facing
  int body_id{-1};           // MuJoCo root body
};

// The tour world: composes the MJCF (hall, robot, people), owns the model and state, and advances
// the tour script, the visitors, the crowd model and the gait one video frame at a time.
class World {
 public:
  // Draws the people's looks and clothes from the seed, composes and compiles the model.
  explicit World(const WorldConfig& config);

  // Advances one frame (1 / frame_rate_hz) and updates the MuJoCo state (mocap poses, joints).
  void StepFrame();

  // Hands the head to a closed-loop controller (TourScript::EnableHeadControl): from the next frame
  // on it follows CommandHead's pan and tilt targets within tour.head_rate_dps, accel_dps2 and the
  // robot's joint limits (robot.pan_limit_deg, tilt_limit_deg).
  void EnableHeadControl(double accel_dps2);
  void CommandHead(double pan_rad, double tilt_rad) { tour_.CommandHead(pan_rad, tilt_rad); }

  // Returns whether the tour is over.
  bool Finished() const { return tour_.state().phase == TourPhase::kFinished; }
  // Returns the tour state (time, phase, robot pose, head).
  const TourState& tour() const { return tour_.state(); }
  // Returns the visitors: the group (ids 1..group_size), then the strangers (kStrangerIdBase + k).
  const std::vector<Person>& people() const { return people_; }
  // Returns what each scripted action did so far (one record per action of config().script).
  const std::vector<ActionRecord>& script_records() const;
  // Returns the optical camera pose X_WC of the fisheye.
  Eigen::Isometry3d CameraPose() const;
  // Returns the compiled model and its state.
  mjModel& model() { return *model_; }
  mjData& data() { return *data_; }
  // Returns the MJCF text the world compiled.
  const std::string& mjcf() const { return mjcf_; }
  // Returns the configuration.
  const WorldConfig& config() const { return config_; }

 private:
  void WriteState();

  WorldConfig config_;
  std::mt19937_64 rng_;
  TourScript tour_;
  std::vector<Person> people_;
  std::unique_ptr<ScriptRunner> script_;  // only with a script
  std::vector<VisitorIntent> intents_;
  std::vector<Obstacle> obstacles_;    // the hall's, then the robot's footprint (moved every frame)
  std::vector<Footprint> footprints_;  // stands, pillars, cases: where visitors' goals may not be
  std::string mjcf_;
  ModelPtr model_;
  DataPtr data_;
  int robot_mocap_{-1};
  int pan_qpos_{-1};
  int tilt_qpos_{-1};
  std::vector<std::array<int, 9>> joint_qpos_;  // per person: neck, hip l/r, knee l/r, shoulder l/r, elbow l/r
};

}  // namespace tgrsim::sim
