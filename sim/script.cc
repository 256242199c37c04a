#include "sim/script.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "common/input_error.h"
#include "sim/person.h"
#include "sim/tour.h"

namespace tgrsim::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kWallMargin_m = 0.6;  // places keep this far from the walls
constexpr double kStandOff_m = 0.45;   // and from a stand, pillar or case
constexpr double kHideGap_m = 0.15;    // a hide spot: this far behind the obstacle's far edge
constexpr double kWaypointReached_m = 0.4;
constexpr double kGoalReached_m = 0.15;
constexpr double kApproachSpeed_mps = 1.0;  // a crossing walks to its start at this pace
constexpr double kSettled_m = 0.03;         // standing: nearer its spot than this, it stands still
constexpr double kSettleSpeed_mps = 0.4;    // else it steps toward it at most this fast,
constexpr double kSettleGain_per_s = 3.0;   // and slower the nearer it is
constexpr double kNearGoal_m = 0.8;         // a walker stopped this close to its goal has arrived
constexpr double kStoppedSpeed_mps = 0.15;
constexpr double kCrossHalfWidth_m = 2.5;  // a crossing starts and ends this far to the side of the axis
constexpr double kOutOfViewDistance_m = 2.5;
constexpr double kOutOfViewBeyond_rad = 35.0 * kDeg;  // out of view: this far past the field of view's edge
constexpr double kReenterInside_rad = 40.0 * kDeg;    // re-entry point: this far inside the edge
constexpr double kBorderDistance_m = 2.2;
constexpr double kFarDistance_m = 6.0;      // leave_group goes this far
constexpr double kRobotClearance_m = 0.45;  // paths keep round the robot's base as round a pillar of this radius

std::string Where(const ScriptedAction& a) {
  return "script action " + std::string(NamesOf(a.kind).Name(a.kind)) +
         (a.line > 0 ? " (line " + std::to_string(a.line) + ")" : "");
}

Eigen::Vector2d Rotate(const Eigen::Vector2d& v, double angle) {
  return {std::cos(angle) * v.x() - std::sin(angle) * v.y(), std::sin(angle) * v.x() + std::cos(angle) * v.y()};
}

Eigen::Vector2d Clear(const HallConfig& hall, const std::vector<Footprint>& footprints, Eigen::Vector2d p) {
  for (int pass = 0; pass < 2; ++pass) {
    p.x() = std::clamp(p.x(), kWallMargin_m, hall.length_m - kWallMargin_m);
    p.y() = std::clamp(p.y(), kWallMargin_m, hall.width_m - kWallMargin_m);
    for (const Footprint& f : footprints) {
      const Eigen::Vector2d d = p - f.p_W;
      const double need = f.radius_m + kStandOff_m;
      if (d.norm() < need) p = f.p_W + (d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(1, 0)) * need;
    }
  }
  return p;
}

// The obstacle a place such as "pillar 2" or "case 1" names, as a footprint; nothing otherwise.
std::optional<Footprint> ObstacleOf(const HallConfig& hall, const std::string& place) {
  const std::vector<Footprint> all = HallFootprints(hall);
  for (const Footprint& f : all) {
    // footprints are named "pillar 2", "display case 1", "exhibit E1"
    if (f.what == place || f.what == "display " + place) return f;
  }
  return std::nullopt;
}

// Standing: the walker settles onto its spot (slower the nearer), so that a place on the view's
// border or behind a pillar is held to a few centimetres, not to the arrival tolerance.
void StandOn(const Eigen::Vector2d& spot_W, Walker& w) {
  const double off_m = (spot_W - w.p_W).norm();
  w.goal_W = spot_W;
  w.desired_speed_mps = off_m > kSettled_m ? std::min(kSettleSpeed_mps, kSettleGain_per_s * off_m) : 0.0;
}

double PathLength(const std::vector<Eigen::Vector2d>& path) {
  double length = 0.0;
  for (size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  return length;
}

}  // namespace

