#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/social_force.h"

namespace tgrsim::sim {

// One exhibit: a stand the robot stops in front of.
struct Exhibit {
  std::string name;                             // "E1".."E4"
  Eigen::Vector2d p_W{0.0, 0.0};                // stand centre on the floor (m)
  Eigen::Vector3d stand_size_m{0.6, 0.6, 1.1};  // width, depth, height
  Eigen::Vector3f rgb{0.55f, 0.35f, 0.2f};
};

// A round pillar.
struct Pillar {
  Eigen::Vector2d p_W{0.0, 0.0};
  double radius_m{0.3};
};

// A box-shaped display case, axis-aligned.
struct DisplayCase {
  Eigen::Vector2d p_W{0.0, 0.0};
  Eigen::Vector3d size_m{1.2, 0.6, 1.0};  // x extent, y extent, height
};

// The hall: a rectangle [0, length] x [0, width] with walls, exhibits on a loop route from a start
// point and back, pillars and display cases that occlude people. Defaults: the 20 x 15 m hall of
// the tour scenario.
struct HallConfig {
  double length_m{20.0};
  double width_m{15.0};
  double wall_height_m{3.5};
  double wall_thickness_m{0.2};
  Eigen::Vector2d start_W{3.0, 7.5};  // where the tour starts and ends
  std::vector<Exhibit> exhibits{{"E1", {6.0, 12.5}}, {"E2", {15.0, 12.5}}, {"E3", {16.5, 3.0}}, {"E4", {7.0, 2.5}}};
  std::vector<Pillar> pillars{{{10.5, 10.0}}, {{11.0, 5.0}}, {{5.0, 7.5}, 0.25}};
  std::vector<DisplayCase> cases{{{13.0, 8.5}}, {{8.0, 5.5}, {0.8, 0.8, 1.2}}};

  // Throws InputError naming the first bad value: sizes not positive, fewer or more than 4
  // exhibits, anything (exhibit, pillar, case, start) inside a wall or outside the hall, or
  // objects overlapping each other.
  void ValidateOrThrow() const;
};

// An object's footprint on the floor as a circle (a box by its half diagonal).
struct Footprint {
  std::string what;  // "exhibit E1", "pillar 2", "display case 1"
  Eigen::Vector2d p_W{0.0, 0.0};
  double radius_m{0.0};
};

// Returns the footprints of the stands, pillars and display cases.
std::vector<Footprint> HallFootprints(const HallConfig& config);

// Returns the hall's MJCF <asset> content (the floor's checker material).
std::string HallAssetXml();

// Returns the hall's MJCF <worldbody> content: floor, walls, ceiling, stands, pillars, cases and
// world-fixed lights (the renderer's headlight is ambient only).
std::string HallWorldXml(const HallConfig& config);

// Returns the hall's walls, pillars, stands and cases as obstacles for the crowd model.
std::vector<Obstacle> HallObstacles(const HallConfig& config);

}  // namespace tgrsim::sim
