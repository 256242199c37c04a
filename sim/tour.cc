#include "sim/tour.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kPointsAroundObstacle = 12;  // visibility-graph nodes per obstacle
constexpr double kNodeMargin = 1.08;       // nodes sit just outside the inflated circle
constexpr double kArrived_m = 1e-9;
constexpr double kHeadForward_rad = 0.5 * std::numbers::pi / 180.0;  // head "forward" within half a degree

double SegmentPointDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + s * ab - p).norm();
}

bool InsideHall(const HallConfig& hall, const Eigen::Vector2d& p, double clearance) {
  const double margin = 0.5 * hall.wall_thickness_m + clearance;
  return p.x() >= margin && p.x() <= hall.length_m - margin && p.y() >= margin && p.y() <= hall.width_m - margin;
}

bool SegmentClear(const std::vector<Footprint>& circles, const Eigen::Vector2d& a, const Eigen::Vector2d& b, double clearance) {
  for (const Footprint& circle : circles) {
    if (SegmentPointDistance(a, b, circle.p_W) < circle.radius_m + clearance - 1e-9) return false;
  }
  return true;
}

double WrapAngle(double angle) { return std::remainder(angle, 2.0 * std::numbers::pi); }

// Moves value toward target by at most step.
double Approach(double value, double target, double step) {
  return std::fabs(target - value) <= step ? target : value + std::copysign(step, target - value);
}

}  // namespace

void TourConfig::ValidateOrThrow() const {
  const std::pair<const char*, double> positive[] = {{"tour.greeting_s", greeting_s},
                                                     {"tour.dwell_s", dwell_s},
                                                     {"tour.speed_mps", speed_mps},
                                                     {"tour.turn_rate_dps", turn_rate_dps},
                                                     {"tour.stop_distance_m", stop_distance_m},
                                                     {"tour.robot_radius_m", robot_radius_m},
                                                     {"tour.head_rate_dps", head_rate_dps},
                                                     {"tour.head_hold_min_s", head_hold_min_s},
                                                     {"tour.head_hold_max_s", head_hold_max_s},
                                                     {"tour.pan_limit_deg", pan_limit_deg},
                                                     {"tour.leave_timeout_s", leave_timeout_s}};
  for (const auto& [name, value] : positive) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw InputError(std::string(name) + " must be positive, got " + ShortestText(value));
    }
  }
  if (!(dwell_jitter_s >= 0.0 && dwell_jitter_s < dwell_s)) {
    throw FieldError(dwell_jitter_s, "tour.dwell_jitter_s must lie in [0, dwell_s), got " + ShortestText(dwell_jitter_s));
  }
  if (head_hold_max_s < head_hold_min_s)
    throw FieldError(head_hold_max_s, "tour.head_hold_max_s must be >= tour.head_hold_min_s");
  if (!(head_random_share >= 0.0 && head_random_share <= 1.0)) {
    throw FieldError(head_random_share, "tour.head_random_share must lie in [0, 1], got " + ShortestText(head_random_share));
  }
  if (!(max_tilt_deg >= 0.0 && max_tilt_deg <= 45.0)) {
    throw FieldError(max_tilt_deg, "tour.max_tilt_deg must lie in [0, 45], got " + ShortestText(max_tilt_deg));
  }
}

std::string PhaseLabel(const TourState& state, const HallConfig& hall) {
  const std::string stop = state.stop == 0 ? "start" : hall.exhibits[static_cast<size_t>(state.stop - 1)].name;
  switch (state.phase) {
    case TourPhase::kGreeting: return "greeting";
    case TourPhase::kTransit: return "transit_" + stop;
    case TourPhase::kDwell: return "dwell_" + stop;
    case TourPhase::kFinished: return "finished";
  }
  return "unknown";
}

