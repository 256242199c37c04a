#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "common/name_table.h"
#include "sim/hall.h"
#include "sim/social_force.h"

namespace tgrsim::sim {

// What a scripted action does (docs/scenarios.md, "Scripted actions", has one example each).
enum class ActionKind {
  kWalkTo,        // walk to a point or a named place, optionally stand there for_s
  kHold,          // stand for_s where one is, facing free, toward or away from the robot
  kHideBehind,    // walk behind a pillar or case as the camera sees it, stay for_s
  kSwap,          // two people exchange places, optionally both hidden behind an obstacle on the way
  kCross,         // walk across the view in front of the robot, optionally in front of another person
  kLeaveView,     // walk out of the field of view on one side, stay for_s, come back on a chosen side
  kLeaveGroup,    // walk far from the group, out of view, for a long time (for_s), then rejoin
  kAtViewBorder,  // stand at the field of view's border (half cut by it) for_s
  kHeadSweep,     // the robot's head pans to +amplitude, -amplitude and back at rate_dps
  kBaseTurn,      // the robot's base turns by angle_deg at rate_dps and back
};
const NameTable<ActionKind>& NamesOf(ActionKind);

// Whether an action moves the robot (no person).
bool IsRobotAction(ActionKind kind);

enum class Facing { kFree, kToward, kAway };  // "free", "toward", "away" (the robot)
const NameTable<Facing>& NamesOf(Facing);

enum class Side { kLeft, kRight };  // "left", "right" as the robot's camera sees it
const NameTable<Side>& NamesOf(Side);

enum class ViewChange { kEnters, kLeaves };  // "enters", "leaves"
const NameTable<ViewChange>& NamesOf(ViewChange);

// One scripted action. It starts at start_s (tour time), or offset_s after the tour phase
// after_phase begins ("greeting", "dwell_E2", "transit_E3"), or offset_s after person after_person
// enters / leaves the view; while it runs it sets its actor's goals (the social-force model still
// resolves contacts), and when it ends the crowd model takes the actor back.
struct ScriptedAction {
  ActionKind kind{ActionKind::kWalkTo};
  int person{0};  // the actor's ground-truth id (group 1..n, strangers kStrangerIdBase + k); 0 for the robot
  double start_s{-1.0};
  std::string after_phase;
  int after_person{0};
  ViewChange view{ViewChange::kEnters};
  double offset_s{0.0};
  std::string place;  // walk_to, hide_behind, swap's `behind`: a named place (PlaceNames())
  Eigen::Vector2d point_W{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  double for_s{0.0};  // how long the action's main hold lasts
  Facing facing{Facing::kFree};
  int with{0};                     // swap: the other person; cross: the person passed in front of (0: none)
  double distance_m{1.6};          // cross: from the camera, along its axis
  double speed_mps{1.0};           // walking speed of the actor(s) (cross: across the view; it walks to its start at 1 m/s)
  Side side{Side::kLeft};          // leave_view, leave_group, at_view_border: which side; cross: where it starts
  Side reenter_side{Side::kLeft};  // leave_view: where it comes back
  double amplitude_deg{90.0};      // head_sweep; base_turn: the angle
  double rate_dps{90.0};           // head_sweep, base_turn
  std::string event;               // the event this action is judged as ("" : not judged)
  int line{0};                     // the action's line in the scenario file (0: not read from one)

  bool HasPoint() const { return point_W.allFinite(); }
  // The people it moves: person, and `with` for a swap.
  std::vector<int> Actors() const;
};

// Strangers' ground-truth ids start here (stranger k: kStrangerIdBase + k), apart from the group's.
inline constexpr int kStrangerIdBase = 100;

// A visitor who is not in the group: stands at start_W until an action moves it.
struct Stranger {
  Eigen::Vector2d start_W{1.0, 1.0};
  std::string outfit{"own"};  // "own" (casual clothes), "group" (the group's outfit), or a shared outfit's name
};

// The script of a scenario (section `script`).
struct ScriptConfig {
  std::vector<Stranger> strangers;
  std::vector<ScriptedAction> actions;
  double view_half_angle_rad{1.5707963267948966};  // the camera's half field of view (view triggers and places)
  std::string file;                                // the scenario file it was read from ("" : none), for messages during the run

