// The built-in head controllers frame by frame, on tracks placed at chosen directions (a ray
// projected through the camera and a small box around its pixel), and the registry.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "camera_model/camera_intrinsics.h"
#include "common/input_error.h"
#include "head_control/command_controller.h"
#include "head_control/follow_group.h"
#include "head_control/follow_person.h"
#include "head_control/head_geometry.h"
#include "head_control/registry.h"
#include "head_control/scan.h"
#include "head_control/scripted_head.h"

namespace tgrsim::head_control {
namespace {

using ::testing::HasSubstr;

constexpr double kCtlDeg = std::numbers::pi / 180.0;
constexpr double kCtlNear = 1e-6;  // rad: a direction through a box centre and back

// The default 180-degree fisheye, the robot's default joint range (+-170 deg pan, +-35 deg tilt).
HeadContext CtlContext(double pan_limit_deg = 170.0) {
  return {camera_model::DefaultFisheye(), pan_limit_deg * kCtlDeg, 35.0 * kCtlDeg, 25.0};
}

// A track whose box centre is the pixel of the direction (azimuth, elevation) in the base frame
// with the head at pan_deg (tilt 0).
HeadTrack CtlTrackAt(int id, double azimuth_deg, double pan_deg = 0.0, double elevation_deg = 0.0) {
  static const camera_model::CameraModel camera(camera_model::DefaultFisheye());
  const double az = azimuth_deg * kCtlDeg;
  const double el = elevation_deg * kCtlDeg;
  const Eigen::Vector3d ray(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const camera_model::Projection p = ProjectRay_R(camera, ray, pan_deg * kCtlDeg, 0.0);
  EXPECT_TRUE(p.valid) << "azimuth " << azimuth_deg << " is outside the view at pan " << pan_deg;
  return {id, p.uv_px.x() - 10.0, p.uv_px.y() - 25.0, 20.0, 50.0, 0.9};
}

// Frame `frame` at 25 fps with the head at pan_deg.
HeadInput CtlInput(int frame, std::vector<HeadTrack> tracks, double pan_deg = 0.0, int vip_track_id = 0) {
  HeadInput input;
  input.frame = frame;
  input.time_s = frame / 25.0;
  input.phase = "greeting";
  input.at_stop = true;
  input.pan_rad = pan_deg * kCtlDeg;
  input.tracks = std::move(tracks);
  input.vip_track_id = vip_track_id;
  return input;
}

// The pan target of one step, in degrees.
double CtlPanDeg(HeadController& controller, const HeadInput& input) {
  const std::optional<HeadTarget> target = controller.Step(input);
  EXPECT_TRUE(target.has_value()) << "frame " << input.frame;
  if (!target) return NAN;
  EXPECT_EQ(target->tilt_rad, 0.0) << "frame " << input.frame;
  return target->pan_rad / kCtlDeg;
}

// ---- follow_group

TEST(FollowGroupTest, ATrackCountsOnceSeenConfirmFramesTimes) {
  FollowGroupConfig config;
  config.confirm_frames = 4;
  const auto head = MakeHeadController(config, CtlContext());
  ASSERT_NE(head, nullptr);
  for (int frame = 1; frame <= 3; ++frame) {
    EXPECT_EQ(CtlPanDeg(*head, CtlInput(frame, {CtlTrackAt(3, 40.0)})), 0.0) << "frame " << frame;
  }
  const std::optional<HeadTarget> fourth = head->Step(CtlInput(4, {CtlTrackAt(3, 40.0)}));
  ASSERT_TRUE(fourth.has_value());
  EXPECT_NEAR(fourth->pan_rad, 40.0 * kCtlDeg, kCtlNear);
  EXPECT_EQ(fourth->followed_id, 0);  // a group, no one id
}

TEST(FollowGroupTest, ATrackUnseenLongerThanMaxAgeStartsItsCountAgain) {
  FollowGroupConfig config;
  config.confirm_frames = 4;
  config.max_age_s = 1.0;
  const auto head = MakeHeadController(config, CtlContext());
  for (int frame = 1; frame <= 3; ++frame) CtlPanDeg(*head, CtlInput(frame, {CtlTrackAt(3, 40.0)}));
  // 2 s later (frame 53): seen three times before, but too long ago: counted from 1 again
  for (int frame = 53; frame <= 55; ++frame) {
    EXPECT_EQ(CtlPanDeg(*head, CtlInput(frame, {CtlTrackAt(3, 40.0)})), 0.0) << "frame " << frame;
  }
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(56, {CtlTrackAt(3, 40.0)})), 40.0, kCtlNear);
  // a gap shorter than max_age keeps the count
  const auto other = MakeHeadController(config, CtlContext());
  for (int frame = 1; frame <= 3; ++frame) CtlPanDeg(*other, CtlInput(frame, {CtlTrackAt(3, 40.0)}));
  EXPECT_NEAR(CtlPanDeg(*other, CtlInput(20, {CtlTrackAt(3, 40.0)})), 40.0, kCtlNear);
}

// Tracks at 10, 20 and 60 deg: the span's middle is 35 deg (their mean would be 30), also with the
// head turned to 20 deg (the directions are measured from the base, not from the head).
TEST(FollowGroupTest, TargetsTheMiddleOfTheSpanOfTheTracks) {
  FollowGroupConfig config;
  config.confirm_frames = 1;
  for (const double pan_deg : {0.0, 20.0, -30.0}) {
    const auto head = MakeHeadController(config, CtlContext());
    const std::vector<HeadTrack> tracks = {CtlTrackAt(1, 10.0, pan_deg), CtlTrackAt(2, 60.0, pan_deg),
                                           CtlTrackAt(5, 20.0, pan_deg)};
    EXPECT_NEAR(CtlPanDeg(*head, CtlInput(1, tracks, pan_deg)), 35.0, kCtlNear) << "head at " << pan_deg;
  }
  // on both sides of the base's facing: -70 and 30 -> -20 (beyond the 15-degree dead band around 0)
  const auto head = MakeHeadController(config, CtlContext());
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(1, {CtlTrackAt(1, -70.0), CtlTrackAt(2, 30.0)})), -20.0, kCtlNear);
}

