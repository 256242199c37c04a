#include "sim/social_force.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

constexpr int kCorrectionIterations = 8;  // overlap-resolution sweeps per step
constexpr double kTiny = 1e-9;

// g(x) of HFV 2000: x when bodies touch (x > 0), else 0.
double Contact(double overlap_m) { return overlap_m > 0.0 ? overlap_m : 0.0; }

// Force on a walker from a body (or wall) at distance d along unit normal n (pointing to the walker),
// with the walker's tangential velocity relative to it.
Eigen::Vector2d BodyForce(const SocialForceConfig& c, double repulsion_n, double radius_sum_m, double distance_m,
                          const Eigen::Vector2d& n, const Eigen::Vector2d& relative_v) {
  const double overlap = radius_sum_m - distance_m;
  const Eigen::Vector2d t(-n.y(), n.x());
  const Eigen::Vector2d normal =
      (repulsion_n * std::exp(overlap / c.repulsion_range_m) + c.body_stiffness * Contact(overlap)) * n;
  const Eigen::Vector2d friction = -c.friction * Contact(overlap) * relative_v.dot(t) * t;
  return normal + friction;
}

}  // namespace

void SocialForceConfig::ValidateOrThrow() const {
  const std::pair<const char*, double> values[] = {{"mass_kg", mass_kg},
                                                   {"relaxation_time_s", relaxation_time_s},
                                                   {"repulsion_n", repulsion_n},
                                                   {"repulsion_range_m", repulsion_range_m},
                                                   {"body_stiffness", body_stiffness},
                                                   {"friction", friction},
                                                   {"wall_repulsion_n", wall_repulsion_n},
                                                   {"group_attraction", group_attraction},
                                                   {"group_repulsion", group_repulsion},
                                                   {"group_threshold_m", group_threshold_m},
                                                   {"max_speed_mps", max_speed_mps},
                                                   {"contact_margin_m", contact_margin_m}};
  for (const auto& [name, value] : values) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw InputError(std::string("crowd.") + name + " must be positive, got " + ShortestText(value));
    }
  }
}

