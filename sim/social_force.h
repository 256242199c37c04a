#pragma once

#include <vector>

#include <Eigen/Core>

namespace tgrsim::sim {

// Parameters of the social force crowd model: Helbing & Molnar 1995 (driving force), Helbing,
// Farkas & Vicsek 2000 (body contact and friction), Moussaid et al. 2010 (group cohesion).
// Units SI; the defaults are the papers' values unless noted.
struct SocialForceConfig {
  double mass_kg{80.0};             // HFV 2000
  double relaxation_time_s{0.5};    // tau, HFV 2000
  double repulsion_n{2000.0};       // A, HFV 2000
  double repulsion_range_m{0.08};   // B, HFV 2000
  double body_stiffness{1.2e5};     // k (kg/s^2), HFV 2000
  double friction{2.4e5};           // kappa (kg/(m s)), HFV 2000
  double wall_repulsion_n{2000.0};  // A_w, as A
  double group_attraction{1.0};     // beta_2 (1/s^2 scaled by mass), Moussaid 2010
  double group_repulsion{1.0};      // beta_3, Moussaid 2010
  double group_threshold_m{1.4};    // members farther than this from the group centre are pulled in
  double max_speed_mps{1.8};        // speed cap (walking)
  double contact_margin_m{0.02};    // clearance the position correction keeps beyond the radii

  // Throws InputError naming a value that is not positive and finite.
  void ValidateOrThrow() const;
};

// One walker on the floor plane.
struct Walker {
  Eigen::Vector2d p_W{0.0, 0.0};     // position in the world's floor plane (m)
  Eigen::Vector2d v_W{0.0, 0.0};     // velocity (m/s)
  Eigen::Vector2d goal_W{0.0, 0.0};  // where it wants to go (m)
  double desired_speed_mps{1.0};     // speed it would walk at, 0 to stand
  double radius_m{0.25};             // body radius (shoulders)
  int group{-1};                     // walkers of one group (>= 0) keep together
};

// A static obstacle: a wall segment or a round pillar.
struct Obstacle {
  enum class Kind { kSegment, kCircle };
  Kind kind{Kind::kSegment};
  Eigen::Vector2d a_W{0.0, 0.0};  // segment start, or circle centre (m)
  Eigen::Vector2d b_W{0.0, 0.0};  // segment end (unused for a circle)
  double radius_m{0.0};           // circle radius (segments: 0)
};

// Returns the obstacle's closest point to p_W.
Eigen::Vector2d ClosestPoint(const Obstacle& obstacle, const Eigen::Vector2d& p_W);

// Returns the four wall segments of an axis-aligned box (centre, half sizes), for display cases.
std::vector<Obstacle> BoxObstacles(const Eigen::Vector2d& center_W, const Eigen::Vector2d& half_size_m);

// Advances walkers by dt with the social force model (semi-implicit Euler), then corrects
// positions so that no two walkers and no walker and obstacle are closer than their radii plus
// the margin: the forces make people avoid each other smoothly, the correction makes overlap
// impossible. Deterministic: no random draws, fixed iteration order.
void StepSocialForce(const SocialForceConfig& config, const std::vector<Obstacle>& obstacles, double dt_s,
                     std::vector<Walker>& walkers);

}  // namespace tgrsim::sim