const NameTable<ActionKind>& NamesOf(ActionKind) {
  static const NameTable<ActionKind> kNames = {{ActionKind::kWalkTo, "walk_to"},
                                               {ActionKind::kHold, "hold"},
                                               {ActionKind::kHideBehind, "hide_behind"},
                                               {ActionKind::kSwap, "swap"},
                                               {ActionKind::kCross, "cross"},
                                               {ActionKind::kLeaveView, "leave_view"},
                                               {ActionKind::kLeaveGroup, "leave_group"},
                                               {ActionKind::kAtViewBorder, "at_view_border"},
                                               {ActionKind::kHeadSweep, "head_sweep"},
                                               {ActionKind::kBaseTurn, "base_turn"}};
  return kNames;
}

bool IsRobotAction(ActionKind kind) { return kind == ActionKind::kHeadSweep || kind == ActionKind::kBaseTurn; }

const NameTable<Facing>& NamesOf(Facing) {
  static const NameTable<Facing> kNames = {{Facing::kFree, "free"}, {Facing::kToward, "toward"}, {Facing::kAway, "away"}};
  return kNames;
}
const NameTable<Side>& NamesOf(Side) {
  static const NameTable<Side> kNames = {{Side::kLeft, "left"}, {Side::kRight, "right"}};
  return kNames;
}
const NameTable<ViewChange>& NamesOf(ViewChange) {
  static const NameTable<ViewChange> kNames = {{ViewChange::kEnters, "enters"}, {ViewChange::kLeaves, "leaves"}};
  return kNames;
}

std::vector<int> ScriptedAction::Actors() const {
  if (IsRobotAction(kind)) return {};
  if (kind == ActionKind::kSwap) return {person, with};
  return {person};
}

std::vector<std::string> PlaceNames(const HallConfig& hall) {
  std::vector<std::string> names;
  for (const Exhibit& e : hall.exhibits) names.push_back("exhibit " + e.name);
  for (size_t k = 0; k < hall.pillars.size(); ++k) names.push_back("pillar " + std::to_string(k + 1));
  for (size_t k = 0; k < hall.cases.size(); ++k) names.push_back("case " + std::to_string(k + 1));
  for (const char* n :
       {"beside_robot", "behind_robot", "out_of_view_left", "out_of_view_right", "view_border_left", "view_border_right"}) {
    names.emplace_back(n);
  }
  return names;
}

