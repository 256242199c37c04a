#include "sim/hall.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "common/input_error.h"
#include "sim/frames.h"
#include "sim/mujoco_model.h"
#include "sim/robot.h"

namespace tgrsim::sim {
namespace {

using ::testing::MatchesRegex;

std::string ValidationError(const HallConfig& config) {
  try {
    config.ValidateOrThrow();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(HallTest, DefaultHallIsValid) { EXPECT_EQ(ValidationError(HallConfig{}), ""); }

TEST(HallTest, BadLayoutsAreNamed) {
  HallConfig hall;
  hall.exhibits[2].p_W = {19.95, 3.0};
  EXPECT_THAT(ValidationError(hall), MatchesRegex("exhibit E3 at \\(19.95, 3\\) is inside a wall or outside the 20 x 15 m hall"));
  hall = HallConfig{};
  hall.exhibits.pop_back();
  EXPECT_THAT(ValidationError(hall), MatchesRegex("hall.exhibits must list 4 exhibits, got 3"));
  hall = HallConfig{};
  hall.pillars[0].p_W = hall.cases[0].p_W;
  EXPECT_THAT(ValidationError(hall), MatchesRegex("pillar 1 overlaps display case 1"));
  hall = HallConfig{};
  hall.width_m = -15;
  EXPECT_THAT(ValidationError(hall), MatchesRegex("hall.width_m must be positive, got -15"));
}

TEST(HallTest, RaysFromTheRobotHitTheWallsWhereTheLayoutPutsThem) {
  const HallConfig hall;
  const RobotConfig robot;
  const std::string xml = "<mujoco><asset>" + HallAssetXml() + "</asset><worldbody>" + HallWorldXml(hall) + RobotBodyXml(robot) +
                          "</worldbody></mujoco>";
  const ModelPtr model = LoadModelFromXml(xml, "hall.xml");
  const DataPtr data = MakeData(*model);
  // robot at the start facing +x; rays from its camera, the robot's own geoms excluded
  const Eigen::Isometry3d X_WR = BasePose(hall.start_W, 0.0);
  const int mocap = model->body_mocapid[mj_name2id(model.get(), mjOBJ_BODY, kRobotBaseBody)];
  for (int k = 0; k < 3; ++k) data->mocap_pos[3 * mocap + k] = X_WR.translation()[k];
  mj_forward(model.get(), data.get());
  const Eigen::Vector3d p_WC = FisheyeCameraPose(robot, X_WR, 0.0, 0.0).translation();
  auto cast = [&](const Eigen::Vector3d& direction, int* geom) {
    const mjtByte groups[6] = {1, 1, 1, 1, 1, 1};
    return mj_ray(model.get(), data.get(), p_WC.data(), direction.data(), groups, 1,
                  mj_name2id(model.get(), mjOBJ_BODY, "robot/head"), geom);
  };
  int geom = -1;
  // west: the wall's inner face at x = 0.1
  EXPECT_NEAR(cast({-1, 0, 0}, &geom), p_WC.x() - 0.1, 1e-9);
  EXPECT_EQ(geom, mj_name2id(model.get(), mjOBJ_GEOM, "hall/wall_west"));
  // east along y = 7.5: pillar 3 at (5, 7.5), radius 0.25
  EXPECT_NEAR(cast({1, 0, 0}, &geom), 5.0 - 0.25 - p_WC.x(), 1e-9);
  EXPECT_EQ(geom, mj_name2id(model.get(), mjOBJ_GEOM, "hall/pillar_3"));
  // up: the ceiling's lower face at the wall height
  EXPECT_NEAR(cast({0, 0, 1}, &geom), hall.wall_height_m - p_WC.z(), 1e-9);
  EXPECT_EQ(geom, mj_name2id(model.get(), mjOBJ_GEOM, "hall/ceiling"));
}

TEST(HallTest, ObstaclesMatchTheLayout) {
  const HallConfig hall;
  const std::vector<Obstacle> obstacles = HallObstacles(hall);
  // 4 walls, 4 sides per stand and case, one circle per pillar
  EXPECT_EQ(obstacles.size(), 4 + 4 * hall.exhibits.size() + hall.pillars.size() + 4 * hall.cases.size());
  // a walker at the start is clear of everything by more than a body
  for (const Obstacle& obstacle : obstacles) {
    EXPECT_GT((ClosestPoint(obstacle, hall.start_W) - hall.start_W).norm(), 0.5);
  }
}

}  // namespace
}  // namespace tgrsim::sim
