#include "sim/tour.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

constexpr double kFrameS = 1.0 / 25.0;  // one video frame

// Runs a whole tour with visitors 2 m behind the robot; returns the states of every frame.
std::vector<TourState> RunTour(const HallConfig& hall, const TourConfig& config, uint64_t seed) {
  TourScript tour(hall, config, seed);
  std::vector<TourState> states;
  for (int frame = 0; frame < 25 * 600 && tour.state().phase != TourPhase::kFinished; ++frame) {
    const TourState& s = tour.state();
    const Eigen::Vector2d behind = s.p_W - 2.0 * Eigen::Vector2d(std::cos(s.heading_rad), std::sin(s.heading_rad));
    tour.Step(kFrameS, behind, true);
    states.push_back(tour.state());
  }
  return states;
}

TEST(TourTest, VisitsTheFourExhibitsInOrderAndStopsAbout22Seconds) {
  const HallConfig hall;
  const TourConfig config;
  const std::vector<TourState> states = RunTour(hall, config, 11);
  ASSERT_EQ(states.back().phase, TourPhase::kFinished);
  std::vector<int> dwell_order;
  std::vector<double> dwell_s;
  for (size_t k = 0; k < states.size(); ++k) {
    const bool dwell = states[k].phase == TourPhase::kDwell;
    const bool was_dwell = k > 0 && states[k - 1].phase == TourPhase::kDwell;
    if (dwell && !was_dwell) {
      dwell_order.push_back(states[k].stop);
      dwell_s.push_back(0.0);
    }
    if (dwell) dwell_s.back() += kFrameS;
  }
  EXPECT_EQ(dwell_order, (std::vector<int>{1, 2, 3, 4}));
  // a stop ends with the turn toward the next leg (the visitors in this test are already behind)
  const double max_turn_s = 180.0 / config.turn_rate_dps;
  for (const double seconds : dwell_s) {
    EXPECT_GE(seconds, config.dwell_s - config.dwell_jitter_s - 2 * kFrameS);
    EXPECT_LE(seconds, config.dwell_s + config.dwell_jitter_s + max_turn_s + 2 * kFrameS);
  }
  // greeting, four legs and stops, the way back: a few minutes of video
  EXPECT_GT(states.back().time_s, 100.0);
  EXPECT_LT(states.back().time_s, 300.0);
  EXPECT_NEAR((states.back().p_W - hall.start_W).norm(), 0.0, 1e-9);
}

TEST(TourTest, TransitMeansDriving) {
  // the base moves in every transit frame but the turns at waypoints; it never moves otherwise
  const std::vector<TourState> states = RunTour(HallConfig{}, TourConfig{}, 4);
  int transit = 0;
  int moving = 0;
  for (size_t k = 1; k < states.size(); ++k) {
    const bool moved = (states[k].p_W - states[k - 1].p_W).norm() > 1e-9;
    if (states[k].phase != TourPhase::kTransit) {
      // only the step that arrives (the previous frame was still transit) may have moved
      EXPECT_TRUE(!moved || states[k - 1].phase == TourPhase::kTransit) << states[k].time_s;
    } else {
      ++transit;
      moving += moved;
    }
  }
  EXPECT_GT(moving, 0.8 * transit);
}

TEST(TourTest, RobotKeepsClearOfWallsAndObstacles) {
  const HallConfig hall;
  const TourConfig config;
  for (const TourState& s : RunTour(hall, config, 5)) {
    for (const Obstacle& obstacle : HallObstacles(hall)) {
      EXPECT_GE((ClosestPoint(obstacle, s.p_W) - s.p_W).norm(), config.robot_radius_m - 1e-6) << s.time_s;
    }
  }
}

TEST(TourTest, HeadLooksForwardWhileDrivingAndTurnsAtRandomDuringStops) {
  const TourConfig config;
  double max_pan_dwell = 0.0;
  int forward_dwell_frames = 0;
  int dwell_frames = 0;
  for (const TourState& s : RunTour(HallConfig{}, config, 3)) {
    EXPECT_LE(std::fabs(s.pan_rad), config.pan_limit_deg * std::numbers::pi / 180.0 + 1e-9);
    if (s.phase == TourPhase::kDwell) {
      ++dwell_frames;
      max_pan_dwell = std::max(max_pan_dwell, std::fabs(s.pan_rad));
      forward_dwell_frames += std::fabs(s.pan_rad) < 1e-9;
    }
  }
  EXPECT_GT(max_pan_dwell, 0.5);                       // it does turn
  EXPECT_GT(forward_dwell_frames, dwell_frames / 10);  // and it also looks forward
}

TEST(TourTest, SeedsGiveRepeatableButDifferentTours) {
  const std::vector<TourState> a = RunTour(HallConfig{}, TourConfig{}, 1);
  const std::vector<TourState> b = RunTour(HallConfig{}, TourConfig{}, 1);
  const std::vector<TourState> c = RunTour(HallConfig{}, TourConfig{}, 2);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].pan_rad, b[k].pan_rad);
  EXPECT_NE(a.size(), c.size());  // other dwell jitters
}

TEST(TourTest, PathsGoAroundObstacles) {
  const HallConfig hall;
  // straight through pillar 3 at (5, 7.5)
  const auto path = PlanPath(hall, {3.0, 7.5}, {7.0, 7.5}, 0.35);
  ASSERT_GE(path.size(), 3u);
  for (size_t k = 1; k < path.size(); ++k) {
    // every segment keeps 0.35 m from the pillar's surface
    const Eigen::Vector2d a = path[k - 1];
    const Eigen::Vector2d b = path[k];
    for (int i = 0; i <= 100; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (i / 100.0);
      EXPECT_GE((p - Eigen::Vector2d(5.0, 7.5)).norm(), 0.25 + 0.35 - 1e-6);
    }
  }
}

TEST(TourTest, BadConfigsAreNamed) {
  TourConfig config;
  config.dwell_s = -1;
  EXPECT_THROW(TourScript(HallConfig{}, config, 1), InputError);
  config = TourConfig{};
  config.stop_distance_m = 30;
  try {
    TourScript(HallConfig{}, config, 1);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("tour: the stop at E1"), std::string::npos) << error.what();
  }
}

// A tour that cannot fit in kMaxTourSeconds is refused before its first step, naming the limit: a
// 10^7-second stop, or drives at 1 mm/s (the hall's stops are metres apart).
TEST(TourTest, ATourLongerThanTheLimitIsRefusedUpFront) {
  for (const auto& [dwell_s, speed_mps] : {std::pair{1e7, 0.8}, std::pair{22.0, 0.001}}) {
    TourConfig config;
    config.dwell_s = dwell_s;
    config.speed_mps = speed_mps;
    try {
      TourScript(HallConfig{}, config, 1);
      FAIL() << "a tour with dwell_s " << dwell_s << " and speed_mps " << speed_mps << " was planned";
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find("more than the limit of 3600 s"), std::string::npos) << error.what();
    }
  }
  // the default tour (4 stops of about 22 s) is well inside it
  EXPECT_NO_THROW(TourScript(HallConfig{}, TourConfig{}, 1));
}

}  // namespace
}  // namespace tgrsim::sim