void ScriptConfig::ValidateOrThrow(const HallConfig& hall, int group_size) const {
  const std::vector<std::string> places = PlaceNames(hall);
  const std::vector<Footprint> footprints = HallFootprints(hall);
  auto known_person = [&](int id) {
    return (id >= 1 && id <= group_size) || (id > kStrangerIdBase && id <= kStrangerIdBase + static_cast<int>(strangers.size()));
  };
  auto person_text = [&](int id) {
    return "person " + std::to_string(id) + " (the group is 1.." + std::to_string(group_size) +
           (strangers.empty() ? std::string(", no strangers")
                              : ", strangers " + std::to_string(kStrangerIdBase + 1) + ".." +
                                    std::to_string(kStrangerIdBase + static_cast<int>(strangers.size()))) +
           ")";
  };
  auto inside_hall = [&](const Eigen::Vector2d& p) {
    const double margin = 0.5 * hall.wall_thickness_m + 0.25;
    return p.x() >= margin && p.x() <= hall.length_m - margin && p.y() >= margin && p.y() <= hall.width_m - margin;
  };
  auto point_text = [](const Eigen::Vector2d& p) { return "(" + ShortestText(p.x()) + ", " + ShortestText(p.y()) + ")"; };
  auto check_point = [&](const auto& field, const Eigen::Vector2d& p, const std::string& what) {
    if (!inside_hall(p)) {
      throw FieldError(field, what + " " + point_text(p) + " lies outside the hall (0..." + ShortestText(hall.length_m) +
                                  " x 0..." + ShortestText(hall.width_m) + " m, walls included)");
    }
    for (const Footprint& f : footprints) {
      if ((p - f.p_W).norm() < f.radius_m + 0.25) {
        throw FieldError(field, what + " " + point_text(p) + " lies inside " + f.what);
      }
    }
  };
  for (size_t k = 0; k < strangers.size(); ++k) {
    const Stranger& s = strangers[k];
    check_point(s.start_W, s.start_W, "script.strangers[" + std::to_string(k) + "].start");
    std::vector<std::string> outfits = {"own", "group"};
    for (const Outfit& o : SharedOutfits()) outfits.push_back(o.name);
    if (std::find(outfits.begin(), outfits.end(), s.outfit) == outfits.end()) {
      throw FieldError(s.outfit, "script.strangers[" + std::to_string(k) + "].outfit must be one of " + JoinChoices(outfits) +
                                     ", got '" + s.outfit + "'");
    }
  }
  std::set<std::string> events;
  std::map<int, std::vector<const ScriptedAction*>> by_actor;
  for (const ScriptedAction& a : actions) {
    const std::string where = Where(a);
    const int starts = (a.start_s >= 0.0 ? 1 : 0) + (a.after_phase.empty() ? 0 : 1) + (a.after_person != 0 ? 1 : 0);
    if (starts != 1) {
      throw FieldError(a.start_s, where + ": give exactly one start: start_s, after_phase or after_person (got " +
                                      std::to_string(starts) + ")");
    }
    if (!(a.offset_s >= 0.0)) throw FieldError(a.offset_s, where + ": offset_s must be >= 0, got " + ShortestText(a.offset_s));
    if (!a.after_phase.empty()) {
      bool known = a.after_phase == "greeting";
      for (const Exhibit& e : hall.exhibits) {
        known = known || a.after_phase == "dwell_" + e.name || a.after_phase == "transit_" + e.name;
      }
      known = known || a.after_phase == "transit_start";
      if (!known) {
        throw FieldError(a.after_phase, where +
                                            ": after_phase must be greeting, dwell_<exhibit>, transit_<exhibit> or "
                                            "transit_start, got '" +
                                            a.after_phase + "'");
      }
    }
    if (a.after_person != 0 && !known_person(a.after_person)) {
      throw FieldError(a.after_person, where + ": after_person names an unknown " + person_text(a.after_person));
    }
    if (IsRobotAction(a.kind)) {
      if (a.person != 0) throw FieldError(a.person, where + ": a robot action takes no person, got " + std::to_string(a.person));
      if (!(a.amplitude_deg > 0.0 && a.amplitude_deg <= 180.0)) {
        throw FieldError(a.amplitude_deg, where + ": amplitude_deg must lie in (0, 180], got " + ShortestText(a.amplitude_deg));
      }
      if (!(a.rate_dps > 0.0 && a.rate_dps <= 720.0)) {
        throw FieldError(a.rate_dps, where + ": rate_dps must lie in (0, 720], got " + ShortestText(a.rate_dps));
      }
    } else if (!known_person(a.person)) {
      throw FieldError(a.person, where + ": names an unknown " + person_text(a.person));
    }
    if (!(a.for_s >= 0.0 && a.for_s <= 600.0))
      throw FieldError(a.for_s, where + ": for_s must lie in [0, 600], got " + ShortestText(a.for_s));
    if (!(a.speed_mps > 0.1 && a.speed_mps <= 2.5)) {
      throw FieldError(a.speed_mps, where + ": speed_mps must lie in (0.1, 2.5], got " + ShortestText(a.speed_mps));
    }
    if (!(a.distance_m >= 0.8 && a.distance_m <= 10.0)) {
      throw FieldError(a.distance_m, where + ": distance_m must lie in [0.8, 10], got " + ShortestText(a.distance_m));
    }
    if (!a.place.empty() && std::find(places.begin(), places.end(), a.place) == places.end()) {
      throw FieldError(a.place, where + ": no place '" + a.place + "' in this hall (places: " + JoinChoices(places) + ")");
    }
    if (a.HasPoint()) check_point(a.point_W, a.point_W, where + ": the walk target");
    switch (a.kind) {
      case ActionKind::kWalkTo:
        if (a.place.empty() == !a.HasPoint()) {
          throw FieldError(a.place, where + ": give a place or a point (exactly one)");
        }
        break;
      case ActionKind::kHideBehind:
        if (!ObstacleOf(hall, a.place) || a.place.rfind("exhibit", 0) == 0) {
          throw FieldError(a.place, where + ": place must be a pillar or case to hide behind (\"pillar 1\", \"case 2\"), got '" +
                                        a.place + "'");
        }
        if (!(a.for_s > 0.0)) throw FieldError(a.for_s, where + ": for_s (how long to stay hidden) must be > 0");
        break;
      case ActionKind::kSwap:
        if (!known_person(a.with) || a.with == a.person) {
          throw FieldError(a.with, where + ": with must name the other person of the swap, got " + std::to_string(a.with));
        }
        if (!a.place.empty() && (!ObstacleOf(hall, a.place) || a.place.rfind("exhibit", 0) == 0)) {
          throw FieldError(a.place, where + ": place (where both hide) must be a pillar or case, got '" + a.place + "'");
        }
        break;
      case ActionKind::kCross:
        if (a.with != 0 && (!known_person(a.with) || a.with == a.person)) {
          throw FieldError(a.with, where + ": with names an unknown " + person_text(a.with));
        }
        break;
      case ActionKind::kHold:
      case ActionKind::kLeaveView:
      case ActionKind::kLeaveGroup:
      case ActionKind::kAtViewBorder:
        if (!(a.for_s > 0.0)) throw FieldError(a.for_s, where + ": for_s must be > 0");
        break;
      case ActionKind::kHeadSweep:
      case ActionKind::kBaseTurn: break;
    }
    if (!a.event.empty()) {
      if (a.event.find_first_of(" :,\n\"") != std::string::npos) {
        throw FieldError(a.event, where + ": an event name is one word (letters, digits, _), got '" + a.event + "'");
      }
      if (!events.insert(a.event).second) throw FieldError(a.event, where + ": event name '" + a.event + "' is used twice");
    }
    const std::vector<int> actors = IsRobotAction(a.kind) ? std::vector<int>{0} : a.Actors();
    for (int actor : actors) by_actor[actor].push_back(&a);
  }
  // two actions of one actor at once: both with absolute starts, the second before the first's hold is over
  for (const auto& [actor, list] : by_actor) {
    for (size_t i = 0; i < list.size(); ++i) {
      for (size_t j = 0; j < list.size(); ++j) {
        const ScriptedAction& a = *list[i];
        const ScriptedAction& b = *list[j];
        if (i == j || a.start_s < 0.0 || b.start_s < 0.0 || b.start_s < a.start_s || (b.start_s == a.start_s && j < i)) continue;
        if (b.start_s < a.start_s + a.for_s || b.start_s == a.start_s) {
          throw FieldError(b.start_s, Where(b) + " starts at " + ShortestText(b.start_s) + " s while " + Where(a) + " of " +
                                          (actor == 0 ? std::string("the robot") : "person " + std::to_string(actor)) +
                                          " (from " + ShortestText(a.start_s) + " s, for " + ShortestText(a.for_s) +
                                          " s) still runs");
        }
      }
    }
  }
}

