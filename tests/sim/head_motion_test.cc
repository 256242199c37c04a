// StepAxis against limits checked step by step, hand-derived first steps and step counts, and the
// tour's closed-loop head (TourScript::EnableHeadControl / CommandHead) against the scripted one.
#include "sim/head_motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/tour.h"

namespace tgrsim::sim {
namespace {

constexpr double kHmDt = 1.0 / 25.0;  // one video frame
constexpr double kHmDeg = std::numbers::pi / 180.0;
constexpr double kHmSlack = 1e-12;  // rounding of angle + rate * dt (rad, rad/s)

// The tour's default head in closed loop: 40 deg/s (tour.head_rate_dps), 120 deg/s^2
// (head.accel_dps2), the robot's joint range +-170 deg.
AxisLimits HmDefaultPan() { return {40.0 * kHmDeg, 120.0 * kHmDeg, -170.0 * kHmDeg, 170.0 * kHmDeg}; }
AxisLimits HmDefaultTilt() { return {40.0 * kHmDeg, 120.0 * kHmDeg, -35.0 * kHmDeg, 35.0 * kHmDeg}; }

std::string HmDescribe(const AxisLimits& l) {
  std::ostringstream out;
  out.precision(17);
  out << "limits {rate " << l.max_rate_rps << ", accel " << l.max_accel_rps2 << ", range [" << l.min_rad << ", " << l.max_rad
      << "]}";
  return out.str();
}

// The steps a trapezoidal move of distance D from rest to rest takes, derived by hand.
//
// Continuous profile with rate limit V and acceleration a: when D >= V^2 / a it ramps up for V / a,
// cruises and ramps down for V / a: T = D / V + V / a; otherwise it is a triangle: T = 2 sqrt(D / a).
//
// The discrete axis changes its rate by at most a dt at the start of each step and then moves rate
// * dt. Ramping up, after j steps its rate is j a dt and it has moved (1 + 2 + ... + j) a dt^2 =
// j (j + 1) / 2 a dt^2, more than the continuous a (j dt)^2 / 2; braking from rate n a dt it stops
// after n steps having moved n (n + 1) / 2 a dt^2, again more than the continuous n^2 / 2 a dt^2
// in the same time, and it cruises at the same V. So each phase of the discrete profile is at least
// as quick as the continuous one, and it can lose only: one step where the ramp up meets the
// braking curve or the rate limit at a rate below both (a partial step), and one step to land the
// remainder of the distance, which the braking curve leaves as a fraction of a step. Hence
// N <= ceil(T / dt) + 2.
int HmMaxStepsFromRest(double distance, const AxisLimits& l, double dt) {
  const double v = l.max_rate_rps;
  const double a = l.max_accel_rps2;
  const double t = distance >= v * v / a ? distance / v + v / a : 2.0 * std::sqrt(distance / a);
  return static_cast<int>(std::ceil(t / dt)) + 2;
}

// Steps one axis through targets that change at random frames (reversals mid-motion, targets
// beyond the joint range) and checks every step against the limits; limits are drawn as a scenario
// may set them: rates of 5..120 deg/s, accelerations of 1..100000 deg/s^2 (log-uniform, as
// head.accel_dps2 allows), joint ranges around 0.
TEST(HeadMotionTest, EveryStepStaysWithinTheRateAccelerationAndJointLimits) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst_rate = 0.0, worst_accel = 0.0, worst_range = 0.0, worst_motion = 0.0;
  std::string rate_case, accel_case, range_case, motion_case;
  int steps = 0;
  for (int trial = 0; trial < 400; ++trial) {
    AxisLimits limits;
    limits.max_rate_rps = (5.0 + 115.0 * unit(rng)) * kHmDeg;
    limits.max_accel_rps2 = std::pow(10.0, 5.0 * unit(rng)) * kHmDeg;
    limits.min_rad = -(10.0 + 170.0 * unit(rng)) * kHmDeg;
    limits.max_rad = (10.0 + 170.0 * unit(rng)) * kHmDeg;
    AxisState state;
    state.angle_rad = limits.min_rad + (limits.max_rad - limits.min_rad) * unit(rng);
    double target = state.angle_rad;
    for (int k = 0; k < 250; ++k, ++steps) {
      // a new target on about one frame in 12: often while the axis still moves, a third of them
      // beyond the joint range
      if (unit(rng) < 1.0 / 12.0) target = (-1.5 + 3.0 * unit(rng)) * std::max(-limits.min_rad, limits.max_rad);
      const AxisState next = StepAxis(state, target, limits, kHmDt);
      const auto where = [&] {
        std::ostringstream out;
        out.precision(17);
        out << "trial " << trial << " step " << k << " " << HmDescribe(limits) << " from {" << state.angle_rad << ", "
            << state.rate_rps << "} toward " << target << " -> {" << next.angle_rad << ", " << next.rate_rps << "}";
        return out.str();
      };
      const double rate_excess = std::fabs(next.rate_rps) - limits.max_rate_rps;
      const double accel_excess = std::fabs(next.rate_rps - state.rate_rps) - limits.max_accel_rps2 * kHmDt;
      const double range_excess = std::max(limits.min_rad - next.angle_rad, next.angle_rad - limits.max_rad);
      const double motion_error = std::fabs((next.angle_rad - state.angle_rad) - next.rate_rps * kHmDt);
      if (rate_excess > worst_rate) {
        worst_rate = rate_excess;
        rate_case = where();
      }
      if (accel_excess > worst_accel) {
        worst_accel = accel_excess;
        accel_case = where();
      }
      if (range_excess > worst_range) {
        worst_range = range_excess;
        range_case = where();
      }
      if (motion_error > worst_motion) {
        worst_motion = motion_error;
        motion_case = where();
      }
      state = next;
    }
  }
  EXPECT_EQ(steps, 400 * 250);
  EXPECT_LE(worst_rate, kHmSlack) << "|rate| above max_rate, worst at " << rate_case;
  EXPECT_LE(worst_accel, kHmSlack) << "rate change above max_accel * dt, worst at " << accel_case;
  EXPECT_LE(worst_range, kHmSlack) << "angle outside the joint range, worst at " << range_case;
  EXPECT_LE(worst_motion, kHmSlack) << "angle change != rate * dt, worst at " << motion_case;
}

// From rest toward a fixed target (inside the range or beyond it): the axis moves toward the
// clamped target only, never past it, lands on it exactly within the hand-derived step count, and
// its rate is 0 on the next step and stays 0.
TEST(HeadMotionTest, FromRestAFixedTargetIsReachedExactlyWithoutOvershoot) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int landed = 0;
  int overshoots = 0;
  int moved_back = 0;  // steps away from the target (after passing it)
  double worst_overshoot = 0.0;
  std::string overshoot_case;
  for (int trial = 0; trial < 300; ++trial) {
    AxisLimits limits;
    limits.max_rate_rps = (5.0 + 115.0 * unit(rng)) * kHmDeg;
    limits.max_accel_rps2 = (20.0 + 980.0 * unit(rng)) * kHmDeg;
    limits.min_rad = -(30.0 + 150.0 * unit(rng)) * kHmDeg;
    limits.max_rad = (30.0 + 150.0 * unit(rng)) * kHmDeg;
    const double start = (-20.0 + 40.0 * unit(rng)) * kHmDeg;
    const double target = (-250.0 + 500.0 * unit(rng)) * kHmDeg;  // some beyond the range
    const double goal = std::clamp(target, limits.min_rad, limits.max_rad);
    const double direction = goal > start ? 1.0 : -1.0;
    const int max_steps = HmMaxStepsFromRest(std::fabs(goal - start), limits, kHmDt);
    AxisState state{start, 0.0};
    int reached = -1;
    for (int k = 1; k <= max_steps + 50 && reached < 0; ++k) {
      const AxisState next = StepAxis(state, target, limits, kHmDt);
      const double beyond = direction * (next.angle_rad - goal);
      if (beyond > kHmSlack) {
        ++overshoots;
        if (beyond > worst_overshoot) {
          std::ostringstream where;
          where.precision(17);
          where << "trial " << trial << " step " << k << " " << HmDescribe(limits) << " from " << start << " toward " << goal
                << ": angle " << next.angle_rad;
          worst_overshoot = beyond;
          overshoot_case = where.str();
        }
      }
      moved_back += direction * (next.angle_rad - state.angle_rad) < -kHmSlack;
      state = next;
      if (state.angle_rad == goal) reached = k;
    }
    ASSERT_GT(reached, 0) << "trial " << trial << " " << HmDescribe(limits) << " never landed on " << goal;
    EXPECT_LE(reached, max_steps) << "trial " << trial << " " << HmDescribe(limits) << " from " << start << " to " << goal;
    // at rest there from the next step on
    for (int k = 0; k < 3; ++k) {
      state = StepAxis(state, target, limits, kHmDt);
      EXPECT_EQ(state.rate_rps, 0.0) << "trial " << trial;
      EXPECT_EQ(state.angle_rad, goal) << "trial " << trial;
    }
    ++landed;
  }
  EXPECT_EQ(landed, 300);
  EXPECT_EQ(overshoots, 0) << "worst overshoot " << worst_overshoot << " rad at " << overshoot_case;
  EXPECT_EQ(moved_back, 0);
}