  bool Empty() const { return strangers.empty() && actions.empty(); }
  // Throws InputError (FieldError where a field is at fault) naming the first bad value: an
  // unknown person or stranger, a place that does not exist, a walk target inside an obstacle or
  // outside the hall, two actions of one person at once (both with absolute starts), an event name
  // used twice, a trigger on an unknown phase.
  void ValidateOrThrow(const HallConfig& hall, int group_size) const;
};

// Named places: "exhibit E2", "pillar 1", "case 2" (hide_behind: its far side as the camera sees
// it), "beside_robot", "behind_robot", "out_of_view_left", "out_of_view_right", "view_border_left",
// "view_border_right".
std::vector<std::string> PlaceNames(const HallConfig& hall);

// What a scripted action did, for the checks after the run (times in tour seconds, NaN: never).
struct ActionRecord {
  double started_s{std::numeric_limits<double>::quiet_NaN()};
  double ended_s{std::numeric_limits<double>::quiet_NaN()};
  double hold_start_s{std::numeric_limits<double>::quiet_NaN()};  // the main hold (hide, away, at the border, standing)
  double hold_end_s{std::numeric_limits<double>::quiet_NaN()};
  std::vector<Eigen::Vector2d> start_W;   // each actor's position when it started
  std::vector<Eigen::Vector2d> target_W;  // each actor's main target (hide spot, far place, the other's place)
  double robot_start_heading_rad{0.0};
  double robot_start_pan_rad{0.0};
};

// The robot's part of a script: head and base moves the tour follows while they run.
struct RobotMove {
  std::vector<double> pan_targets_rad;  // visited in order at pan_rate
  double pan_rate_rps{0.0};
  std::vector<double> heading_targets_rad;  // absolute headings visited in order at turn_rate
  double turn_rate_rps{0.0};
  bool Active() const { return !pan_targets_rad.empty() || !heading_targets_rad.empty(); }
};

// What the script runner sees of the world each frame.
struct ScriptView {
  double time_s{0.0};
  std::string phase;                                      // PhaseLabel of the tour's state
  Eigen::Isometry3d X_WC{Eigen::Isometry3d::Identity()};  // the camera
  Eigen::Vector2d robot_p_W{0.0, 0.0};
  double robot_heading_rad{0.0};
  double pan_rad{0.0};
  std::vector<int> ids;                 // every person, group then strangers
  std::vector<Eigen::Vector3d> head_W;  // their head centres
};

// Runs a script: starts each action when its trigger fires, turns it into legs (walk to a point,
// stand for a time) resolved against the camera's pose at its start, and steers its actors'
// walkers while it runs. Deterministic: no random draws.
class ScriptRunner {
 public:
  ScriptRunner(const ScriptConfig& config, const HallConfig& hall);

  // Starts the actions whose trigger fired and sets the goals, speeds and group of the walkers of
  // the actors in action (walkers[k] belongs to view.ids[k]). Throws InputError when an action
  // starts while another of its actor's still runs.
  void Step(const ScriptView& view, std::vector<Walker>& walkers);

  // Whether the person (by index into view.ids) is steered by an action, and how it faces then.
  bool Steers(size_t index) const;
  Facing FacingOf(size_t index) const;
  // The robot move to follow now (an empty one when none runs).
  const RobotMove& robot_move() const { return robot_move_; }
  // Called by the world when the tour finished the robot move.
  void RobotMoveDone(double time_s);

  // One record per action of the config, in its order.
  const std::vector<ActionRecord>& records() const { return records_; }

 private:
  struct Leg {
    Eigen::Vector2d goal_W{0.0, 0.0};
    double hold_s{0.0};
    bool main{false};  // its hold is the action's main hold
    Facing facing{Facing::kFree};
    bool plan{true};        // plan a path around obstacles (false: straight, e.g. across the view)
    double speed_mps{0.0};  // 0: the action's speed_mps
  };
  struct Actor {
    int action{-1};  // index of the running action, -1: none
    std::vector<Leg> legs;
    size_t leg{0};
    std::vector<Eigen::Vector2d> path_W;
    size_t waypoint{0};
    double hold_until_s{-1.0};  // holding when >= 0
    double leg_start_s{0.0};
    double leg_deadline_s{0.0};
    double speed_mps{1.0};
    int group{0};      // the walker's crowd group to restore
    bool done{false};  // its legs are over; it waits for the action's other actors
  };

  bool Triggered(const ScriptedAction& action, const ScriptView& view) const;
  void Start(size_t a, const ScriptView& view, std::vector<Walker>& walkers);
  void StartLeg(Actor& actor, const ScriptView& view, const Walker& walker);
  size_t IndexOf(int id, const ScriptView& view) const;
  std::string RunTimeWhere(const ScriptedAction& action) const;  // "file:line: script action hold (line 3)"

  ScriptConfig config_;
  HallConfig hall_;
  std::vector<Footprint> footprints_;
  std::vector<ActionRecord> records_;
  std::vector<char> started_;
  std::vector<Actor> actors_;               // by index into view.ids
  std::vector<char> was_in_view_;           // by index, for the view triggers
  std::vector<double> entered_s_, left_s_;  // last time each person entered / left the view
  std::string last_phase_;
  std::vector<std::pair<std::string, double>> phase_starts_;  // each phase label's first start
  RobotMove robot_move_;
  int robot_action_{-1};
};

}  // namespace tgrsim::sim