std::string ScriptRunner::RunTimeWhere(const ScriptedAction& action) const {
  return (config_.file.empty() || action.line <= 0 ? std::string() : config_.file + ":" + std::to_string(action.line) + ": ") +
         Where(action);
}

ScriptRunner::ScriptRunner(const ScriptConfig& config, const HallConfig& hall)
    : config_(config), hall_(hall), footprints_(HallFootprints(hall)) {
  records_.resize(config_.actions.size());
  started_.assign(config_.actions.size(), 0);
}

size_t ScriptRunner::IndexOf(int id, const ScriptView& view) const {
  for (size_t k = 0; k < view.ids.size(); ++k) {
    if (view.ids[k] == id) return k;
  }
  throw std::logic_error("ScriptRunner: no person " + std::to_string(id));
}

bool ScriptRunner::Steers(size_t index) const { return index < actors_.size() && actors_[index].action >= 0; }

Facing ScriptRunner::FacingOf(size_t index) const {
  if (!Steers(index)) return Facing::kFree;
  const Actor& actor = actors_[index];
  return actor.hold_until_s >= 0.0 && actor.leg < actor.legs.size() ? actor.legs[actor.leg].facing : Facing::kFree;
}

bool ScriptRunner::Triggered(const ScriptedAction& a, const ScriptView& view) const {
  if (a.start_s >= 0.0) return view.time_s >= a.start_s - 1e-9;
  if (!a.after_phase.empty()) {
    for (const auto& [label, start] : phase_starts_) {
      if (label == a.after_phase) return view.time_s >= start + a.offset_s - 1e-9;
    }
    return false;
  }
  const size_t k = IndexOf(a.after_person, view);
  const double at = a.view == ViewChange::kEnters ? entered_s_[k] : left_s_[k];
  return at >= 0.0 && view.time_s >= at + a.offset_s - 1e-9;
}