Eigen::Vector2d ClosestPoint(const Obstacle& obstacle, const Eigen::Vector2d& p_W) {
  if (obstacle.kind == Obstacle::Kind::kCircle) {
    const Eigen::Vector2d d = p_W - obstacle.a_W;
    const double norm = d.norm();
    if (norm < kTiny) return obstacle.a_W + Eigen::Vector2d(obstacle.radius_m, 0.0);
    return obstacle.a_W + d * (obstacle.radius_m / norm);
  }
  const Eigen::Vector2d ab = obstacle.b_W - obstacle.a_W;
  const double length2 = ab.squaredNorm();
  const double s = length2 > 0.0 ? std::clamp((p_W - obstacle.a_W).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return obstacle.a_W + s * ab;
}

std::vector<Obstacle> BoxObstacles(const Eigen::Vector2d& center_W, const Eigen::Vector2d& half_size_m) {
  const Eigen::Vector2d corners[4] = {center_W + Eigen::Vector2d(-half_size_m.x(), -half_size_m.y()),
                                      center_W + Eigen::Vector2d(half_size_m.x(), -half_size_m.y()),
                                      center_W + Eigen::Vector2d(half_size_m.x(), half_size_m.y()),
                                      center_W + Eigen::Vector2d(-half_size_m.x(), half_size_m.y())};
  std::vector<Obstacle> sides;
  for (int k = 0; k < 4; ++k) sides.push_back({Obstacle::Kind::kSegment, corners[k], corners[(k + 1) % 4], 0.0});
  return sides;
}

void StepSocialForce(const SocialForceConfig& c, const std::vector<Obstacle>& obstacles, double dt_s,
                     std::vector<Walker>& walkers) {
  const size_t n = walkers.size();
  std::vector<Eigen::Vector2d> force(n, Eigen::Vector2d::Zero());

  // group centres (Moussaid 2010 attraction toward the centre of mass of the other members)
  int max_group = -1;
  for (const Walker& w : walkers) max_group = std::max(max_group, w.group);
  std::vector<Eigen::Vector2d> group_sum(static_cast<size_t>(max_group + 1), Eigen::Vector2d::Zero());
  std::vector<int> group_size(static_cast<size_t>(max_group + 1), 0);
  for (const Walker& w : walkers) {
    if (w.group < 0) continue;
    group_sum[static_cast<size_t>(w.group)] += w.p_W;
    ++group_size[static_cast<size_t>(w.group)];
  }

  for (size_t i = 0; i < n; ++i) {
    const Walker& wi = walkers[i];
    // driving force toward the goal (Helbing & Molnar 1995)
    const Eigen::Vector2d to_goal = wi.goal_W - wi.p_W;
    const double goal_distance = to_goal.norm();
    // slow down over the last half metre instead of orbiting the goal
    const double speed = wi.desired_speed_mps * std::min(1.0, goal_distance / 0.5);
    const Eigen::Vector2d desired_v =
        goal_distance > kTiny ? Eigen::Vector2d(to_goal / goal_distance * speed) : Eigen::Vector2d::Zero();
    force[i] += c.mass_kg * (desired_v - wi.v_W) / c.relaxation_time_s;

    // other walkers
    for (size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const Walker& wj = walkers[j];
      const Eigen::Vector2d d = wi.p_W - wj.p_W;
      const double distance = d.norm();
      const Eigen::Vector2d normal = distance > kTiny ? Eigen::Vector2d(d / distance) : Eigen::Vector2d(1.0, 0.0);
      force[i] += BodyForce(c, c.repulsion_n, wi.radius_m + wj.radius_m, distance, normal, wi.v_W - wj.v_W);
    }
    // walls and pillars
    for (const Obstacle& obstacle : obstacles) {
      const Eigen::Vector2d closest = ClosestPoint(obstacle, wi.p_W);
      Eigen::Vector2d d = wi.p_W - closest;
      double distance = d.norm();
      if (obstacle.kind == Obstacle::Kind::kCircle && (wi.p_W - obstacle.a_W).norm() < obstacle.radius_m) {
        d = -d;  // inside a pillar: push outward
        distance = -distance;
      }
      const Eigen::Vector2d normal =
          std::fabs(distance) > kTiny ? Eigen::Vector2d(d / std::fabs(distance)) : Eigen::Vector2d(1.0, 0.0);
      force[i] += BodyForce(c, c.wall_repulsion_n, wi.radius_m, distance, normal, wi.v_W);
    }
    // group cohesion: pulled toward the others' centre when too far from it
    if (wi.group >= 0 && group_size[static_cast<size_t>(wi.group)] > 1) {
      const auto g = static_cast<size_t>(wi.group);
      const Eigen::Vector2d centre = (group_sum[g] - wi.p_W) / (group_size[g] - 1);
      const Eigen::Vector2d to_centre = centre - wi.p_W;
      const double distance = to_centre.norm();
      if (distance > c.group_threshold_m) {
        force[i] += c.mass_kg * c.group_attraction * (distance - c.group_threshold_m) * to_centre / distance;
      } else if (distance > kTiny && distance < 2.0 * wi.radius_m) {
        force[i] -= c.mass_kg * c.group_repulsion * (2.0 * wi.radius_m - distance) * to_centre / distance;
      }
    }
  }

  // semi-implicit Euler with a speed cap
  for (size_t i = 0; i < n; ++i) {
    Walker& w = walkers[i];
    w.v_W += dt_s * force[i] / c.mass_kg;
    const double speed = w.v_W.norm();
    if (speed > c.max_speed_mps) w.v_W *= c.max_speed_mps / speed;
    w.p_W += dt_s * w.v_W;
  }

  // position correction: no overlap with each other or with obstacles, whatever the forces did
  for (int sweep = 0; sweep < kCorrectionIterations; ++sweep) {
    for (size_t i = 0; i < n; ++i) {
      for (size_t j = i + 1; j < n; ++j) {
        Eigen::Vector2d d = walkers[i].p_W - walkers[j].p_W;
        const double minimum = walkers[i].radius_m + walkers[j].radius_m + c.contact_margin_m;
        double distance = d.norm();
        if (distance >= minimum) continue;
        if (distance < kTiny) {
          d = Eigen::Vector2d(1.0, 0.0);  // coincident: separate along a fixed axis
          distance = 1.0;
        }
        const Eigen::Vector2d push = 0.5 * (minimum - d.norm()) * d / distance;
        walkers[i].p_W += push;
        walkers[j].p_W -= push;
      }
      for (const Obstacle& obstacle : obstacles) {
        Walker& w = walkers[i];
        const Eigen::Vector2d closest = ClosestPoint(obstacle, w.p_W);
        Eigen::Vector2d d = w.p_W - closest;
        double distance = d.norm();
        const bool inside = obstacle.kind == Obstacle::Kind::kCircle && (w.p_W - obstacle.a_W).norm() < obstacle.radius_m;
        if (inside) {
          d = -d;
          distance = -distance;
        }
        const double minimum = w.radius_m + c.contact_margin_m;
        if (distance >= minimum) continue;
        const Eigen::Vector2d normal =
            std::fabs(distance) > kTiny ? Eigen::Vector2d(d / std::fabs(distance)) : Eigen::Vector2d(1.0, 0.0);
        w.p_W += (minimum - distance) * normal;
        // drop the velocity component into the obstacle
        const double into = w.v_W.dot(normal);
        if (into < 0.0) w.v_W -= into * normal;
      }
    }
  }
}

}  // namespace tgrsim::sim