std::vector<Eigen::Vector2d> PlanPath(const HallConfig& hall, const Eigen::Vector2d& a_W, const Eigen::Vector2d& b_W,
                                      double clearance_m) {
  const std::vector<Footprint> circles = HallFootprints(hall);
  if (SegmentClear(circles, a_W, b_W, clearance_m)) return {a_W, b_W};
  std::vector<Eigen::Vector2d> nodes = {a_W, b_W};
  for (const Footprint& circle : circles) {
    for (int k = 0; k < kPointsAroundObstacle; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / kPointsAroundObstacle;
      const Eigen::Vector2d p =
          circle.p_W + kNodeMargin * (circle.radius_m + clearance_m) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      if (InsideHall(hall, p, clearance_m) && SegmentClear(circles, p, p, clearance_m)) nodes.push_back(p);
    }
  }
  // Dijkstra from node 0 to node 1 over clear straight segments
  const size_t n = nodes.size();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<int> previous(n, -1);
  std::vector<char> done(n, 0);
  using Entry = std::pair<double, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  cost[0] = 0.0;
  queue.push({0.0, 0});
  while (!queue.empty()) {
    const auto [c, i] = queue.top();
    queue.pop();
    if (done[i]) continue;
    done[i] = 1;
    if (i == 1) break;
    for (size_t j = 0; j < n; ++j) {
      if (done[j] || !SegmentClear(circles, nodes[i], nodes[j], clearance_m)) continue;
      const double next = c + (nodes[j] - nodes[i]).norm();
      if (next < cost[j]) {
        cost[j] = next;
        previous[j] = static_cast<int>(i);
        queue.push({next, j});
      }
    }
  }
  if (previous[1] < 0) return {};
  std::vector<Eigen::Vector2d> path;
  for (int k = 1; k >= 0; k = previous[static_cast<size_t>(k)]) path.push_back(nodes[static_cast<size_t>(k)]);
  std::reverse(path.begin(), path.end());
  return path;
}

TourScript::TourScript(const HallConfig& hall, const TourConfig& config, uint64_t seed)
    : hall_(hall), config_(config), rng_(seed) {
  hall_.ValidateOrThrow();
  config_.ValidateOrThrow();
  const Eigen::Vector2d centre(0.5 * hall_.length_m, 0.5 * hall_.width_m);
  const std::vector<Footprint> circles = HallFootprints(hall_);
  stops_.push_back(hall_.start_W);
  for (const Exhibit& e : hall_.exhibits) {
    const Eigen::Vector2d toward_centre = (centre - e.p_W).normalized();
    const double stand_radius = 0.5 * std::hypot(e.stand_size_m.x(), e.stand_size_m.y());
    stops_.push_back(e.p_W + toward_centre * (stand_radius + config_.stop_distance_m));
  }
  for (size_t k = 0; k < stops_.size(); ++k) {
    const std::string what = k == 0 ? "the start" : "the stop at " + hall_.exhibits[k - 1].name;
    if (!InsideHall(hall_, stops_[k], config_.robot_radius_m) ||
        !SegmentClear(circles, stops_[k], stops_[k], config_.robot_radius_m)) {
      throw InputError("tour: " + what + " (" + ShortestText(stops_[k].x()) + ", " + ShortestText(stops_[k].y()) +
                       ") leaves no room for the robot");
    }
  }
  // the shortest the tour can last: the greeting, each stop at its shortest, each drive at full speed
  double shortest_s = config_.greeting_s;
  for (size_t k = 0; k < stops_.size(); ++k) {
    const Eigen::Vector2d& from = stops_[k];
    const Eigen::Vector2d& to = stops_[(k + 1) % stops_.size()];
    const std::vector<Eigen::Vector2d> path = PlanPath(hall_, from, to, config_.robot_radius_m);
    if (path.empty()) {
      throw InputError("tour: no path for the robot from stop " + std::to_string(k) + " to stop " +
                       std::to_string((k + 1) % stops_.size()));
    }
    if (k + 1 < stops_.size()) {
      for (size_t j = 1; j < path.size(); ++j) shortest_s += (path[j] - path[j - 1]).norm() / config_.speed_mps;
      shortest_s += config_.dwell_s - config_.dwell_jitter_s;
    }
  }
  if (shortest_s > kMaxTourSeconds) {
    throw InputError(
        "tour: it would last at least " + ShortestText(shortest_s) + " s (greeting, " + std::to_string(hall_.exhibits.size()) +
        " stops of at least " + ShortestText(config_.dwell_s - config_.dwell_jitter_s) +
        " s, the drives at speed_mps), more than the limit of " + ShortestText(kMaxTourSeconds) + " s a sequence may last");
  }
  state_.p_W = stops_[0];
  // facing the visitors, who gather from the hall: toward its centre (or, from the centre, away
  // from the first exhibit); it turns to lead them there after the greeting
  const Eigen::Vector2d to_centre = centre - stops_[0];
  if (to_centre.norm() > 1.0) {
    state_.heading_rad = std::atan2(to_centre.y(), to_centre.x());
  } else {
    const Eigen::Vector2d first = PlanPath(hall_, stops_[0], stops_[1], config_.robot_radius_m)[1] - stops_[0];
    state_.heading_rad = WrapAngle(std::atan2(first.y(), first.x()) + std::numbers::pi);
  }
  state_.phase = TourPhase::kGreeting;
  phase_end_s_ = config_.greeting_s;
}