void ScriptRunner::StartLeg(Actor& actor, const ScriptView& view, const Walker& walker) {
  const Leg& leg = actor.legs[actor.leg];
  actor.path_W.clear();
  if (leg.plan) {
    // round the hall's obstacles and the robot (a pillar where it stands, as its crowd obstacle)
    HallConfig with_robot = hall_;
    with_robot.pillars.push_back({view.robot_p_W, kRobotClearance_m});
    actor.path_W = PlanPath(with_robot, walker.p_W, leg.goal_W, walker.radius_m + 0.1);
  }
  if (actor.path_W.empty()) actor.path_W = {walker.p_W, leg.goal_W};
  actor.waypoint = 1;
  actor.hold_until_s = -1.0;
  actor.speed_mps = leg.speed_mps > 0.0 ? leg.speed_mps : config_.actions[static_cast<size_t>(actor.action)].speed_mps;
  // a walk that cannot end (someone stands on the goal) gives up after this long
  actor.leg_start_s = view.time_s;
  actor.leg_deadline_s = view.time_s + 2.0 * PathLength(actor.path_W) / actor.speed_mps + 8.0;
}

void ScriptRunner::Start(size_t a, const ScriptView& view, std::vector<Walker>& walkers) {
  const ScriptedAction& action = config_.actions[a];
  ActionRecord& record = records_[a];
  record.started_s = view.time_s;
  record.robot_start_heading_rad = view.robot_heading_rad;
  record.robot_start_pan_rad = view.pan_rad;
  started_[a] = 1;
  // what the camera sees at the start: its centre and axis on the floor
  const Eigen::Vector2d c_W = view.X_WC.translation().head<2>();
  Eigen::Vector2d axis = view.X_WC.linear().col(2).head<2>();
  axis = axis.norm() > 1e-6 ? Eigen::Vector2d(axis.normalized())
                            : Eigen::Vector2d(std::cos(view.robot_heading_rad), std::sin(view.robot_heading_rad));
  const Eigen::Vector2d left(-axis.y(), axis.x());
  const Eigen::Vector2d robot_forward(std::cos(view.robot_heading_rad), std::sin(view.robot_heading_rad));
  const Eigen::Vector2d robot_left(-robot_forward.y(), robot_forward.x());
  const double h = config_.view_half_angle_rad;
  auto side_sign = [](Side s) { return s == Side::kLeft ? 1.0 : -1.0; };
  auto clear = [&](const Eigen::Vector2d& p) { return Clear(hall_, footprints_, p); };
  auto hide_spot = [&](const std::string& place, double radius_m, double extra_m) {
    const Footprint o = *ObstacleOf(hall_, place);
    const Eigen::Vector2d away = (o.p_W - c_W).norm() > 1e-6 ? Eigen::Vector2d((o.p_W - c_W).normalized()) : axis;
    return Eigen::Vector2d(o.p_W + away * (o.radius_m + radius_m + kHideGap_m + extra_m));
  };
  auto place_point = [&](const std::string& place, double radius_m) -> Eigen::Vector2d {
    for (const Exhibit& e : hall_.exhibits) {
      if (place == "exhibit " + e.name) {
        const Eigen::Vector2d toward = (c_W - e.p_W).norm() > 1e-6 ? Eigen::Vector2d((c_W - e.p_W).normalized()) : axis;
        return clear(e.p_W + toward * (0.5 * std::hypot(e.stand_size_m.x(), e.stand_size_m.y()) + 0.6));
      }
    }
    if (ObstacleOf(hall_, place)) return hide_spot(place, radius_m, 0.0);
    const double s = side_sign(action.side);
    if (place == "beside_robot") return clear(view.robot_p_W + s * 1.0 * robot_left + 0.3 * robot_forward);
    if (place == "behind_robot") return clear(view.robot_p_W - 1.6 * robot_forward);
    if (place == "out_of_view_left" || place == "out_of_view_right") {
      const double sign = place == "out_of_view_left" ? 1.0 : -1.0;
      return clear(c_W + kOutOfViewDistance_m * Rotate(axis, sign * (h + kOutOfViewBeyond_rad)));
    }
    const double sign = place == "view_border_left" ? 1.0 : -1.0;  // view_border_*
    return clear(c_W + kBorderDistance_m * Rotate(axis, sign * h));
  };

  const std::vector<int> ids = action.Actors();
  if (IsRobotAction(action.kind)) {
    if (robot_action_ >= 0) {
      throw InputError(RunTimeWhere(action) + " starts at " + ShortestText(std::round(view.time_s * 100.0) / 100.0) +
                       " s while " + Where(config_.actions[static_cast<size_t>(robot_action_)]) + " of the robot still runs");
    }
    robot_action_ = static_cast<int>(a);
    robot_move_ = RobotMove{};
    if (action.kind == ActionKind::kHeadSweep) {
      const double amplitude = action.amplitude_deg * kDeg;
      robot_move_.pan_targets_rad = {amplitude, -amplitude, view.pan_rad};
      robot_move_.pan_rate_rps = action.rate_dps * kDeg;
    } else {
      robot_move_.heading_targets_rad = {view.robot_heading_rad + action.amplitude_deg * kDeg, view.robot_heading_rad};
      robot_move_.turn_rate_rps = action.rate_dps * kDeg;
    }
    record.hold_start_s = view.time_s;
    return;
  }
  actors_.resize(view.ids.size());
  std::vector<size_t> index;
  for (int id : ids) {
    const size_t k = IndexOf(id, view);
    if (actors_[k].action >= 0) {
      throw InputError(RunTimeWhere(action) + " starts at " + ShortestText(std::round(view.time_s * 100.0) / 100.0) +
                       " s while " + Where(config_.actions[static_cast<size_t>(actors_[k].action)]) + " of person " +
                       std::to_string(id) + " still runs");
    }
    index.push_back(k);
    record.start_W.push_back(walkers[k].p_W);
  }
  for (size_t j = 0; j < index.size(); ++j) {
    const size_t k = index[j];
    Actor& actor = actors_[k];
    const Walker& w = walkers[k];
    actor = Actor{};
    actor.action = static_cast<int>(a);
    actor.speed_mps = action.speed_mps;
    actor.group = w.group;
    switch (action.kind) {
      case ActionKind::kWalkTo: {
        const Eigen::Vector2d goal = action.HasPoint() ? action.point_W : place_point(action.place, w.radius_m);
        actor.legs = {{goal, action.for_s, true, action.facing, true}};
        break;
      }
      case ActionKind::kHold: actor.legs = {{w.p_W, action.for_s, true, action.facing, false}}; break;
      case ActionKind::kHideBehind:
        actor.legs = {{hide_spot(action.place, w.radius_m, 0.0), action.for_s, true, action.facing, true}};
        break;
      case ActionKind::kSwap: {
        const Eigen::Vector2d other = record.start_W[1 - j];
        if (action.place.empty()) {
          actor.legs = {{other, 0.0, true, Facing::kFree, true}};
        } else {
          // one behind the other behind the obstacle: the first nearer, the second beyond it
          const double extra = j == 0 ? 0.0 : 2.0 * walkers[index[0]].radius_m + 0.1;
          actor.legs = {{hide_spot(action.place, w.radius_m, extra), action.for_s, true, Facing::kFree, true},
                        {other, 0.0, false, Facing::kFree, true}};
        }
        break;
      }
      case ActionKind::kCross: {
        const double s = side_sign(action.side);
        const Eigen::Vector2d line = c_W + action.distance_m * axis;
        actor.legs = {{clear(line + s * kCrossHalfWidth_m * left), 0.0, false, Facing::kFree, true, kApproachSpeed_mps},
                      {clear(line - s * kCrossHalfWidth_m * left), 0.0, true, Facing::kFree, false}};
        break;
      }
      case ActionKind::kLeaveView: {
        const double s = side_sign(action.side);
        const double r = side_sign(action.reenter_side);
        actor.legs = {
            {clear(c_W + kOutOfViewDistance_m * Rotate(axis, s * (h + kOutOfViewBeyond_rad))), action.for_s, true, Facing::kFree,
             true},
            {clear(c_W + kOutOfViewDistance_m * Rotate(axis, r * (h - kReenterInside_rad))), 0.0, false, Facing::kFree, true}};
        break;
      }
      case ActionKind::kLeaveGroup: {
        const double s = side_sign(action.side);
        actor.legs = {{clear(c_W + kFarDistance_m * Rotate(axis, s * (h + kOutOfViewBeyond_rad))), action.for_s, true,
                       Facing::kFree, true}};
        break;
      }
      case ActionKind::kAtViewBorder: {
        const double s = side_sign(action.side);
        actor.legs = {{clear(c_W + kBorderDistance_m * Rotate(axis, s * h)), action.for_s, true, Facing::kToward, true}};
        break;
      }
      case ActionKind::kHeadSweep:
      case ActionKind::kBaseTurn: break;
    }
    for (const Leg& leg : actor.legs) {
      if (leg.main) record.target_W.push_back(leg.goal_W);
    }
    StartLeg(actor, view, w);
  }
}

