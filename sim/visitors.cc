#include "sim/visitors.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

constexpr double kArrived_m = 0.3;  // a goal this close counts as reached
constexpr double kWallMargin_m = 0.6;
constexpr double kStandOff_m = 0.45;  // goals keep this far from a stand, pillar or case

Eigen::Vector2d ClampInHall(const HallConfig& hall, const Eigen::Vector2d& p) {
  return {std::clamp(p.x(), kWallMargin_m, hall.length_m - kWallMargin_m),
          std::clamp(p.y(), kWallMargin_m, hall.width_m - kWallMargin_m)};
}

// Moves a goal out of any stand, pillar or case footprint (people cannot stand inside them).
Eigen::Vector2d OutsideObstacles(const std::vector<Footprint>& footprints, const HallConfig& hall, Eigen::Vector2d p) {
  for (const Footprint& f : footprints) {
    const Eigen::Vector2d d = p - f.p_W;
    const double need = f.radius_m + kStandOff_m;
    if (d.norm() < need) p = f.p_W + (d.norm() > 1e-9 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(1, 0)) * need;
  }
  return ClampInHall(hall, p);
}

}  // namespace

void VisitorConfig::ValidateOrThrow() const {
  const std::pair<const char*, double> positive[] = {
      {"crowd.walk_speed_mps", walk_speed_mps},     {"crowd.follow_distance_m", follow_distance_m},
      {"crowd.follow_spacing_m", follow_spacing_m}, {"crowd.greet_distance_m", greet_distance_m},
      {"crowd.wander_min_m", wander_min_m},         {"crowd.wander_max_m", wander_max_m},
      {"crowd.pause_min_s", pause_min_s},           {"crowd.pause_max_s", pause_max_s},
      {"crowd.stray_distance_m", stray_distance_m}};
  for (const auto& [name, value] : positive) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw InputError(std::string(name) + " must be positive, got " + ShortestText(value));
    }
  }
  if (wander_max_m < wander_min_m) throw FieldError(wander_max_m, "crowd.wander_max_m must be >= crowd.wander_min_m");
  if (pause_max_s < pause_min_s) throw FieldError(pause_max_s, "crowd.pause_max_s must be >= crowd.pause_min_s");
  if (!(stray_share >= 0.0 && stray_share <= 1.0)) {
    throw FieldError(stray_share, "crowd.stray_share must lie in [0, 1], got " + ShortestText(stray_share));
  }
}

void UpdateVisitorGoals(const VisitorConfig& c, const HallConfig& hall, const std::vector<Footprint>& footprints,
                        const TourState& tour, const TourConfig& tour_config, std::mt19937_64& rng,
                        std::vector<VisitorIntent>& intents, std::vector<Walker>& walkers) {
  const size_t n = walkers.size();
  intents.resize(n);
  const Eigen::Vector2d forward(std::cos(tour.heading_rad), std::sin(tour.heading_rad));
  const Eigen::Vector2d left(-forward.y(), forward.x());
  const TourPhase phase = tour.leaving ? TourPhase::kTransit : tour.phase;  // leaving: fall in behind
  switch (phase) {
    case TourPhase::kGreeting:
    case TourPhase::kFinished:
      // an arc in front of the robot
      for (size_t k = 0; k < n; ++k) {
        const double spread = n > 1 ? (static_cast<double>(k) / static_cast<double>(n - 1) - 0.5) : 0.0;
        const double angle = spread * 1.6;  // about +-46 degrees
        const Eigen::Vector2d goal = tour.p_W + c.greet_distance_m * (std::cos(angle) * forward + std::sin(angle) * left);
        walkers[k].goal_W = OutsideObstacles(footprints, hall, goal);
        walkers[k].desired_speed_mps = c.walk_speed_mps;
        intents[k].has_goal = false;
      }
      break;
    case TourPhase::kTransit:
      // a loose column of pairs behind the robot, hurrying a little to keep up
      for (size_t k = 0; k < n; ++k) {
        const double back = c.follow_distance_m + c.follow_spacing_m * static_cast<double>(k / 2);
        const double side = (k % 2 == 0 ? 0.35 : -0.35);
        const Eigen::Vector2d offset = walkers[k].p_W - tour.p_W;
        Eigen::Vector2d goal = tour.p_W - back * forward + side * left;
        if (offset.dot(forward) > -0.3) {
          // still beside or ahead of the robot: pass it on the near side first (a goal straight
          // through the robot would hold the walker in front of it)
          const double lateral = offset.dot(left) >= 0.0 ? 1.0 : -1.0;
          goal = tour.p_W + lateral * (tour_config.robot_radius_m + 0.9) * left - 0.8 * forward;
        }
        walkers[k].goal_W = OutsideObstacles(footprints, hall, goal);
        walkers[k].desired_speed_mps = 1.25 * tour_config.speed_mps + 0.3;
        intents[k].has_goal = false;
      }
      break;
    case TourPhase::kDwell: {
      const Eigen::Vector2d exhibit = hall.exhibits[static_cast<size_t>(tour.stop - 1)].p_W;
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      std::uniform_real_distribution<double> pause(c.pause_min_s, c.pause_max_s);
      for (size_t k = 0; k < n; ++k) {
        VisitorIntent& intent = intents[k];
        Walker& w = walkers[k];
        const bool arrived = intent.has_goal && (w.p_W - intent.goal_W).norm() < kArrived_m;
        if (arrived && intent.pause_until_s < tour.time_s && intent.pause_until_s > 0.0) {
          intent.has_goal = false;  // paused long enough: pick a new goal
        } else if (arrived && intent.pause_until_s <= 0.0) {
          intent.pause_until_s = tour.time_s + pause(rng);
        }
        if (!intent.has_goal) {
          // around the exhibit, on the robot's side, sometimes far off
          const bool stray = unit(rng) < c.stray_share;
          const double radius = stray ? c.stray_distance_m : c.wander_min_m + unit(rng) * (c.wander_max_m - c.wander_min_m);
          const Eigen::Vector2d to_robot = (tour.p_W - exhibit).normalized();
          const double base = std::atan2(to_robot.y(), to_robot.x());
          const double angle = base + (unit(rng) - 0.5) * (stray ? 2.0 * std::numbers::pi : 2.2);
          intent.goal_W =
              OutsideObstacles(footprints, hall, exhibit + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
          intent.has_goal = true;
          intent.pause_until_s = 0.0;
        }
        w.goal_W = intent.goal_W;
        w.desired_speed_mps = (intent.pause_until_s > tour.time_s) ? 0.0 : c.walk_speed_mps;
      }
      break;
    }
  }
}

}  // namespace tgrsim::sim