// The tour's own numbers, by hand: 40 deg/s, 120 deg/s^2, from 0 to 0.5 rad. V^2 / a = 0.2327 rad
// < 0.5 rad, so T = 0.5 / 0.6981 + 0.6981 / 2.0944 = 1.0495 s: at most ceil(26.24) + 2 = 29 steps.
TEST(HeadMotionTest, TheDefaultHeadPansHalfARadianWithoutPassingIt) {
  const AxisLimits limits = HmDefaultPan();
  EXPECT_EQ(HmMaxStepsFromRest(0.5, limits, kHmDt), 29);
  AxisState state;
  double furthest = 0.0;
  int reached = -1;
  for (int k = 1; k <= 60; ++k) {
    state = StepAxis(state, 0.5, limits, kHmDt);
    furthest = std::max(furthest, state.angle_rad);
    if (reached < 0 && state.angle_rad == 0.5) reached = k;
  }
  EXPECT_GT(reached, 0);
  EXPECT_LE(reached, 29);
  EXPECT_EQ(state.angle_rad, 0.5);
  EXPECT_EQ(state.rate_rps, 0.0);
  EXPECT_LE(furthest, 0.5 + kHmSlack) << "overshot by " << furthest - 0.5 << " rad";
}

// From rest with acceleration a and a rate limit far above: the first step's rate is a dt, its
// motion a dt^2; the second's 2 a dt (far from the target, the braking curve allows much more).
TEST(HeadMotionTest, FromRestTheFirstStepAcceleratesByADt) {
  const AxisLimits limits{100.0, 2.0, -10.0, 10.0};
  const AxisState first = StepAxis({0.0, 0.0}, 5.0, limits, kHmDt);
  EXPECT_DOUBLE_EQ(first.rate_rps, 2.0 * kHmDt);  // 0.08 rad/s
  EXPECT_DOUBLE_EQ(first.angle_rad, 2.0 * kHmDt * kHmDt);
  const AxisState second = StepAxis(first, 5.0, limits, kHmDt);
  EXPECT_DOUBLE_EQ(second.rate_rps, 4.0 * kHmDt);
  EXPECT_DOUBLE_EQ(second.angle_rad, 3.0 * 2.0 * kHmDt * kHmDt);
  // toward a negative target: the same, mirrored
  const AxisState mirrored = StepAxis({0.0, 0.0}, -5.0, limits, kHmDt);
  EXPECT_DOUBLE_EQ(mirrored.rate_rps, -2.0 * kHmDt);
  // at the rate limit it cruises: 1 rad/s with a large acceleration stays 1 rad/s
  const AxisState cruise = StepAxis({0.0, 1.0}, 5.0, {1.0, 50.0, -10.0, 10.0}, kHmDt);
  EXPECT_DOUBLE_EQ(cruise.rate_rps, 1.0);
  EXPECT_DOUBLE_EQ(cruise.angle_rad, kHmDt);
}