void ScriptRunner::RobotMoveDone(double time_s) {
  if (robot_action_ < 0) return;
  ActionRecord& record = records_[static_cast<size_t>(robot_action_)];
  record.hold_end_s = time_s;
  record.ended_s = time_s;
  robot_action_ = -1;
  robot_move_ = RobotMove{};
}

void ScriptRunner::Step(const ScriptView& view, std::vector<Walker>& walkers) {
  const size_t n = view.ids.size();
  actors_.resize(n);
  // phase starts and view changes (the triggers)
  if (view.phase != last_phase_) {
    bool seen = false;
    for (const auto& entry : phase_starts_) seen = seen || entry.first == view.phase;
    if (!seen) phase_starts_.emplace_back(view.phase, view.time_s);
    last_phase_ = view.phase;
  }
  const Eigen::Vector3d p_WC = view.X_WC.translation();
  const Eigen::Vector3d axis_W = view.X_WC.linear().col(2);
  const bool first = was_in_view_.empty();
  if (first) {
    was_in_view_.assign(n, 0);
    entered_s_.assign(n, -1.0);
    left_s_.assign(n, -1.0);
  }
  for (size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d to = view.head_W[k] - p_WC;
    const bool in_view =
        to.norm() > 1e-6 && std::acos(std::clamp(to.normalized().dot(axis_W), -1.0, 1.0)) < config_.view_half_angle_rad;
    if (!first && in_view && !was_in_view_[k] && entered_s_[k] < 0.0) entered_s_[k] = view.time_s;
    if (!first && !in_view && was_in_view_[k] && left_s_[k] < 0.0) left_s_[k] = view.time_s;
    was_in_view_[k] = in_view ? 1 : 0;
  }
  for (size_t a = 0; a < config_.actions.size(); ++a) {
    if (!started_[a] && Triggered(config_.actions[a], view)) Start(a, view, walkers);
  }
  // steer the actors
  for (size_t k = 0; k < n; ++k) {
    Actor& actor = actors_[k];
    if (actor.action < 0) continue;  // (an actor that is done goes straight to waiting, below)
    ActionRecord& record = records_[static_cast<size_t>(actor.action)];
    Walker& w = walkers[k];
    while (actor.leg < actor.legs.size()) {
      const Leg& leg = actor.legs[actor.leg];
      if (actor.hold_until_s >= 0.0) {
        if (view.time_s < actor.hold_until_s - 1e-9) break;
        // the hold is over: the next leg
        if (leg.main && leg.hold_s > 0.0)
          record.hold_end_s = std::isnan(record.hold_end_s) ? view.time_s : std::min(record.hold_end_s, view.time_s);
        if (++actor.leg < actor.legs.size()) StartLeg(actor, view, w);
        continue;
      }
      const bool last = actor.waypoint + 1 >= actor.path_W.size();
      const Eigen::Vector2d& target = actor.path_W[actor.waypoint];
      const double reach = last ? kGoalReached_m : kWaypointReached_m;
      // arrived, or as near as the crowd lets it (someone stands on the goal: it stopped close by)
      const double distance = (w.p_W - target).norm();
      const bool blocked =
          last && distance < kNearGoal_m && w.v_W.norm() < kStoppedSpeed_mps && view.time_s > actor.leg_start_s + 1.0;
      if (distance < reach || blocked || view.time_s > actor.leg_deadline_s) {
        if (!last && view.time_s <= actor.leg_deadline_s) {
          ++actor.waypoint;
          continue;
        }
        // arrived: the hold starts (a main hold: the record's window; a main walk ends here)
        actor.hold_until_s = view.time_s + leg.hold_s;
        if (leg.main) {
          if (leg.hold_s > 0.0) {
            record.hold_start_s = std::isnan(record.hold_start_s) ? view.time_s : std::max(record.hold_start_s, view.time_s);
          } else {
            record.hold_end_s = std::isnan(record.hold_end_s) ? view.time_s : std::max(record.hold_end_s, view.time_s);
          }
        }
        if (leg.hold_s <= 0.0) continue;
        break;
      }
      // a main walk without a hold (a crossing, a swap in the open): its window starts with the walk
      if (leg.main && leg.hold_s <= 0.0 && std::isnan(record.hold_start_s)) record.hold_start_s = view.time_s;
      break;
    }
    if (actor.leg >= actor.legs.size()) {
      // done: it stands where its last leg took it until every actor of the action is done (the
      // action ends, below, and the crowd model takes them all back at once)
      actor.done = true;
      w.group = -1;
      StandOn(actor.legs.back().goal_W, w);
      continue;
    }
    const Leg& leg = actor.legs[actor.leg];
    w.group = -1;  // out of the group's cohesion while scripted
    if (actor.hold_until_s >= 0.0) {
      StandOn(leg.goal_W, w);
    } else {
      w.goal_W = actor.path_W[actor.waypoint];
      w.desired_speed_mps = actor.speed_mps;
    }
  }
  // an action ends when all of its actors are done; they go back to the crowd together
  for (size_t a = 0; a < config_.actions.size(); ++a) {
    if (!started_[a] || !std::isnan(records_[a].ended_s) || IsRobotAction(config_.actions[a].kind)) continue;
    bool running = false;
    for (const Actor& actor : actors_) running = running || (actor.action == static_cast<int>(a) && !actor.done);
    if (running) continue;
    records_[a].ended_s = view.time_s;
    for (size_t k = 0; k < n; ++k) {
      if (actors_[k].action != static_cast<int>(a)) continue;
      walkers[k].group = actors_[k].group;
      actors_[k].action = -1;
      actors_[k].done = false;
    }
  }
}

}  // namespace tgrsim::sim