void TourScript::StartLeg() {
  const size_t from = static_cast<size_t>(state_.stop);
  const size_t to = (from + 1) % stops_.size();
  waypoints_ = PlanPath(hall_, state_.p_W, stops_[to], config_.robot_radius_m);
  next_waypoint_ = 1;
  next_stop_ = static_cast<int>(to);
  departing_ = true;
  state_.leaving = true;
  leave_deadline_s_ = state_.time_s + config_.leave_timeout_s;
}

void TourScript::StartDriving() {
  departing_ = false;
  state_.leaving = false;
  state_.stop = next_stop_;
  state_.phase = TourPhase::kTransit;
}

void TourScript::StartDwell(const Eigen::Vector2d& group_centre_W) {
  std::uniform_real_distribution<double> jitter(-config_.dwell_jitter_s, config_.dwell_jitter_s);
  state_.phase = TourPhase::kDwell;
  phase_end_s_ = state_.time_s + config_.dwell_s + jitter(rng_);
  const Eigen::Vector2d to_group = group_centre_W - state_.p_W;
  face_heading_rad_ = to_group.norm() > 1e-6 ? std::atan2(to_group.y(), to_group.x()) : state_.heading_rad;
  head_hold_until_s_ = state_.time_s;  // pick a head pose at once
}

void TourScript::EnableHeadControl(const AxisLimits& pan, const AxisLimits& tilt) {
  controlled_ = true;
  pan_limits_ = pan;
  tilt_limits_ = tilt;
}

void TourScript::CommandHead(double pan_rad, double tilt_rad) {
  command_pan_rad_ = pan_rad;
  command_tilt_rad_ = tilt_rad;
}

void TourScript::StepHead(double dt_s) {
  if (!move_.pan_targets_rad.empty()) {
    // a scripted sweep: through its targets at its own rate; a closed loop takes over from rest
    pan_rate_rps_ = 0.0;
    tilt_rate_rps_ = 0.0;
    const double step = move_.pan_rate_rps * dt_s;
    state_.pan_rad = Approach(state_.pan_rad, move_.pan_targets_rad.front(), step);
    if (state_.pan_rad == move_.pan_targets_rad.front()) move_.pan_targets_rad.erase(move_.pan_targets_rad.begin());
    return;
  }
  // The tour's own pose: in closed loop too, where it is not used, so that the generator's later
  // draws (the stops' lengths) are the same as in open loop: same seed, same round.
  if (state_.phase == TourPhase::kDwell && !departing_ && state_.time_s >= head_hold_until_s_) {
    std::bernoulli_distribution random_pose(config_.head_random_share);
    std::uniform_real_distribution<double> pan(-config_.pan_limit_deg * kDeg, config_.pan_limit_deg * kDeg);
    std::uniform_real_distribution<double> tilt(-config_.max_tilt_deg * kDeg, config_.max_tilt_deg * kDeg);
    std::uniform_real_distribution<double> hold(config_.head_hold_min_s, config_.head_hold_max_s);
    if (random_pose(rng_)) {
      head_target_pan_ = pan(rng_);
      head_target_tilt_ = tilt(rng_);
    } else {
      head_target_pan_ = 0.0;
      head_target_tilt_ = 0.0;
    }
    head_hold_until_s_ = state_.time_s + hold(rng_);
  } else if (state_.phase != TourPhase::kDwell || departing_) {
    head_target_pan_ = 0.0;  // looking forward while greeting, leaving and driving
    head_target_tilt_ = 0.0;
  }
  if (controlled_) {
    const bool steered = (state_.phase == TourPhase::kGreeting || state_.phase == TourPhase::kDwell) && !departing_;
    const AxisState pan = StepAxis({state_.pan_rad, pan_rate_rps_}, steered ? command_pan_rad_ : 0.0, pan_limits_, dt_s);
    const AxisState tilt = StepAxis({state_.tilt_rad, tilt_rate_rps_}, steered ? command_tilt_rad_ : 0.0, tilt_limits_, dt_s);
    state_.pan_rad = pan.angle_rad;
    pan_rate_rps_ = pan.rate_rps;
    state_.tilt_rad = tilt.angle_rad;
    tilt_rate_rps_ = tilt.rate_rps;
    return;
  }
  const double step = config_.head_rate_dps * kDeg * dt_s;
  state_.pan_rad = Approach(state_.pan_rad, head_target_pan_, step);
  state_.tilt_rad = Approach(state_.tilt_rad, head_target_tilt_, step);
}

