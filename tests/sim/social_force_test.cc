#include "sim/social_force.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

constexpr double kSubstepS = 0.01;  // 4 substeps of a 25 fps frame

// Smallest gap between walkers and between walkers and obstacles, minus the radii.
double MinimumClearance(const std::vector<Walker>& walkers, const std::vector<Obstacle>& obstacles) {
  double clearance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < walkers.size(); ++i) {
    for (size_t j = i + 1; j < walkers.size(); ++j) {
      clearance = std::min(clearance, (walkers[i].p_W - walkers[j].p_W).norm() - walkers[i].radius_m - walkers[j].radius_m);
    }
    for (const Obstacle& obstacle : obstacles) {
      const double to_surface = (walkers[i].p_W - ClosestPoint(obstacle, walkers[i].p_W)).norm();
      const bool inside = obstacle.kind == Obstacle::Kind::kCircle && (walkers[i].p_W - obstacle.a_W).norm() < obstacle.radius_m;
      clearance = std::min(clearance, (inside ? -to_surface : to_surface) - walkers[i].radius_m);
    }
  }
  return clearance;
}

TEST(SocialForceTest, WalkerReachesItsGoalAtItsSpeed) {
  std::vector<Walker> walkers(1);
  walkers[0].goal_W = {10.0, 0.0};
  walkers[0].desired_speed_mps = 1.2;
  double max_speed = 0.0;
  for (int step = 0; step < 1500; ++step) {
    StepSocialForce(SocialForceConfig{}, {}, kSubstepS, walkers);
    max_speed = std::max(max_speed, walkers[0].v_W.norm());
  }
  EXPECT_NEAR(walkers[0].p_W.x(), 10.0, 0.05);
  EXPECT_NEAR(max_speed, 1.2, 0.02);  // relaxes to the desired speed, no overshoot to speak of
}

TEST(SocialForceTest, HeadOnWalkersPassWithoutTouching) {
  std::vector<Walker> walkers(2);
  walkers[0].p_W = {0.0, 0.01};
  walkers[0].goal_W = {8.0, 0.01};
  walkers[1].p_W = {8.0, -0.01};
  walkers[1].goal_W = {0.0, -0.01};
  double clearance = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 2000; ++step) {
    StepSocialForce(SocialForceConfig{}, {}, kSubstepS, walkers);
    clearance = std::min(clearance, MinimumClearance(walkers, {}));
  }
  EXPECT_GE(clearance, 0.0);
  EXPECT_NEAR(walkers[0].p_W.x(), 8.0, 0.3);  // both got through
  EXPECT_NEAR(walkers[1].p_W.x(), 0.0, 0.3);
}

TEST(SocialForceTest, CrowdThroughAPillarAndWallsNeverInterpenetrates) {
  // twelve walkers cross a corridor with a pillar in the middle, toward opposite ends
  std::vector<Obstacle> obstacles = {{Obstacle::Kind::kSegment, {-1, -1.5}, {11, -1.5}, 0.0},
                                     {Obstacle::Kind::kSegment, {-1, 1.5}, {11, 1.5}, 0.0},
                                     {Obstacle::Kind::kCircle, {5.0, 0.0}, {0.0, 0.0}, 0.3}};
  std::vector<Walker> walkers;
  for (int k = 0; k < 12; ++k) {
    Walker w;
    const bool east = k % 2 == 0;
    w.p_W = {east ? 0.0 + 0.6 * (k / 4) : 10.0 - 0.6 * (k / 4), -0.9 + 0.6 * (k % 4)};
    w.goal_W = {east ? 10.0 : 0.0, w.p_W.y()};
    w.desired_speed_mps = 1.0 + 0.05 * k;
    walkers.push_back(w);
  }
  double clearance = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 3000; ++step) {
    StepSocialForce(SocialForceConfig{}, obstacles, kSubstepS, walkers);
    clearance = std::min(clearance, MinimumClearance(walkers, obstacles));
  }
  EXPECT_GE(clearance, 0.0);
  int arrived = 0;
  for (const Walker& w : walkers) arrived += (w.p_W - w.goal_W).norm() < 1.0;
  EXPECT_GE(arrived, 10);
}

TEST(SocialForceTest, GroupStaysTogetherBehindALeader) {
  // five members follow a goal that moves away; cohesion keeps them near each other
  std::vector<Walker> walkers(5);
  for (int k = 0; k < 5; ++k) {
    walkers[static_cast<size_t>(k)].p_W = {0.0, -1.0 + 0.5 * k};
    walkers[static_cast<size_t>(k)].group = 0;
    walkers[static_cast<size_t>(k)].desired_speed_mps = 0.8 + 0.1 * k;  // different paces
  }
  double max_spread = 0.0;
  for (int step = 0; step < 2000; ++step) {
    const Eigen::Vector2d goal(0.01 * step, 0.0);
    for (Walker& w : walkers) w.goal_W = goal;
    StepSocialForce(SocialForceConfig{}, {}, kSubstepS, walkers);
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Walker& w : walkers) centre += w.p_W / 5.0;
    for (const Walker& w : walkers) max_spread = std::max(max_spread, (w.p_W - centre).norm());
  }
  EXPECT_LT(max_spread, 2.5);
  EXPECT_GE(MinimumClearance(walkers, {}), 0.0);
}

TEST(SocialForceTest, SameInputsGiveTheSameSteps) {
  std::vector<Walker> a(3);
  for (int k = 0; k < 3; ++k) {
    a[static_cast<size_t>(k)].p_W = {0.3 * k, 0.1 * k};
    a[static_cast<size_t>(k)].goal_W = {5.0 - k, 2.0};
  }
  std::vector<Walker> b = a;
  for (int step = 0; step < 300; ++step) {
    StepSocialForce(SocialForceConfig{}, {}, kSubstepS, a);
    StepSocialForce(SocialForceConfig{}, {}, kSubstepS, b);
  }
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].p_W, b[k].p_W);
}

TEST(SocialForceTest, BadConfigIsNamed) {
  SocialForceConfig config;
  config.relaxation_time_s = 0.0;
  try {
    config.ValidateOrThrow();
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "crowd.relaxation_time_s must be positive, got 0");
  }
}

}  // namespace
}  // namespace tgrsim::sim
