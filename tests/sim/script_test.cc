#include "sim/script.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/world.h"

namespace tgrsim::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kScriptTestDeg = std::numbers::pi / 180.0;

// The default hall with one pillar only: pillar 1 at (8, 10.5), radius 0.3.
HallConfig ScriptTestHall() {
  HallConfig hall;
  hall.pillars = {{{8.0, 10.5}, 0.3}};
  return hall;
}

// Person 1 at (10, 12), person 2 at (3, 9); both of crowd group 0, radius 0.25.
std::vector<Walker> ScriptTestWalkers() {
  std::vector<Walker> walkers(2);
  walkers[0].p_W = {10.0, 12.0};
  walkers[1].p_W = {3.0, 9.0};
  for (Walker& w : walkers) {
    w.goal_W = w.p_W;
    w.desired_speed_mps = 0.0;
    w.radius_m = 0.25;
    w.group = 0;
  }
  return walkers;
}

// What the runner sees at time_s: the robot at (4, 7.5) heading along +x, its camera 1.2 m up
// looking along +x (optical frame: +Cz forward = +Wx, +Cy down = -Wz, so +Cx = -Wy), the pan at
// pan_rad; persons 1 and 2 where their walkers are.
ScriptView ScriptTestView(double time_s, const std::vector<Walker>& walkers, const std::string& phase = "greeting",
                          double pan_rad = 0.0) {
  ScriptView view;
  view.time_s = time_s;
  view.phase = phase;
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = Eigen::Vector3d(0.0, -1.0, 0.0);
  R_WC.col(1) = Eigen::Vector3d(0.0, 0.0, -1.0);
  R_WC.col(2) = Eigen::Vector3d(1.0, 0.0, 0.0);
  view.X_WC.linear() = R_WC;
  view.X_WC.translation() = Eigen::Vector3d(4.0, 7.5, 1.2);
  view.robot_p_W = {4.0, 7.5};
  view.robot_heading_rad = 0.0;
  view.pan_rad = pan_rad;
  view.ids = {1, 2};
  for (const Walker& w : walkers) {
    view.head_W.emplace_back(w.p_W.x(), w.p_W.y(), 1.6);
  }
  return view;
}

ScriptedAction ScriptTestAction(ActionKind kind, int person, double start_s, double for_s) {
  ScriptedAction a;
  a.kind = kind;
  a.person = person;
  a.start_s = start_s;
  a.for_s = for_s;
  return a;
}

TEST(ScriptTest, HideBehindGoesBeyondThePillarOnTheCameraRayAndHoldsThere) {
  const HallConfig hall = ScriptTestHall();
  hall.ValidateOrThrow();
  ScriptConfig config;
  ScriptedAction hide = ScriptTestAction(ActionKind::kHideBehind, 1, 0.0, 2.0);
  hide.place = "pillar 1";
  hide.facing = Facing::kAway;
  config.actions = {hide};
  config.ValidateOrThrow(hall, 2);
  ScriptRunner runner(config, hall);
  std::vector<Walker> walkers = ScriptTestWalkers();

  // the ray from the camera centre (4, 7.5) through the pillar (8, 10.5) runs along (0.8, 0.6); the
  // spot lies pillar radius 0.3 + walker radius 0.25 + 0.15 = 0.7 m beyond the pillar's centre
  const Eigen::Vector2d spot_W(8.0 + 0.7 * 0.8, 10.5 + 0.7 * 0.6);  // (8.56, 10.92)
  runner.Step(ScriptTestView(0.0, walkers), walkers);
  const ActionRecord& record = runner.records().at(0);
  EXPECT_EQ(record.started_s, 0.0);
  ASSERT_EQ(record.start_W.size(), 1u);
  EXPECT_EQ(record.start_W[0], Eigen::Vector2d(10.0, 12.0));
  ASSERT_EQ(record.target_W.size(), 1u);
  EXPECT_NEAR((record.target_W[0] - spot_W).norm(), 0.0, 1e-9);
  // person 1 stands on that ray beyond the spot: the way there is straight, so its goal is the spot
  EXPECT_NEAR((walkers[0].goal_W - spot_W).norm(), 0.0, 1e-9);
  EXPECT_EQ(walkers[0].desired_speed_mps, 1.0);
  EXPECT_EQ(walkers[0].group, -1);  // out of the group while scripted
  EXPECT_TRUE(runner.Steers(0));
  EXPECT_EQ(runner.FacingOf(0), Facing::kFree);  // walking
  EXPECT_TRUE(std::isnan(record.hold_start_s));
  // person 2 is left to the crowd model
  EXPECT_FALSE(runner.Steers(1));
  EXPECT_EQ(walkers[1].group, 0);
  EXPECT_EQ(walkers[1].goal_W, Eigen::Vector2d(3.0, 9.0));

  // arrived at 1 s: the hold starts, standing, facing away
  walkers[0].p_W = spot_W;
  runner.Step(ScriptTestView(1.0, walkers), walkers);
  EXPECT_EQ(runner.records()[0].hold_start_s, 1.0);
  EXPECT_EQ(walkers[0].desired_speed_mps, 0.0);
  EXPECT_EQ(walkers[0].goal_W, spot_W);
  EXPECT_EQ(runner.FacingOf(0), Facing::kAway);
  EXPECT_EQ(walkers[0].group, -1);
  runner.Step(ScriptTestView(2.5, walkers), walkers);
  EXPECT_TRUE(std::isnan(runner.records()[0].hold_end_s));
  EXPECT_TRUE(std::isnan(runner.records()[0].ended_s));
  EXPECT_TRUE(runner.Steers(0));

  // the 2 s hold is over at 3 s: the action ends and the crowd model takes person 1 back
  runner.Step(ScriptTestView(3.0, walkers), walkers);
  EXPECT_EQ(runner.records()[0].hold_end_s, 3.0);
  EXPECT_EQ(runner.records()[0].ended_s, 3.0);
  EXPECT_EQ(walkers[0].group, 0);
  EXPECT_FALSE(runner.Steers(0));
  EXPECT_EQ(runner.FacingOf(0), Facing::kFree);
}