// A stiff axis (accel * dt above the rate limit: 100 rad/s^2 * 0.04 s = 4 rad/s > 0.1 rad/s) still
// moves at most max_rate * dt = 4 mrad per step, also on the step that lands: 10 mrad away takes 3
// steps (4 + 4 + 2 mrad), not one step at 0.25 rad/s.
TEST(HeadMotionTest, AStiffAxisLandsWithinItsRateLimit) {
  const AxisLimits limits{0.1, 100.0, -1.0, 1.0};
  AxisState state;
  int steps = 0;
  while (state.angle_rad != 0.01 && steps < 10) {
    state = StepAxis(state, 0.01, limits, kHmDt);
    ++steps;
    EXPECT_LE(std::fabs(state.rate_rps), limits.max_rate_rps + kHmSlack) << "step " << steps;
  }
  EXPECT_EQ(steps, 3);
}

// At the target and at rest it stays put; a target beyond the range is clamped to the range's end.
TEST(HeadMotionTest, AtRestOnTheTargetItStaysAndTargetsAreClampedToTheRange) {
  const AxisLimits limits = HmDefaultTilt();
  const AxisState still = StepAxis({0.2, 0.0}, 0.2, limits, kHmDt);
  EXPECT_EQ(still.angle_rad, 0.2);
  EXPECT_EQ(still.rate_rps, 0.0);
  AxisState state;
  for (int k = 0; k < 200; ++k) state = StepAxis(state, 3.0, limits, kHmDt);
  EXPECT_EQ(state.angle_rad, limits.max_rad);
  EXPECT_EQ(state.rate_rps, 0.0);
}