TEST(FollowGroupTest, HoldsItsTargetInsideTheDeadBand) {
  FollowGroupConfig config;
  config.confirm_frames = 1;
  config.dead_band_deg = 15.0;
  const auto head = MakeHeadController(config, CtlContext());
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(1, {CtlTrackAt(1, 40.0)})), 40.0, kCtlNear);
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(2, {CtlTrackAt(1, 50.0)})), 40.0, kCtlNear);  // 10 deg: held
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(3, {CtlTrackAt(1, 27.0)})), 40.0, kCtlNear);  // 13 deg: held
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(4, {CtlTrackAt(1, 56.0)})), 56.0, kCtlNear);  // 16 deg: turns
  // beyond the joint range the target stops at the limit
  const auto narrow = MakeHeadController(config, CtlContext(30.0));
  EXPECT_NEAR(CtlPanDeg(*narrow, CtlInput(1, {CtlTrackAt(1, 70.0)})), 30.0, kCtlNear);
}

TEST(FollowGroupTest, HoldsItsLastTargetWhenNothingIsTracked) {
  FollowGroupConfig config;
  config.confirm_frames = 2;
  const auto head = MakeHeadController(config, CtlContext());
  CtlPanDeg(*head, CtlInput(1, {CtlTrackAt(1, -60.0)}));
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(2, {CtlTrackAt(1, -60.0)})), -60.0, kCtlNear);
  for (int frame = 3; frame <= 100; ++frame) {
    EXPECT_NEAR(CtlPanDeg(*head, CtlInput(frame, {})), -60.0, kCtlNear) << "frame " << frame;
  }
  // a box whose centre lies outside the image circle tells no direction: still held
  const HeadTrack corner{1, 0.0, 0.0, 10.0, 10.0, 0.9};
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(101, {corner})), -60.0, kCtlNear);
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(102, {corner})), -60.0, kCtlNear);
}

// ---- follow_person

// Until the VIP's track id is known, follow_person is follow_group with its `until_tracked` config.
TEST(FollowPersonTest, BeforeTheVipIsTrackedItFollowsTheGroup) {
  FollowPersonConfig person;
  person.group.confirm_frames = 3;
  person.group.dead_band_deg = 10.0;
  const auto follow_person = MakeHeadController(person, CtlContext());
  const auto follow_group = MakeHeadController(person.group, CtlContext());
  for (int frame = 1; frame <= 60; ++frame) {
    // two people drifting apart, a third coming and going
    std::vector<HeadTrack> tracks = {CtlTrackAt(1, -20.0 + 0.5 * frame), CtlTrackAt(2, 10.0 + 1.0 * frame)};
    if (frame % 20 < 10) tracks.push_back(CtlTrackAt(4, -70.0));
    const std::optional<HeadTarget> p = follow_person->Step(CtlInput(frame, tracks));
    const std::optional<HeadTarget> g = follow_group->Step(CtlInput(frame, tracks));
    ASSERT_TRUE(p.has_value());
    ASSERT_TRUE(g.has_value());
    EXPECT_EQ(p->pan_rad, g->pan_rad) << "frame " << frame;
    EXPECT_EQ(p->followed_id, 0) << "frame " << frame;
  }
}