// A walk without a hold: its main window is the walk itself, from the start to the arrival.
TEST(ScriptTest, WalkToWithoutAHoldRecordsTheWalkAsItsWindow) {
  const HallConfig hall = ScriptTestHall();
  ScriptConfig config;
  ScriptedAction walk = ScriptTestAction(ActionKind::kWalkTo, 2, 0.5, 0.0);
  walk.point_W = {6.0, 9.0};
  walk.speed_mps = 0.8;
  config.actions = {walk};
  config.ValidateOrThrow(hall, 2);
  ScriptRunner runner(config, hall);
  std::vector<Walker> walkers = ScriptTestWalkers();
  runner.Step(ScriptTestView(0.0, walkers), walkers);
  EXPECT_TRUE(std::isnan(runner.records()[0].started_s));  // not yet
  EXPECT_FALSE(runner.Steers(1));
  runner.Step(ScriptTestView(0.5, walkers), walkers);
  EXPECT_EQ(runner.records()[0].started_s, 0.5);
  EXPECT_EQ(runner.records()[0].hold_start_s, 0.5);
  EXPECT_EQ(walkers[1].goal_W, Eigen::Vector2d(6.0, 9.0));
  EXPECT_EQ(walkers[1].desired_speed_mps, 0.8);
  walkers[1].p_W = {4.5, 9.0};  // half way
  runner.Step(ScriptTestView(2.0, walkers), walkers);
  EXPECT_TRUE(std::isnan(runner.records()[0].hold_end_s));
  walkers[1].p_W = {5.95, 9.0};  // 5 cm from the goal: arrived
  runner.Step(ScriptTestView(4.0, walkers), walkers);
  EXPECT_EQ(runner.records()[0].hold_end_s, 4.0);
  EXPECT_EQ(runner.records()[0].ended_s, 4.0);
  ASSERT_EQ(runner.records()[0].target_W.size(), 1u);
  EXPECT_EQ(runner.records()[0].target_W[0], Eigen::Vector2d(6.0, 9.0));
  EXPECT_EQ(walkers[1].group, 0);
}

TEST(ScriptTest, AnActionStartingWhileAnotherOfItsActorRunsThrows) {
  const HallConfig hall = ScriptTestHall();
  ScriptConfig config;
  ScriptedAction hide = ScriptTestAction(ActionKind::kHideBehind, 1, 0.0, 5.0);
  hide.place = "pillar 1";
  ScriptedAction hold = ScriptTestAction(ActionKind::kHold, 1, -1.0, 1.0);
  hold.after_phase = "dwell_E1";  // not an absolute start: the validation cannot see the overlap
  config.actions = {hide, hold};
  config.ValidateOrThrow(hall, 2);
  ScriptRunner runner(config, hall);
  std::vector<Walker> walkers = ScriptTestWalkers();
  runner.Step(ScriptTestView(0.0, walkers, "greeting"), walkers);
  try {
    runner.Step(ScriptTestView(0.5, walkers, "dwell_E1"), walkers);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("script action hold starts at 0.5 s while script action hide_behind"));
    EXPECT_THAT(error.what(), HasSubstr("of person 1 still runs"));
  }
}