// ---- the tour's closed-loop head

// Visitors 2 m behind the robot, all gathered (the tour sets off as soon as it may).
Eigen::Vector2d HmBehind(const TourState& s) {
  return s.p_W - 2.0 * Eigen::Vector2d(std::cos(s.heading_rad), std::sin(s.heading_rad));
}

TEST(TourHeadTest, TheHeadFollowsTheCommandInTheGreetingAndLooksForwardWhileDriving) {
  const AxisLimits pan = HmDefaultPan();
  const AxisLimits tilt = HmDefaultTilt();
  TourScript tour(HallConfig{}, TourConfig{}, 3);
  EXPECT_FALSE(tour.HeadControlled());
  tour.EnableHeadControl(pan, tilt);
  EXPECT_TRUE(tour.HeadControlled());
  tour.CommandHead(0.5, 0.0);
  const int max_steps = HmMaxStepsFromRest(0.5, pan, kHmDt);  // 29 (TheDefaultHeadPansHalfARadian...)
  double previous_pan = tour.state().pan_rad;
  double previous_rate = 0.0;
  int greeting_frames = 0;
  int reached = -1;
  int transit_frames = 0;
  int forward_in_transit = 0;
  for (int frame = 1; frame <= 25 * 120 && tour.state().phase != TourPhase::kDwell; ++frame) {
    tour.Step(kHmDt, HmBehind(tour.state()), true);
    const TourState& s = tour.state();
    const double rate = (s.pan_rad - previous_pan) / kHmDt;
    // within the limits in every frame, whatever the phase
    EXPECT_LE(std::fabs(rate), pan.max_rate_rps + 1e-9) << "frame " << frame;
    EXPECT_LE(std::fabs(rate - previous_rate), pan.max_accel_rps2 * kHmDt + 1e-9) << "frame " << frame;
    EXPECT_EQ(s.tilt_rad, 0.0) << "frame " << frame;
    if (s.phase == TourPhase::kGreeting && !s.leaving) {
      ++greeting_frames;
      // toward 0.5 and never past it; there within the hand-derived steps, and there it stays
      EXPECT_GE(s.pan_rad, previous_pan - kHmSlack) << "frame " << frame;
      EXPECT_LE(s.pan_rad, 0.5 + kHmSlack) << "frame " << frame;
      if (reached < 0 && s.pan_rad == 0.5) reached = frame;
      if (reached > 0) {
        EXPECT_EQ(s.pan_rad, 0.5) << "frame " << frame;
      }
    }
    if (s.phase == TourPhase::kTransit) {
      ++transit_frames;
      // the drive starts with the head forward (within half a degree) and it is then brought to 0
      EXPECT_LT(std::fabs(s.pan_rad), 0.5 * kHmDeg) << "frame " << frame;
      forward_in_transit += s.pan_rad == 0.0;
    }
    previous_rate = rate;
    previous_pan = s.pan_rad;
  }
  EXPECT_NEAR(greeting_frames, 175, 1);  // greeting_s 7 at 25 fps
  ASSERT_GT(reached, 0) << "the pan never reached 0.5 in the greeting";
  EXPECT_LE(reached, max_steps);
  ASSERT_GT(transit_frames, 25);
  EXPECT_GT(forward_in_transit, transit_frames - 5);
  EXPECT_EQ(tour.state().phase, TourPhase::kDwell) << "the tour did not reach its first stop";
}

