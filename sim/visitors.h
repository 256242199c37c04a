#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "sim/hall.h"
#include "sim/social_force.h"
#include "sim/tour.h"

namespace tgrsim::sim {

// How visitors behave around the robot.
struct VisitorConfig {
  double walk_speed_mps{1.0};     // own pace when wandering
  double follow_distance_m{2.2};  // the group trails this far behind the robot in transit
  double follow_spacing_m{0.7};   // between followers
  double greet_distance_m{2.0};   // the greeting arc in front of the robot
  double wander_min_m{1.2};       // wander goals around the stop, from the exhibit's stand
  double wander_max_m{3.5};
  double pause_min_s{2.0};  // standing still at a goal
  double pause_max_s{8.0};
  double stray_share{0.1};  // share of wander goals far off (often out of view)
  double stray_distance_m{5.0};

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// One visitor's intent, kept between steps.
struct VisitorIntent {
  Eigen::Vector2d goal_W{0.0, 0.0};
  double pause_until_s{0.0};  // standing at the goal until then
  bool has_goal{false};
};

// Sets each walker's goal and desired speed from the tour's state: a greeting arc in front of the
// robot, a loose column behind it in transit, wandering around the exhibit with pauses (sometimes
// straying far) during a stop. Goals stay clear of the hall's footprints (HallFootprints(hall),
// computed once by the caller). Draws from rng only.
void UpdateVisitorGoals(const VisitorConfig& config, const HallConfig& hall, const std::vector<Footprint>& footprints,
                        const TourState& tour, const TourConfig& tour_config, std::mt19937_64& rng,
                        std::vector<VisitorIntent>& intents, std::vector<Walker>& walkers);

}  // namespace tgrsim::sim