TEST(FollowPersonTest, OnceTheVipIsTrackedItFollowsThatIdOnly) {
  FollowPersonConfig person;
  person.dead_band_deg = 5.0;
  person.group.confirm_frames = 1;
  const auto head = MakeHeadController(person, CtlContext());
  // the group (7 at 30, 8 at -70): its middle, -20 deg
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(1, {CtlTrackAt(7, 30.0), CtlTrackAt(8, -70.0)})), -20.0, kCtlNear);
  // the VIP is track 7 from now on: the head goes to it, and track 8 no longer counts
  const std::optional<HeadTarget> vip = head->Step(CtlInput(2, {CtlTrackAt(7, 30.0), CtlTrackAt(8, -70.0)}, 0.0, 7));
  ASSERT_TRUE(vip.has_value());
  EXPECT_NEAR(vip->pan_rad, 30.0 * kCtlDeg, kCtlNear);
  EXPECT_EQ(vip->followed_id, 7);
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(3, {CtlTrackAt(7, 33.0), CtlTrackAt(8, -80.0)}, 0.0, 7)), 30.0, kCtlNear);  // band
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(4, {CtlTrackAt(8, 80.0), CtlTrackAt(7, 40.0)}, 0.0, 7)), 40.0, kCtlNear);
  // the head turned to 40 deg: directions still from the base
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(5, {CtlTrackAt(7, 52.0, 40.0)}, 40.0, 7)), 52.0, kCtlNear);
  // an id swap: the tracker gives 7 to someone else (at -35 deg) and 9 to the VIP: the head follows id 7
  const std::optional<HeadTarget> swapped =
      head->Step(CtlInput(6, {CtlTrackAt(9, 52.0, 40.0), CtlTrackAt(7, -35.0, 40.0)}, 40.0, 7));
  ASSERT_TRUE(swapped.has_value());
  EXPECT_NEAR(swapped->pan_rad, -35.0 * kCtlDeg, kCtlNear);
  EXPECT_EQ(swapped->followed_id, 7);
  // 7 not tracked: the head holds where 7 was last seen, even with others in view
  for (int frame = 7; frame <= 40; ++frame) {
    const std::optional<HeadTarget> held = head->Step(CtlInput(frame, {CtlTrackAt(9, 10.0)}, 0.0, 7));
    ASSERT_TRUE(held.has_value());
    EXPECT_NEAR(held->pan_rad, -35.0 * kCtlDeg, kCtlNear) << "frame " << frame;
    EXPECT_EQ(held->followed_id, 7);
  }
}

// ---- scan

// Frames with nothing tracked and the head at pan_deg; returns the last target (deg).
double CtlScanEmpty(HeadController& head, int& frame, int count, double pan_deg) {
  double target = NAN;
  for (int k = 0; k < count; ++k) target = CtlPanDeg(head, CtlInput(++frame, {}, pan_deg));
  return target;
}

TEST(ScanTest, SweepsBetweenTheEndsAfterLostSecondsWithoutTracks) {
  ScanConfig config;
  config.sweep_deg = 90.0;
  config.lost_s = 1.0;
  const auto head = MakeHeadController(config, CtlContext());
  int frame = 0;
  // up to 0.96 s: nothing tracked yet, but not for lost_s: the target stays ahead
  EXPECT_EQ(CtlScanEmpty(*head, frame, 24, 0.0), 0.0);
  // at 1.0 s the sweep starts, toward the nearer end (+90 from pan 0)
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 1, 0.0), 90.0, kCtlNear);
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 10, 45.0), 90.0, kCtlNear);
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 1, 89.0), 90.0, kCtlNear);  // a degree short
  // the head reaches +90 (within half a degree): on to -90, and back when it gets there
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 1, 89.7), -90.0, kCtlNear);
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 20, 10.0), -90.0, kCtlNear);
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 1, -90.0), 90.0, kCtlNear);
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 5, 0.0), 90.0, kCtlNear);
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 1, 90.2), -90.0, kCtlNear);
}

TEST(ScanTest, StartsAtTheNearerEndAndStaysInTheJointRange) {
  ScanConfig config;
  config.sweep_deg = 90.0;
  config.lost_s = 0.5;
  const auto head = MakeHeadController(config, CtlContext());
  int frame = 0;
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 13, -10.0), -90.0, kCtlNear);
  // the joint range (+-60 deg) cuts the sweep
  const auto narrow = MakeHeadController(config, CtlContext(60.0));
  frame = 0;
  EXPECT_NEAR(CtlScanEmpty(*narrow, frame, 13, 5.0), 60.0, kCtlNear);
  EXPECT_NEAR(CtlScanEmpty(*narrow, frame, 1, 59.8), -60.0, kCtlNear);
}