TEST(TourHeadTest, TheHeadFollowsTheCommandAtAStop) {
  TourScript tour(HallConfig{}, TourConfig{}, 5);
  tour.EnableHeadControl(HmDefaultPan(), HmDefaultTilt());
  tour.CommandHead(-0.4, 0.1);
  int frame = 0;
  for (; tour.state().phase != TourPhase::kDwell && frame < 25 * 120; ++frame) {
    tour.Step(kHmDt, HmBehind(tour.state()), true);
  }
  ASSERT_EQ(tour.state().phase, TourPhase::kDwell);
  // arriving from the drive, the head looks forward; then it turns to the command and holds it
  EXPECT_LT(std::fabs(tour.state().pan_rad), 0.5 * kHmDeg);
  for (int k = 0; k < 50; ++k) tour.Step(kHmDt, HmBehind(tour.state()), true);
  ASSERT_EQ(tour.state().phase, TourPhase::kDwell);
  EXPECT_FALSE(tour.state().leaving);
  EXPECT_EQ(tour.state().pan_rad, -0.4);
  EXPECT_EQ(tour.state().tilt_rad, 0.1);
  // a new command moves it on
  tour.CommandHead(0.3, 0.0);
  for (int k = 0; k < 75; ++k) tour.Step(kHmDt, HmBehind(tour.state()), true);
  EXPECT_EQ(tour.state().pan_rad, 0.3);
  EXPECT_EQ(tour.state().tilt_rad, 0.0);
}

// A scripted head move takes the head from the closed loop while it runs; afterwards the closed
// loop starts from the head's actual motion. Here the move holds the head where it is (one target:
// its current pan), so the head stands still after it, and the closed loop must accelerate from rest
// (at most a dt^2 on its first step), not resume the rate it had before the move.
TEST(TourHeadTest, AfterAScriptedHeadMoveTheClosedLoopStartsFromTheHeadsRest) {
  const AxisLimits pan = HmDefaultPan();
  TourScript tour(HallConfig{}, TourConfig{}, 3);
  tour.EnableHeadControl(pan, HmDefaultTilt());
  tour.CommandHead(1.5, 0.0);
  for (int k = 0; k < 12; ++k) tour.Step(kHmDt, HmBehind(tour.state()), true);  // at 40 deg/s by now
  RobotMove hold;
  hold.pan_targets_rad = {tour.state().pan_rad};
  hold.pan_rate_rps = 1.0;
  tour.StartMove(hold);
  const double before = tour.state().pan_rad;
  tour.Step(kHmDt, HmBehind(tour.state()), true);
  EXPECT_EQ(tour.state().pan_rad, before);  // the move: already there
  EXPECT_FALSE(tour.MoveRunning());
  tour.Step(kHmDt, HmBehind(tour.state()), true);
  EXPECT_LE(tour.state().pan_rad - before, pan.max_accel_rps2 * kHmDt * kHmDt + kHmSlack)
      << "the closed loop resumed at " << (tour.state().pan_rad - before) / kHmDt << " rad/s from a standing head";
}