TEST(ScriptTest, HeadSweepAsksTheRobotToPanToBothSidesAndBack) {
  const HallConfig hall = ScriptTestHall();
  ScriptConfig config;
  ScriptedAction sweep = ScriptTestAction(ActionKind::kHeadSweep, 0, 1.0, 0.0);
  sweep.amplitude_deg = 60.0;
  sweep.rate_dps = 30.0;
  config.actions = {sweep};
  config.ValidateOrThrow(hall, 2);
  ScriptRunner runner(config, hall);
  std::vector<Walker> walkers = ScriptTestWalkers();
  runner.Step(ScriptTestView(0.0, walkers, "greeting", 0.1), walkers);
  EXPECT_FALSE(runner.robot_move().Active());
  runner.Step(ScriptTestView(1.0, walkers, "greeting", 0.1), walkers);
  const RobotMove& move = runner.robot_move();
  ASSERT_TRUE(move.Active());
  ASSERT_EQ(move.pan_targets_rad.size(), 3u);
  EXPECT_NEAR(move.pan_targets_rad[0], 60.0 * kScriptTestDeg, 1e-12);
  EXPECT_NEAR(move.pan_targets_rad[1], -60.0 * kScriptTestDeg, 1e-12);
  EXPECT_EQ(move.pan_targets_rad[2], 0.1);  // back to where the head was
  EXPECT_NEAR(move.pan_rate_rps, 30.0 * kScriptTestDeg, 1e-12);
  EXPECT_TRUE(move.heading_targets_rad.empty());
  EXPECT_FALSE(runner.Steers(0));
  EXPECT_FALSE(runner.Steers(1));
  EXPECT_EQ(runner.records()[0].started_s, 1.0);
  EXPECT_EQ(runner.records()[0].hold_start_s, 1.0);
  EXPECT_EQ(runner.records()[0].robot_start_pan_rad, 0.1);
  runner.RobotMoveDone(5.0);
  EXPECT_FALSE(runner.robot_move().Active());
  EXPECT_EQ(runner.records()[0].hold_end_s, 5.0);
  EXPECT_EQ(runner.records()[0].ended_s, 5.0);
}

// --- the world with a script (no rendering: World::StepFrame only) ---

// Every person's floor position in each of `frames` frames.
std::vector<std::vector<Eigen::Vector2d>> ScriptTestPositions(const WorldConfig& config, int frames) {
  World world(config);
  std::vector<std::vector<Eigen::Vector2d>> out;
  for (int k = 0; k < frames; ++k) {
    world.StepFrame();
    std::vector<Eigen::Vector2d> positions;
    for (const Person& p : world.people()) positions.push_back(p.walker.p_W);
    out.push_back(positions);
  }
  return out;
}

TEST(ScriptTest, AWorldWithoutAScriptMovesExactlyAsWithAnEmptyOrIdleOne) {
  WorldConfig plain;
  plain.seed = 7;
  WorldConfig empty = plain;
  empty.script = ScriptConfig{};
  WorldConfig idle = plain;  // a script whose only action starts after the 8 s compared
  idle.script.actions = {ScriptTestAction(ActionKind::kHold, 1, 100.0, 1.0)};
  const auto a = ScriptTestPositions(plain, 200);
  const auto b = ScriptTestPositions(empty, 200);
  const auto c = ScriptTestPositions(idle, 200);
  ASSERT_EQ(a.size(), 200u);
  ASSERT_EQ(a.front().size(), 5u);
  EXPECT_NE(a.front(), a.back());  // the group moved
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
}

TEST(ScriptTest, AStrangerGetsId101AndStandsWhereItStartsUnlessMoved) {
  WorldConfig config;
  config.seed = 7;
  Stranger stranger;
  stranger.start_W = {17.0, 7.5};
  config.script.strangers = {stranger};
  World world(config);
  ASSERT_EQ(world.people().size(), 6u);
  for (int k = 0; k < 5; ++k) EXPECT_EQ(world.people()[static_cast<size_t>(k)].id, k + 1);
  const Person& p = world.people()[5];
  EXPECT_EQ(p.id, kStrangerIdBase + 1);
  EXPECT_EQ(p.id, 101);
  EXPECT_EQ(p.walker.group, -1);
  EXPECT_EQ(p.walker.p_W, Eigen::Vector2d(17.0, 7.5));
  for (int k = 0; k < 200; ++k) world.StepFrame();
  EXPECT_NEAR((world.people()[5].walker.p_W - Eigen::Vector2d(17.0, 7.5)).norm(), 0.0, 1e-6);
  EXPECT_TRUE(world.script_records().empty());
}

}  // namespace
}  // namespace tgrsim::sim
