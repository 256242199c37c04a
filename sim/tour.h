#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/hall.h"
#include "sim/head_motion.h"
#include "sim/script.h"

namespace tgrsim::sim {

// The longest a tour may last (90,000 frames at 25 fps): a longer one is refused before it starts,
// or (when its drives take longer than planned) stopped with an InputError when it passes this.
inline constexpr double kMaxTourSeconds = 3600.0;

// Timing and motion of the robot's tour (paper, section III: ~22 s at each exhibit).
struct TourConfig {
  double greeting_s{7.0};         // the group gathers in front of the robot at the start
  double dwell_s{22.0};           // stop at each exhibit
  double dwell_jitter_s{3.0};     // uniform +- jitter of each stop
  double speed_mps{0.8};          // driving speed (walking pace of a guided group)
  double turn_rate_dps{60.0};     // turning in place
  double stop_distance_m{1.3};    // the robot stops this far from the stand, toward the hall centre
  double robot_radius_m{0.35};    // footprint kept clear of walls and obstacles when planning
  double head_rate_dps{40.0};     // pan speed of the head
  double head_hold_min_s{2.0};    // a head pose (forward or random) is held this long at least
  double head_hold_max_s{6.0};    // and at most
  double head_random_share{0.5};  // share of head poses during a stop that turn at random
  double pan_limit_deg{120.0};    // random pans stay within +-this
  double max_tilt_deg{10.0};      // random tilts stay within +-this
  double leave_timeout_s{12.0};   // leaving waits for the group to gather behind at most this long

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// What the tour is doing.
enum class TourPhase { kGreeting, kTransit, kDwell, kFinished };

// The robot's state at one instant.
struct TourState {
  double time_s{0.0};
  TourPhase phase{TourPhase::kGreeting};
  int stop{0};                    // 0 = start, 1..4 = exhibits; during transit: the stop driven to
  Eigen::Vector2d p_W{0.0, 0.0};  // base position on the floor
  double heading_rad{0.0};        // base heading about +z from world +x
  double pan_rad{0.0};
  double tilt_rad{0.0};
  bool leaving{false};  // at the end of a greeting or stop: turning away, waiting for the group
};

// Returns "greeting", "transit_E2", "dwell_E2", "transit_start" or "finished" for a state.
std::string PhaseLabel(const TourState& state, const HallConfig& hall);

// Returns a collision-free polyline from a to b around the hall's pillars, stands and cases (each
// inflated by clearance_m), through points on circles around them (a visibility graph searched
// with Dijkstra); empty when there is none.
std::vector<Eigen::Vector2d> PlanPath(const HallConfig& hall, const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W,
                                      double clearance_m);

// The tour script: start -> E1 -> E2 -> E3 -> E4 -> start. Greets at the start, then for each leg
// turns in place toward the next waypoint (still part of the greeting or stop: the group is in
// view) and drives (transit: the group follows behind, out of view); at an exhibit it turns toward the group and
// stops, its head alternating between looking forward and turning at random. All draws come from
// the generator seeded here.
class TourScript {
 public:
  // Plans the route; throws InputError when a stop point is unreachable or inside an obstacle.
  TourScript(const HallConfig& hall, const TourConfig& config, uint64_t seed);

  // Advances by dt; group_centre_W is where the visitors are (the robot turns to them at a stop);
  // group_behind tells whether they have all gathered behind it (then it sets off, or after
  // leave_timeout_s).
  void Step(double dt_s, const Eigen::Vector2d& group_centre_W, bool group_behind);

  // Returns the current state.
  const TourState& state() const { return state_; }

  // Follows a scripted head or base move (sim/script.h) from the next step on: the head pans
  // through its targets, the base turns through its headings (in the greeting or at a stop only;
  // in transit the base keeps driving and the headings are dropped). MoveRunning() tells when it
  // is done.
  void StartMove(const RobotMove& move) { move_ = move; }
  bool MoveRunning() const { return move_.Active(); }

  // Hands the head to a closed-loop controller from the next step on, for the rest of the tour:
  // in the greeting and at stops the head follows the last CommandHead target, while leaving and
  // driving it looks forward (the robot looks where it goes); either way within the pan and tilt
  // limits (rates from head_rate_dps, accelerations from these). A scripted head or base move
  // still takes the head while it runs. Without this call the head is the tour's own (forward or
  // random poses, as in the paper's recordings).
  void EnableHeadControl(const AxisLimits& pan, const AxisLimits& tilt);
  void CommandHead(double pan_rad, double tilt_rad);
  bool HeadControlled() const { return controlled_; }

  // Returns the floor point where the robot stops for stop k (0 = start, 1..4 = exhibits).
  const Eigen::Vector2d& StopPoint(int stop) const { return stops_[static_cast<size_t>(stop)]; }

 private:
  void StartLeg();
  void StartDriving();
  void StartDwell(const Eigen::Vector2d& group_centre_W);
  void StepHead(double dt_s);

  HallConfig hall_;
  TourConfig config_;
  std::mt19937_64 rng_;
  std::vector<Eigen::Vector2d> stops_;      // start, E1..E4 stop points
  std::vector<Eigen::Vector2d> waypoints_;  // current leg
  size_t next_waypoint_{0};
  bool departing_{false};  // turning toward the next leg at the end of a stop
  double leave_deadline_s_{0.0};
  int next_stop_{0};
  double phase_end_s_{0.0};       // end of greeting or dwell
  double face_heading_rad_{0.0};  // heading to turn to while dwelling
  double head_target_pan_{0.0};
  double head_target_tilt_{0.0};
  double head_hold_until_s_{0.0};
  TourState state_;
  RobotMove move_;
  bool controlled_{false};
  AxisLimits pan_limits_;
  AxisLimits tilt_limits_;
  double pan_rate_rps_{0.0};  // closed loop: the axes' rates
  double tilt_rate_rps_{0.0};
  double command_pan_rad_{0.0};
  double command_tilt_rad_{0.0};
};

}  // namespace tgrsim::sim