// Without EnableHeadControl the head is the tour's own: CommandHead changes nothing, the pan is
// forward during the greeting and every frame equals that of a tour never commanded.
TEST(TourHeadTest, WithoutHeadControlTheCommandHasNoEffect) {
  TourScript commanded(HallConfig{}, TourConfig{}, 9);
  TourScript own(HallConfig{}, TourConfig{}, 9);
  commanded.CommandHead(0.5, 0.2);
  EXPECT_FALSE(commanded.HeadControlled());
  int dwell_frames = 0;
  for (int frame = 1; frame <= 25 * 60; ++frame) {
    commanded.Step(kHmDt, HmBehind(commanded.state()), true);
    own.Step(kHmDt, HmBehind(own.state()), true);
    const TourState& c = commanded.state();
    ASSERT_EQ(c.pan_rad, own.state().pan_rad) << "frame " << frame;
    ASSERT_EQ(c.tilt_rad, own.state().tilt_rad) << "frame " << frame;
    if (c.phase == TourPhase::kGreeting) {
      EXPECT_EQ(c.pan_rad, 0.0) << "frame " << frame;
      EXPECT_EQ(c.tilt_rad, 0.0) << "frame " << frame;
    }
    dwell_frames += c.phase == TourPhase::kDwell;
  }
  EXPECT_GT(dwell_frames, 0);  // the comparison reached a stop, where the tour's head turns at random
}

}  // namespace
}  // namespace tgrsim::sim

namespace tgrsim::sim {
namespace {

// The length of each stop (greeting and exhibits: from the phase's start until the robot starts
// leaving) of a whole tour with the group always behind, the head scripted or commanded to `pan`.
std::vector<double> HmStopLengths(bool controlled, double pan) {
  TourScript tour(HallConfig{}, TourConfig{}, 11);
  if (controlled) {
    tour.EnableHeadControl(HmDefaultPan(), HmDefaultTilt());
    tour.CommandHead(pan, 0.0);
  }
  std::vector<double> lengths;
  double start_s = 0.0;
  bool stopped = true;
  bool leaving = false;
  for (int frame = 0; tour.state().phase != TourPhase::kFinished && frame < 25 * 3600; ++frame) {
    tour.Step(kHmDt, HmBehind(tour.state()), true);
    const TourState& s = tour.state();
    const bool at_stop = s.phase == TourPhase::kGreeting || s.phase == TourPhase::kDwell;
    if (at_stop && !stopped) start_s = s.time_s;
    if (s.leaving && !leaving) lengths.push_back(s.time_s - start_s);
    stopped = at_stop;
    leaving = s.leaving;
  }
  return lengths;
}

TEST(TourHeadTest, AClosedLoopRoundHasTheOpenLoopsStops) {
  // the scripted head's random poses and the stops' lengths come from one generator: the closed
  // loop must draw the poses it does not use, or its stops would be other lengths than the open
  // loop's (same seed, another round)
  const std::vector<double> open = HmStopLengths(false, 0.0);
  ASSERT_EQ(open.size(), 5u);  // the greeting and four exhibits
  for (const double pan : {0.0, 0.8}) {
    const std::vector<double> closed = HmStopLengths(true, pan);
    ASSERT_EQ(closed.size(), open.size());
    for (size_t k = 0; k < open.size(); ++k) EXPECT_NEAR(closed[k], open[k], 1e-9) << "stop " << k << ", pan " << pan;
  }
}

}  // namespace
}  // namespace tgrsim::sim