void TourScript::Step(double dt_s, const Eigen::Vector2d& group_centre_W, bool group_behind) {
  if (state_.phase == TourPhase::kFinished) return;
  state_.time_s += dt_s;
  const double turn_step = config_.turn_rate_dps * kDeg * dt_s;
  if (departing_) {
    // turn in place toward the first waypoint; the drive starts once aligned
    const Eigen::Vector2d to = waypoints_[next_waypoint_] - state_.p_W;
    const double error = WrapAngle(std::atan2(to.y(), to.x()) - state_.heading_rad);
    state_.heading_rad = WrapAngle(state_.heading_rad + std::clamp(error, -turn_step, turn_step));
    StepHead(dt_s);
    // the drive starts once aligned, with the head looking forward again, and the group behind (or
    // after the leave timeout)
    const bool head_forward = std::fabs(state_.pan_rad) < kHeadForward_rad && std::fabs(state_.tilt_rad) < kHeadForward_rad;
    if (std::fabs(error) <= turn_step && head_forward && (group_behind || state_.time_s >= leave_deadline_s_)) {
      StartDriving();
    }
    return;
  }
  if (!move_.heading_targets_rad.empty()) {
    if (state_.phase == TourPhase::kGreeting || state_.phase == TourPhase::kDwell) {
      // a scripted base turn: through its headings at its own rate (the greeting or stop ends after it)
      const double target = move_.heading_targets_rad.front();
      const double error = WrapAngle(target - state_.heading_rad);
      const double step = move_.turn_rate_rps * dt_s;
      state_.heading_rad = WrapAngle(state_.heading_rad + std::clamp(error, -step, step));
      if (std::fabs(error) <= step) move_.heading_targets_rad.erase(move_.heading_targets_rad.begin());
      StepHead(dt_s);
      return;
    }
    move_.heading_targets_rad.clear();  // in transit: dropped
  }
  switch (state_.phase) {
    case TourPhase::kGreeting:
      if (state_.time_s >= phase_end_s_) StartLeg();
      break;
    case TourPhase::kDwell: {
      const double error = WrapAngle(face_heading_rad_ - state_.heading_rad);
      state_.heading_rad = WrapAngle(state_.heading_rad + std::clamp(error, -turn_step, turn_step));
      if (state_.time_s >= phase_end_s_) StartLeg();
      break;
    }
    case TourPhase::kTransit: {
      const Eigen::Vector2d to = waypoints_[next_waypoint_] - state_.p_W;
      const double distance = to.norm();
      const double error = distance > kArrived_m ? WrapAngle(std::atan2(to.y(), to.x()) - state_.heading_rad) : 0.0;
      if (std::fabs(error) > 1e-9) {
        // turn in place first: the base never drives sideways
        state_.heading_rad = WrapAngle(state_.heading_rad + std::clamp(error, -turn_step, turn_step));
      } else {
        const double travel = std::min(distance, config_.speed_mps * dt_s);
        if (distance > kArrived_m) state_.p_W += to / distance * travel;
        if (travel >= distance) {
          state_.p_W = waypoints_[next_waypoint_];
          if (++next_waypoint_ == waypoints_.size()) {
            if (state_.stop == 0) {
              state_.phase = TourPhase::kFinished;
            } else {
              StartDwell(group_centre_W);
            }
          }
        }
      }
      break;
    }
    case TourPhase::kFinished: break;
  }
  StepHead(dt_s);
}

}  // namespace tgrsim::sim
