#include "sim/world.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/input_error.h"
#include "sim/frames.h"
#include "sim/mujoco_guard.h"

namespace tgrsim::sim {
namespace {

constexpr double kShoulderRadiusPerHeight = 0.13;  // walker radius: half the shoulder width (0.259 H / 2)
constexpr double kTurnRate_rps = 3.0;              // how fast a body turns to face where it goes
constexpr double kMovingSpeed_mps = 0.15;          // faster than this, a person faces its velocity
constexpr double kBehindMargin_m = 0.5;            // "behind the robot": this far behind its centre
constexpr double kNeckLimit_rad = 1.2;             // how far a head turns from the body's facing (~70 deg)
constexpr double kNeckRate_rps = 2.0;              // how fast it turns

constexpr const char* kJointNames[9] = {"neck",          "hip_left",       "hip_right",  "knee_left",  "knee_right",
                                        "shoulder_left", "shoulder_right", "elbow_left", "elbow_right"};

uint64_t SubSeed(uint64_t seed, uint64_t stream) { return seed * 0x9E3779B97F4A7C15ull + stream; }

// Moves a spawn point inside the hall (clear of the walls) and out of the stands, pillars and cases.
Eigen::Vector2d SpawnPoint(const HallConfig& hall, Eigen::Vector2d p_W, double radius_m) {
  const double margin = 0.5 * hall.wall_thickness_m + radius_m + 0.2;
  p_W.x() = std::clamp(p_W.x(), margin, hall.length_m - margin);
  p_W.y() = std::clamp(p_W.y(), margin, hall.width_m - margin);
  for (const Footprint& f : HallFootprints(hall)) {
    const Eigen::Vector2d away = p_W - f.p_W;
    const double clear = f.radius_m + radius_m + 0.2;
    if (away.norm() < clear) p_W = f.p_W + (away.norm() > 1e-9 ? away.normalized() : Eigen::Vector2d::UnitX()) * clear;
  }
  return p_W;
}

}  // namespace

void WorldConfig::ValidateOrThrow() const {
  if (group_size < 5 || group_size > 6) {
    throw FieldError(group_size, "group.size must be 5 or 6, got " + std::to_string(group_size));
  }
  if (shared_outfit < 0 || shared_outfit >= static_cast<int>(SharedOutfits().size())) {
    throw FieldError(shared_outfit, "group.shared_outfit must lie in 0.." + std::to_string(SharedOutfits().size() - 1) +
                                        ", got " + std::to_string(shared_outfit));
  }
  if (!(frame_rate_hz >= 1.0 && frame_rate_hz <= 120.0)) {
    throw FieldError(frame_rate_hz, "frame_rate_hz must lie in 1..120, got " + ShortestText(frame_rate_hz));
  }
  if (crowd_substeps < 1 || crowd_substeps > 50) {
    throw FieldError(crowd_substeps, "crowd_substeps must lie in 1..50, got " + std::to_string(crowd_substeps));
  }
  hall.ValidateOrThrow();
  script.ValidateOrThrow(hall, group_size);
  robot.ValidateOrThrow();
  tour.ValidateOrThrow();
  visitors.ValidateOrThrow();
  crowd.ValidateOrThrow();
  gait.ValidateOrThrow();
}

World::World(const WorldConfig& config)
    : config_(config), rng_(SubSeed(config.seed, 1)), tour_(config.hall, config.tour, SubSeed(config.seed, 2)) {
  config_.ValidateOrThrow();
  // looks and clothes come from the group's streams, so that a group keeps its people across rounds
  std::mt19937_64 looks(SubSeed(config_.group_seed, 3));
  std::mt19937_64 clothes(SubSeed(config_.group_seed, 4));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const TourState& start = tour_.state();
  const Eigen::Vector2d forward(std::cos(start.heading_rad), std::sin(start.heading_rad));
  for (int k = 0; k < config_.group_size; ++k) {
    Person person;
    person.id = k + 1;
    person.look = SampleLook(looks);
    person.outfit =
        config_.same_cloth ? SharedOutfits()[static_cast<size_t>(config_.shared_outfit)] : SampleCasualOutfit(clothes);
    person.walker.radius_m = kShoulderRadiusPerHeight * person.look.height_m * person.look.build;
    person.walker.group = 0;
    // arriving from in front of the robot, spread out, inside the hall and clear of its objects
    const Eigen::Vector2d left(-forward.y(), forward.x());
    person.walker.p_W =
        SpawnPoint(config_.hall, start.p_W + (3.0 + 0.8 * (k / 3)) * forward + (static_cast<double>(k % 3) - 1.0) * 0.8 * left,
                   person.walker.radius_m);
    person.walker.goal_W = person.walker.p_W;
    person.heading_rad = std::atan2(-forward.y(), -forward.x());
    person.gait_phase_rad = 2.0 * std::numbers::pi * unit(rng_);
    people_.push_back(person);
  }
  // strangers: looks and clothes of their own streams, so that the group stays the same people
  std::mt19937_64 stranger_looks(SubSeed(config_.group_seed, 5));
  std::mt19937_64 stranger_clothes(SubSeed(config_.group_seed, 6));
  for (size_t k = 0; k < config_.script.strangers.size(); ++k) {
    const Stranger& stranger = config_.script.strangers[k];
    Person person;
    person.id = kStrangerIdBase + static_cast<int>(k) + 1;
    person.look = SampleLook(stranger_looks);
    const Outfit own = SampleCasualOutfit(stranger_clothes);
    person.outfit = own;
    if (stranger.outfit == "group") {
      person.outfit = people_.front().outfit;  // the shared outfit, or (a casual group) person 1's clothes
    } else {
      for (const Outfit& shared : SharedOutfits()) {
        if (shared.name == stranger.outfit) person.outfit = shared;
      }
    }
    person.walker.radius_m = kShoulderRadiusPerHeight * person.look.height_m * person.look.build;
    person.walker.group = -1;
    person.walker.p_W = SpawnPoint(config_.hall, stranger.start_W, person.walker.radius_m);
    person.walker.goal_W = person.walker.p_W;
    person.walker.desired_speed_mps = 0.0;
    person.heading_rad = 0.0;
    person.gait_phase_rad = 0.0;
    people_.push_back(person);
  }
  if (!config_.script.Empty()) script_ = std::make_unique<ScriptRunner>(config_.script, config_.hall);

  // compose and compile
  mjcf_ =
      "<mujoco model=\"tgrsim_tour\">\n<visual><map znear=\"0.01\" zfar=\"60\"/><quality numslices=\"16\" "
      "numstacks=\"8\"/></visual>\n<asset>\n" +
      HallAssetXml() + "</asset>\n<worldbody>\n" + HallWorldXml(config_.hall) + RobotBodyXml(config_.robot);
  for (const Person& person : people_) mjcf_ += PersonBodyXml(person.id, person.look, person.outfit);
  mjcf_ += "</worldbody>\n</mujoco>\n";
  model_ = LoadModelFromXml(mjcf_, "tour.xml");
  data_ = MakeData(*model_);

  const mjModel& m = *model_;
  robot_mocap_ = m.body_mocapid[mj_name2id(&m, mjOBJ_BODY, kRobotBaseBody)];
  pan_qpos_ = m.jnt_qposadr[mj_name2id(&m, mjOBJ_JOINT, kRobotPanJoint)];
  tilt_qpos_ = m.jnt_qposadr[mj_name2id(&m, mjOBJ_JOINT, kRobotTiltJoint)];
  for (Person& person : people_) {
    person.body_id = mj_name2id(&m, mjOBJ_BODY, ("person" + std::to_string(person.id)).c_str());
    std::array<int, 9> adr{};
    for (size_t j = 0; j < adr.size(); ++j) {
      adr[j] = m.jnt_qposadr[mj_name2id(&m, mjOBJ_JOINT, PersonJointName(person.id, kJointNames[j]).c_str())];
    }
    joint_qpos_.push_back(adr);
  }
  obstacles_ = HallObstacles(config_.hall);
  obstacles_.push_back({Obstacle::Kind::kCircle, tour_.state().p_W, Eigen::Vector2d::Zero(), config_.robot.base_radius_m});
  footprints_ = HallFootprints(config_.hall);
  WriteState();
}

Eigen::Isometry3d World::CameraPose() const {
  const TourState& s = tour_.state();
  return FisheyeCameraPose(config_.robot, BasePose(s.p_W, s.heading_rad), s.pan_rad, s.tilt_rad);
}

void World::EnableHeadControl(double accel_dps2) {
  constexpr double kRad = std::numbers::pi / 180.0;
  const double rate = config_.tour.head_rate_dps * kRad;
  const double accel = accel_dps2 * kRad;
  const double pan = config_.robot.pan_limit_deg * kRad;
  const double tilt = config_.robot.tilt_limit_deg * kRad;
  tour_.EnableHeadControl({rate, accel, -pan, pan}, {rate, accel, -tilt, tilt});
}

void World::StepFrame() {
  const double dt = 1.0 / config_.frame_rate_hz;
  // the robot sets off once every visitor stands behind it (out of the camera's half space)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  const TourState& before_step = tour_.state();
  const Eigen::Vector2d forward(std::cos(before_step.heading_rad), std::sin(before_step.heading_rad));
  bool all_behind = true;
  const size_t group = static_cast<size_t>(config_.group_size);  // people_[0, group): the group; then strangers
  for (size_t k = 0; k < group; ++k) {
    const Person& p = people_[k];
    centre += p.walker.p_W / static_cast<double>(group);
    all_behind = all_behind && (p.walker.p_W - before_step.p_W).dot(forward) < -kBehindMargin_m;
  }
  tour_.Step(dt, centre, all_behind);
  if (script_ && script_->robot_move().Active() && !tour_.MoveRunning()) script_->RobotMoveDone(tour_.state().time_s);

  std::vector<Walker> walkers;
  for (size_t k = 0; k < group; ++k) walkers.push_back(people_[k].walker);
  UpdateVisitorGoals(config_.visitors, config_.hall, footprints_, tour_.state(), config_.tour, rng_, intents_, walkers);
  for (size_t k = group; k < people_.size(); ++k) {
    Walker w = people_[k].walker;  // a stranger stands where it is unless an action moves it
    w.goal_W = w.p_W;
    w.desired_speed_mps = 0.0;
    walkers.push_back(w);
  }
  if (script_) {
    ScriptView view;
    const TourState& s = tour_.state();
    view.time_s = s.time_s;
    view.phase = PhaseLabel(s, config_.hall);
    view.X_WC = CameraPose();
    view.robot_p_W = s.p_W;
    view.robot_heading_rad = s.heading_rad;
    view.pan_rad = s.pan_rad;
    for (const Person& p : people_) {
      view.ids.push_back(p.id);
      view.head_W.emplace_back(p.walker.p_W.x(), p.walker.p_W.y(), HeadCentreHeight(p.look));
    }
    const bool moving_before = script_->robot_move().Active();
    script_->Step(view, walkers);
    if (!moving_before && script_->robot_move().Active()) tour_.StartMove(script_->robot_move());
  }
  obstacles_.back().a_W = tour_.state().p_W;  // the robot is an obstacle too
  const double sub_dt = dt / config_.crowd_substeps;
  std::vector<Eigen::Vector2d> before;
  for (const Walker& w : walkers) before.push_back(w.p_W);
  for (int k = 0; k < config_.crowd_substeps; ++k) StepSocialForce(config_.crowd, obstacles_, sub_dt, walkers);

  for (size_t k = 0; k < people_.size(); ++k) {
    Person& person = people_[k];
    person.walker = walkers[k];
    const double distance = (walkers[k].p_W - before[k]).norm();
    const double speed = distance / dt;
    person.gait_phase_rad += PhaseAdvance(config_.gait, person.look.height_m, speed, distance);
    // face where one walks; standing, face the robot (or, scripted, away from it)
    Eigen::Vector2d facing =
        speed > kMovingSpeed_mps ? Eigen::Vector2d(walkers[k].v_W) : Eigen::Vector2d(tour_.state().p_W - walkers[k].p_W);
    if (script_ && speed <= kMovingSpeed_mps && script_->FacingOf(k) == Facing::kAway) facing = -facing;
    if (facing.norm() > 1e-6) {
      const double target = std::atan2(facing.y(), facing.x());
      const double error = std::remainder(target - person.heading_rad, 2.0 * std::numbers::pi);
      person.heading_rad += std::clamp(error, -kTurnRate_rps * dt, kTurnRate_rps * dt);
    }
    // standing at a stop, a visitor looks at the exhibit (or, greeting, at the robot); walking,
    // ahead: the head turns within the neck's limits, so the head-shoulder view changes
    double neck_target = 0.0;
    const TourState& tour = tour_.state();
    if (speed <= kMovingSpeed_mps && (tour.phase == TourPhase::kDwell || tour.phase == TourPhase::kGreeting)) {
      const Eigen::Vector2d look_at = tour.phase == TourPhase::kDwell && tour.stop >= 1
                                          ? config_.hall.exhibits[static_cast<size_t>(tour.stop - 1)].p_W
                                          : tour.p_W;
      const Eigen::Vector2d to = look_at - walkers[k].p_W;
      if (to.norm() > 1e-6) {
        neck_target = std::clamp(std::remainder(std::atan2(to.y(), to.x()) - person.heading_rad, 2.0 * std::numbers::pi),
                                 -kNeckLimit_rad, kNeckLimit_rad);
      }
    }
    person.neck_yaw_rad += std::clamp(neck_target - person.neck_yaw_rad, -kNeckRate_rps * dt, kNeckRate_rps * dt);
  }
  WriteState();
}

const std::vector<ActionRecord>& World::script_records() const {
  static const std::vector<ActionRecord> kNone;
  return script_ ? script_->records() : kNone;
}

void World::WriteState() {
  mjData& d = *data_;
  const TourState& s = tour_.state();
  d.mocap_pos[3 * robot_mocap_] = s.p_W.x();
  d.mocap_pos[3 * robot_mocap_ + 1] = s.p_W.y();
  d.mocap_pos[3 * robot_mocap_ + 2] = 0.0;
  QuaternionToMujoco(Eigen::Quaterniond(Eigen::AngleAxisd(s.heading_rad, Eigen::Vector3d::UnitZ())),
                     &d.mocap_quat[4 * robot_mocap_]);
  d.qpos[pan_qpos_] = s.pan_rad;
  d.qpos[tilt_qpos_] = s.tilt_rad;
  for (size_t k = 0; k < people_.size(); ++k) {
    const Person& person = people_[k];
    const int mocap = model_->body_mocapid[person.body_id];
    d.mocap_pos[3 * mocap] = person.walker.p_W.x();
    d.mocap_pos[3 * mocap + 1] = person.walker.p_W.y();
    d.mocap_pos[3 * mocap + 2] = 0.0;
    QuaternionToMujoco(Eigen::Quaterniond(Eigen::AngleAxisd(person.heading_rad, Eigen::Vector3d::UnitZ())),
                       &d.mocap_quat[4 * mocap]);
    const GaitPose pose = GaitAngles(config_.gait, person.gait_phase_rad, person.walker.v_W.norm());
    const double angles[9] = {person.neck_yaw_rad, pose.hip_left,       pose.hip_right,  pose.knee_left,  pose.knee_right,
                              pose.shoulder_left,  pose.shoulder_right, pose.elbow_left, pose.elbow_right};
    for (size_t j = 0; j < 9; ++j) d.qpos[joint_qpos_[k][j]] = angles[j];
  }
  mjModel* m = model_.get();
  mjData* raw = data_.get();
  GuardMujoco("mj_kinematics", [&] { mj_kinematics(m, raw); });
}

}  // namespace tgrsim::sim