TEST(ScanTest, HandsOverToTheGroupWhenSomeoneIsTracked) {
  ScanConfig config;
  config.sweep_deg = 90.0;
  config.lost_s = 1.0;
  config.group.confirm_frames = 3;
  const auto head = MakeHeadController(config, CtlContext());
  int frame = 0;
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 30, 0.0), 90.0, kCtlNear);  // sweeping toward +90
  // someone at 20 deg, seen with the head at 40 deg: the sweep goes on until the track is confirmed
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(++frame, {CtlTrackAt(2, 20.0, 40.0)}, 40.0)), 90.0, kCtlNear);
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(++frame, {CtlTrackAt(2, 20.0, 40.0)}, 40.0)), 90.0, kCtlNear);
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(++frame, {CtlTrackAt(2, 20.0, 40.0)}, 40.0)), 20.0, kCtlNear);
  // followed as a group from then on: the head at the end of the sweep does not turn it back
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(++frame, {CtlTrackAt(2, 25.0, 89.9)}, 89.9)), 20.0, kCtlNear);
  EXPECT_NEAR(CtlPanDeg(*head, CtlInput(++frame, {CtlTrackAt(2, 45.0, 20.0)}, 20.0)), 45.0, kCtlNear);
  // lost for less than lost_s: held; for lost_s: sweeping again, from the nearer end
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 24, -30.0), 45.0, kCtlNear);  // 0.96 s
  EXPECT_NEAR(CtlScanEmpty(*head, frame, 2, -30.0), -90.0, kCtlNear);  // 1.04 s
}

// ---- scripted and the registry

TEST(HeadRegistryTest, ScriptedBuildsNoControllerAndIsNotClosedLoop) {
  const HeadControllerSpec spec = MakeHeadControllerSpec("scripted");
  EXPECT_FALSE(spec.config->ClosedLoop());
  EXPECT_EQ(spec.config->Make(CtlContext()), nullptr);
  EXPECT_EQ(MakeHeadController(ScriptedHeadConfig{}, CtlContext()), nullptr);
}

TEST(HeadRegistryTest, EveryRegisteredNameBuildsItsController) {
  const std::vector<std::string> names = HeadControllerNames();
  EXPECT_EQ(names, (std::vector<std::string>{"scripted", "follow_group", "follow_person", "scan", "command"}));
  ASSERT_EQ(RegisteredHeadControllers().size(), names.size());
  for (const HeadControllerEntry& entry : RegisteredHeadControllers()) EXPECT_NE(std::string(entry.summary), "");
  for (const std::string& name : names) {
    HeadControllerSpec spec = MakeHeadControllerSpec(name);
    EXPECT_EQ(spec.name, name);
    if (auto* command = dynamic_cast<HeadControllerConfigOf<CommandControllerConfig>*>(&*spec.config)) {
      command->config.command = "while read line; do echo '{\"pan_deg\": 5, \"tilt_deg\": 0}'; done";
      command->config.timeout_s = 5.0;
    }
    EXPECT_NO_THROW(spec.config->ValidateOrThrow(3)) << name;
    EXPECT_EQ(spec.config->ClosedLoop(), name != "scripted") << name;
    EXPECT_EQ(spec.config->Vip(), name == "follow_person" ? 1 : 0) << name;
    const HeadControllerSpec copy = spec;  // configs are values: a copy builds the same
    const std::unique_ptr<HeadController> head = copy.config->Make(CtlContext());
    if (name == "scripted") {
      EXPECT_EQ(head, nullptr);
      continue;
    }
    ASSERT_NE(head, nullptr) << name;
    EXPECT_TRUE(head->Step(CtlInput(1, {CtlTrackAt(1, 30.0)})).has_value()) << name;
  }
}

TEST(HeadRegistryTest, AnUnknownNameIsRefusedNamingTheKnownOnes) {
  try {
    MakeHeadControllerSpec("follow_nobody");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("'follow_nobody'"));
    for (const std::string& name : HeadControllerNames()) EXPECT_THAT(error.what(), HasSubstr(name));
  }
  EXPECT_THROW(MakeHeadControllerSpec(""), InputError);
  EXPECT_THROW(MakeHeadControllerSpec("Scan"), InputError);
}

TEST(HeadRegistryTest, BadValuesAreNamed) {
  auto message = [](const HeadControllerConfig& config, int group_size) {
    try {
      config.ValidateOrThrow(group_size);
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  FollowGroupConfig group;
  group.confirm_frames = 0;
  EXPECT_THAT(message(*HeadConfigOf(group), 3), HasSubstr("head.confirm_frames"));
  FollowPersonConfig person;
  person.vip = 4;
  EXPECT_THAT(message(*HeadConfigOf(person), 3), HasSubstr("head.vip must be a person of the group (1..3), got 4"));
  ScanConfig scan;
  scan.sweep_deg = 0.0;
  EXPECT_THAT(message(*HeadConfigOf(scan), 3), HasSubstr("head.sweep_deg"));
  EXPECT_THAT(message(*HeadConfigOf(CommandControllerConfig{}), 3), HasSubstr("head.command"));
}

}  // namespace
}  // namespace tgrsim::head_control
