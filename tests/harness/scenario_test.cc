#include "harness/scenario.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::harness {
namespace {

// Returns the message ParseScenarioYaml throws for text, or "" when it parses.
std::string ScenarioErrorOf(const std::string& text) {
  try {
    ParseScenarioYaml(text, "bad.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(ScenarioTest, EmptyMapGivesTheDefaults) {
  const Scenario s = ParseScenarioYaml("{}", "empty.yaml");
  const Scenario defaults;
  EXPECT_EQ(FormatScenarioYaml(s), FormatScenarioYaml(defaults));
  EXPECT_EQ(s.world.group_size, 5);
  EXPECT_EQ(s.camera.width_px, 1024);
  EXPECT_EQ(s.world.hall.exhibits.size(), 4u);
}

TEST(ScenarioTest, ReadsNestedValuesListsAndChoices) {
  const Scenario s = ParseScenarioYaml(R"(
name: small
seed: 99
duration_s: 12.5
group: {seed: 4, size: 6, same_cloth: true, outfit: red_gray}
camera: {width_px: 640, height_px: 480, fov_deg: 170}
output: {image_format: png, min_visibility: 0.25}
hall:
  exhibits:
    - {name: A, position: [5, 12]}
    - {name: B, position: [15, 12]}
    - {name: C, position: [16, 3]}
    - {name: D, position: [7, 2.5], stand_size_m: [0.5, 0.5, 1.0]}
  pillars: [{position: [10, 8], radius_m: 0.4}]
  cases: []
tour: {dwell_s: 20}
crowd: {walk_speed_mps: 1.1, mass_kg: 70}
)",
                                       "small.yaml");
  EXPECT_EQ(s.name, "small");
  EXPECT_EQ(s.world.seed, 99u);
  EXPECT_DOUBLE_EQ(s.duration_s, 12.5);
  EXPECT_EQ(s.world.group_seed, 4u);
  EXPECT_EQ(s.world.group_size, 6);
  EXPECT_TRUE(s.world.same_cloth);
  EXPECT_EQ(s.world.shared_outfit, 5);  // red_gray is TGRDB's sixth shared outfit
  EXPECT_EQ(s.camera.width_px, 640);
  // focal length and centre of the default fisheye for that size: circle of the shorter side
  EXPECT_DOUBLE_EQ(s.camera.cx_px, 319.5);
  EXPECT_DOUBLE_EQ(s.camera.cy_px, 239.5);
  EXPECT_NEAR(s.camera.fx_px, 240.0 / (85.0 * 3.14159265358979323846 / 180.0), 1e-9);
  EXPECT_EQ(s.output.image_format, ImageFormat::kPng);
  ASSERT_EQ(s.world.hall.exhibits.size(), 4u);
  EXPECT_EQ(s.world.hall.exhibits[3].name, "D");
  EXPECT_DOUBLE_EQ(s.world.hall.exhibits[3].stand_size_m.z(), 1.0);
  ASSERT_EQ(s.world.hall.pillars.size(), 1u);
  EXPECT_DOUBLE_EQ(s.world.hall.pillars[0].radius_m, 0.4);
  EXPECT_TRUE(s.world.hall.cases.empty());
  EXPECT_DOUBLE_EQ(s.world.tour.dwell_s, 20.0);
  EXPECT_DOUBLE_EQ(s.world.visitors.walk_speed_mps, 1.1);
  EXPECT_DOUBLE_EQ(s.world.crowd.mass_kg, 70.0);
}

TEST(ScenarioTest, FormattedScenarioReadsBackToTheSameScenario) {
  Scenario s;
  s.name = "round_trip";
  s.world.seed = 123456789012345ull;
  s.world.tour.dwell_s = std::nextafter(22.0, 23.0);  // the text must carry every bit
  s.world.hall.pillars[1].radius_m = 1.0 / 3.0;
  s.world.same_cloth = true;
  s.world.shared_outfit = 7;
  s.camera = camera_model::DefaultFisheye(800, 600, 190);
  s.output.image_format = ImageFormat::kPng;
  const std::string text = FormatScenarioYaml(s);
  const Scenario back = ParseScenarioYaml(text, "round_trip.yaml");
  EXPECT_EQ(FormatScenarioYaml(back), text);
  EXPECT_EQ(back.world.tour.dwell_s, std::nextafter(22.0, 23.0));
  EXPECT_EQ(back.world.hall.pillars[1].radius_m, 1.0 / 3.0);
  EXPECT_EQ(back.world.seed, 123456789012345ull);
  EXPECT_EQ(back.camera.fx_px, s.camera.fx_px);
}

TEST(ScenarioTest, BadFilesNameFileLineAndKey) {
  EXPECT_EQ(ScenarioErrorOf("name: x\ntour:\n  dwel_s: 3\n"), "bad.yaml:3: unknown key 'tour.dwel_s'");
  EXPECT_EQ(ScenarioErrorOf("seed: 1\ntour:\n  dwell_s: long\n"), "bad.yaml:3: tour.dwell_s must be a number, got 'long'");
  EXPECT_EQ(ScenarioErrorOf("group:\n  size: 9\n"), "bad.yaml:2: group.size must be 5 or 6, got 9");
  EXPECT_EQ(ScenarioErrorOf("group:\n  size: 5.5\n"), "bad.yaml:2: group.size must be a whole number, got '5.5'");
  EXPECT_EQ(ScenarioErrorOf("duration_s: -4\n"), "bad.yaml:1: duration_s must be >= 0 (0: the whole tour), got -4");
  EXPECT_EQ(ScenarioErrorOf("group:\n  outfit: pink\n"),
            "bad.yaml:2: group.outfit must be one of black_black, blue_black, color_black, color_gray, suit_black, "
            "red_gray, white_black, gray_gray, got 'pink'");
  EXPECT_EQ(ScenarioErrorOf("seed: 1\nseed: 2\n"), "bad.yaml:2: key 'seed' is given twice");
  EXPECT_EQ(ScenarioErrorOf("seed: -1\n"), "bad.yaml:1: seed must be a whole number >= 0, got '-1'");
  EXPECT_EQ(ScenarioErrorOf("group: 5\n"), "bad.yaml:1: group must be a map of keys");
  EXPECT_EQ(ScenarioErrorOf("- 1\n- 2\n"), "bad.yaml:1: expected a YAML map (a scenario)");
  EXPECT_EQ(ScenarioErrorOf("tour: {dwell_s: [1, 2]}\n"), "bad.yaml:1: tour.dwell_s must be a number");
  EXPECT_EQ(ScenarioErrorOf("output:\n  min_visibility: 1.5\n"), "bad.yaml:2: output.min_visibility must lie in [0, 1], got 1.5");
  EXPECT_EQ(ScenarioErrorOf("tour:\n  dwell_s: .nan\n"), "bad.yaml:2: tour.dwell_s must be finite, got '.nan'");
  EXPECT_EQ(ScenarioErrorOf("camera:\n  fov_deg: 300\n"),
            "bad.yaml:2: camera.fov_deg must be at most 270 for the renderer, got 300");
  EXPECT_EQ(ScenarioErrorOf("robot:\n  base_radius_m: 0\n"), "bad.yaml:2: robot.base_radius_m must be positive, got 0");
  EXPECT_EQ(ScenarioErrorOf("crowd:\n  friction: -1\n"), "bad.yaml:2: crowd.friction must be positive, got -1");
  EXPECT_EQ(ScenarioErrorOf("a: [1,\n"), "bad.yaml:2: YAML syntax: end of sequence flow not found");
}

TEST(ScenarioTest, AnExhibitInsideAWallIsNamedAtItsLine) {
  const std::string text = R"(hall:
  exhibits:
    - {name: E1, position: [6, 12.5]}
    - {name: E2, position: [15, 12.5]}
    - {name: E3, position: [19.9, 3]}
    - {name: E4, position: [7, 2.5]}
)";
  EXPECT_EQ(ScenarioErrorOf(text), "bad.yaml:5: exhibit E3 at (19.9, 3) is inside a wall or outside the 20 x 15 m hall");
  EXPECT_EQ(ScenarioErrorOf("hall:\n  exhibits: [{position: [6, 12]}]\n"),
            "bad.yaml:2: hall.exhibits must list 4 exhibits, got 1");
}

// A scenario with a script: a stranger and one action of each of the kinds that take most keys.
constexpr const char* kScenarioScriptText = R"(name: scripted
pass:
  - "event hide3: ids_kept"
  - "event back2: same_id_within 1.5"
  - "event stranger_walk: no_group_id"
script:
  strangers:
    - {start: [12, 3], outfit: group}
  actions:
    - {do: hide_behind, person: 3, start_s: 4, place: pillar 1, for_s: 3, facing: away, event: hide3}
    - {do: leave_view, person: 2, after_phase: dwell_E1, offset_s: 2, for_s: 5, side: right, reenter_side: left, event: back2}
    - do: walk_to
      person: 101
      after_person: 1
      view: leaves
      offset_s: 1
      point: [12, 6]
      speed_mps: 0.8
      event: stranger_walk
    - {do: swap, person: 4, with: 5, start_s: 10, place: case 2}
    - {do: cross, person: 1, with: 4, start_s: 20, distance_m: 2, side: right}
    - {do: head_sweep, start_s: 30, amplitude_deg: 60, rate_dps: 45}
)";

// Whether two actions are the same (every field but the line they were read from).
void ExpectSameScenarioAction(const sim::ScriptedAction& a, const sim::ScriptedAction& b, size_t k) {
  SCOPED_TRACE("action " + std::to_string(k));
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.person, b.person);
  EXPECT_EQ(a.start_s, b.start_s);
  EXPECT_EQ(a.after_phase, b.after_phase);
  EXPECT_EQ(a.after_person, b.after_person);
  EXPECT_EQ(a.view, b.view);
  EXPECT_EQ(a.offset_s, b.offset_s);
  EXPECT_EQ(a.place, b.place);
  EXPECT_EQ(a.HasPoint(), b.HasPoint());
  if (a.HasPoint() && b.HasPoint()) {
    EXPECT_EQ(a.point_W, b.point_W);
  }
  EXPECT_EQ(a.for_s, b.for_s);
  EXPECT_EQ(a.facing, b.facing);
  EXPECT_EQ(a.with, b.with);
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.speed_mps, b.speed_mps);
  EXPECT_EQ(a.side, b.side);
  EXPECT_EQ(a.reenter_side, b.reenter_side);
  EXPECT_EQ(a.amplitude_deg, b.amplitude_deg);
  EXPECT_EQ(a.rate_dps, b.rate_dps);
  EXPECT_EQ(a.event, b.event);
}

TEST(ScenarioTest, ReadsTheScriptAndWritesItBack) {
  const Scenario s = ParseScenarioYaml(kScenarioScriptText, "scripted.yaml");
  const sim::ScriptConfig& script = s.world.script;
  ASSERT_EQ(script.strangers.size(), 1u);
  EXPECT_EQ(script.strangers[0].start_W, Eigen::Vector2d(12.0, 3.0));
  EXPECT_EQ(script.strangers[0].outfit, "group");
  ASSERT_EQ(script.actions.size(), 6u);
  const sim::ScriptedAction& hide = script.actions[0];
  EXPECT_EQ(hide.kind, sim::ActionKind::kHideBehind);
  EXPECT_EQ(hide.person, 3);
  EXPECT_EQ(hide.start_s, 4.0);
  EXPECT_EQ(hide.place, "pillar 1");
  EXPECT_EQ(hide.for_s, 3.0);
  EXPECT_EQ(hide.facing, sim::Facing::kAway);
  EXPECT_EQ(hide.event, "hide3");
  EXPECT_EQ(hide.line, 10);
  const sim::ScriptedAction& away = script.actions[1];
  EXPECT_EQ(away.kind, sim::ActionKind::kLeaveView);
  EXPECT_LT(away.start_s, 0.0);  // not given: the phase starts it
  EXPECT_EQ(away.after_phase, "dwell_E1");
  EXPECT_EQ(away.offset_s, 2.0);
  EXPECT_EQ(away.side, sim::Side::kRight);
  EXPECT_EQ(away.reenter_side, sim::Side::kLeft);
  EXPECT_EQ(away.line, 11);
  const sim::ScriptedAction& walk = script.actions[2];
  EXPECT_EQ(walk.kind, sim::ActionKind::kWalkTo);
  EXPECT_EQ(walk.person, 101);
  EXPECT_EQ(walk.after_person, 1);
  EXPECT_EQ(walk.view, sim::ViewChange::kLeaves);
  ASSERT_TRUE(walk.HasPoint());
  EXPECT_EQ(walk.point_W, Eigen::Vector2d(12.0, 6.0));
  EXPECT_EQ(walk.speed_mps, 0.8);
  EXPECT_EQ(walk.line, 12);
  EXPECT_EQ(script.actions[3].with, 5);
  EXPECT_EQ(script.actions[3].place, "case 2");
  EXPECT_FALSE(script.actions[3].HasPoint());
  EXPECT_EQ(script.actions[4].distance_m, 2.0);
  const sim::ScriptedAction& sweep = script.actions[5];
  EXPECT_EQ(sweep.kind, sim::ActionKind::kHeadSweep);
  EXPECT_EQ(sweep.person, 0);
  EXPECT_EQ(sweep.amplitude_deg, 60.0);
  EXPECT_EQ(sweep.rate_dps, 45.0);
  EXPECT_EQ(sweep.line, 22);
  ASSERT_EQ(s.pass.size(), 3u);
  EXPECT_EQ(s.pass[1].event, "back2");
  EXPECT_EQ(s.pass[1].threshold, 1.5);
  EXPECT_EQ(s.pass[2].check, Criterion::EventCheck::kNoGroupId);

  const std::string text = FormatScenarioYaml(s);
  const Scenario back = ParseScenarioYaml(text, "scripted_back.yaml");
  EXPECT_EQ(FormatScenarioYaml(back), text);
  ASSERT_EQ(back.world.script.strangers.size(), 1u);
  EXPECT_EQ(back.world.script.strangers[0].start_W, script.strangers[0].start_W);
  EXPECT_EQ(back.world.script.strangers[0].outfit, "group");
  ASSERT_EQ(back.world.script.actions.size(), script.actions.size());
  for (size_t k = 0; k < script.actions.size(); ++k) ExpectSameScenarioAction(back.world.script.actions[k], script.actions[k], k);
  ASSERT_EQ(back.pass.size(), 3u);
  for (size_t k = 0; k < s.pass.size(); ++k) EXPECT_EQ(back.pass[k].Text(), s.pass[k].Text());
}

// The message for a scenario whose script is `script` (the lines after "script:\n", which is line 1)
// and whose pass list is `pass` (after it).
std::string ScenarioScriptErrorOf(const std::string& script, const std::string& pass = "") {
  return ScenarioErrorOf("script:\n" + script + pass);
}

TEST(ScenarioTest, BadScriptsNameFileLineAndValue) {
  using ::testing::HasSubstr;
  using ::testing::StartsWith;
  // an unknown person (the group has 5)
  const std::string person9 = ScenarioScriptErrorOf(
      "  actions:\n"
      "    - do: hold\n"
      "      start_s: 1\n"
      "      person: 9\n"
      "      for_s: 2\n");
  EXPECT_THAT(person9, StartsWith("bad.yaml:5: "));
  EXPECT_THAT(person9, HasSubstr("unknown person 9 (the group is 1..5, no strangers)"));
  // an unknown stranger (there is one: 101)
  const std::string stranger = ScenarioScriptErrorOf(
      "  strangers:\n"
      "    - {start: [12, 3]}\n"
      "  actions:\n"
      "    - do: hold\n"
      "      start_s: 1\n"
      "      for_s: 2\n"
      "      person: 102\n");
  EXPECT_THAT(stranger, StartsWith("bad.yaml:8: "));
  EXPECT_THAT(stranger, HasSubstr("unknown person 102 (the group is 1..5, strangers 101..101)"));
  // a place the hall does not have (3 pillars)
  const std::string pillar7 = ScenarioScriptErrorOf(
      "  actions:\n"
      "    - do: hide_behind\n"
      "      person: 2\n"
      "      start_s: 1\n"
      "      for_s: 2\n"
      "      place: pillar 7\n");
  EXPECT_THAT(pillar7, StartsWith("bad.yaml:7: "));
  EXPECT_THAT(pillar7, HasSubstr("no place 'pillar 7'"));
  // a walk target inside pillar 2 (at (11, 5), radius 0.3)
  const std::string inside = ScenarioScriptErrorOf(
      "  actions:\n"
      "    - do: walk_to\n"
      "      person: 2\n"
      "      start_s: 1\n"
      "      point: [11.2, 5]\n");
  EXPECT_THAT(inside, StartsWith("bad.yaml:6: "));
  EXPECT_THAT(inside, HasSubstr("(11.2, 5) lies inside pillar 2"));
  // a walk target outside the 20 x 15 m hall
  const std::string outside = ScenarioScriptErrorOf(
      "  actions:\n"
      "    - do: walk_to\n"
      "      person: 2\n"
      "      start_s: 1\n"
      "      point: [25, 5]\n");
  EXPECT_THAT(outside, StartsWith("bad.yaml:6: "));
  EXPECT_THAT(outside, HasSubstr("(25, 5) lies outside the hall"));
  // two actions of person 2 at once: the second starts at 7 s, the first runs from 5 s for 4 s
  const std::string overlap = ScenarioScriptErrorOf(
      "  actions:\n"
      "    - do: hold\n"
      "      person: 2\n"
      "      start_s: 5\n"
      "      for_s: 4\n"
      "    - do: walk_to\n"
      "      person: 2\n"
      "      place: exhibit E2\n"
      "      start_s: 7\n");
  EXPECT_THAT(overlap, StartsWith("bad.yaml:10: "));
  EXPECT_THAT(overlap, HasSubstr("starts at 7 s while script action hold (line 3) of person 2 (from 5 s, for 4 s) still runs"));
  // an event name used twice
  const std::string twice = ScenarioScriptErrorOf(
      "  actions:\n"
      "    - {do: hold, person: 1, start_s: 1, for_s: 2, event: e1}\n"
      "    - do: hold\n"
      "      person: 2\n"
      "      start_s: 1\n"
      "      for_s: 2\n"
      "      event: e1\n");
  EXPECT_THAT(twice, StartsWith("bad.yaml:8: "));
  EXPECT_THAT(twice, HasSubstr("event name 'e1' is used twice"));
  // an unknown `do:`
  const std::string dance = ScenarioScriptErrorOf(
      "  actions:\n"
      "    - person: 1\n"
      "      do: dance\n");
  EXPECT_THAT(dance, StartsWith("bad.yaml:4: "));
  EXPECT_THAT(dance, HasSubstr("script.actions[0].do must be one of walk_to, hold, hide_behind"));
  EXPECT_THAT(dance, HasSubstr("got 'dance'"));
  // two starts given at once
  const std::string starts = ScenarioScriptErrorOf(
      "  actions:\n"
      "    - do: hold\n"
      "      person: 1\n"
      "      for_s: 2\n"
      "      start_s: 3\n"
      "      after_phase: greeting\n");
  EXPECT_THAT(starts, StartsWith("bad.yaml:6: "));
  EXPECT_THAT(starts, HasSubstr("give exactly one start: start_s, after_phase or after_person (got 2)"));
}

TEST(ScenarioTest, BadEventCriteriaNameTheirLineInThePassList) {
  using ::testing::HasSubstr;
  using ::testing::StartsWith;
  const std::string script =
      "  actions:\n"
      "    - {do: hold, person: 3, start_s: 1, for_s: 2, event: stand3}\n";
  // a criterion naming an unknown event
  const std::string nope = ScenarioScriptErrorOf(script,
                                                 "pass:\n"
                                                 "  - \"TGR_HOTA >= 0.5\"\n"
                                                 "  - \"event nope: ids_kept\"\n");
  EXPECT_THAT(nope, StartsWith("bad.yaml:6: "));
  EXPECT_THAT(nope, HasSubstr("names an unknown event 'nope' (events: stand3)"));
  // no_group_id on an event of a group member
  const std::string member = ScenarioScriptErrorOf(script,
                                                   "pass:\n"
                                                   "  - \"event stand3: no_group_id\"\n");
  EXPECT_THAT(member, StartsWith("bad.yaml:5: "));
  EXPECT_THAT(member, HasSubstr("no_group_id judges a stranger, but event 'stand3' moves person 3"));
  // a robot event judged by anything but ids_kept
  const std::string robot = ScenarioScriptErrorOf(
      "  actions:\n"
      "    - {do: head_sweep, start_s: 1, event: sweep}\n",
      "pass:\n"
      "  - \"event sweep: same_id_within 1\"\n");
  EXPECT_THAT(robot, StartsWith("bad.yaml:5: "));
  EXPECT_THAT(robot, HasSubstr("a robot event ('sweep') is judged by ids_kept only"));
}

// A value the file does not give (no start at all; a hide without for_s) has no line of its own:
// the message should still point at the action, not at the `script:` key.
TEST(ScenarioTest, AScriptActionMissingAValueIsNamedAtTheActionsLine) {
  using ::testing::StartsWith;
  EXPECT_THAT(ScenarioScriptErrorOf("  actions:\n"
                                    "    - do: hold\n"
                                    "      person: 1\n"
                                    "      for_s: 2\n"),
              StartsWith("bad.yaml:3: "));
  EXPECT_THAT(ScenarioScriptErrorOf("  actions:\n"
                                    "    - do: hide_behind\n"
                                    "      person: 1\n"
                                    "      start_s: 1\n"
                                    "      place: pillar 1\n"),
              StartsWith("bad.yaml:3: "));
}

TEST(ScenarioTest, ReadsTheHeadSectionAndWritesItOnlyWhenGiven) {
  // no head section: the tour's own head, nothing written (scenario.yaml as before)
  const Scenario plain = ParseScenarioYaml("name: a\n", "a.yaml");
  EXPECT_FALSE(plain.head.given);
  EXPECT_FALSE(plain.head.ClosedLoop());
  EXPECT_EQ(FormatScenarioYaml(plain).find("head:"), std::string::npos);
  // a VIP controller with its keys, read back the same
  const Scenario vip = ParseScenarioYaml(
      "group: {size: 6}\n"
      "head: {controller: follow_person, vip: 6, dead_band_deg: 8, accel_dps2: 90}\n",
      "vip.yaml");
  EXPECT_TRUE(vip.head.given);
  EXPECT_TRUE(vip.head.ClosedLoop());
  EXPECT_EQ(vip.head.controller.name, "follow_person");
  EXPECT_EQ(vip.head.Vip(), 6);
  EXPECT_DOUBLE_EQ(vip.head.accel_dps2, 90.0);
  const std::string text = FormatScenarioYaml(vip);
  const Scenario back = ParseScenarioYaml(text, "back.yaml");
  EXPECT_EQ(back.head.controller.name, "follow_person");
  EXPECT_EQ(back.head.Vip(), 6);
  EXPECT_EQ(FormatScenarioYaml(back), text);
  // `controller: scripted` is given: the head figures are reported
  EXPECT_TRUE(ParseScenarioYaml("head: {controller: scripted}\n", "s.yaml").head.given);
}

TEST(ScenarioTest, BadHeadSectionsNameFileLineAndValue) {
  using ::testing::HasSubstr;
  using ::testing::StartsWith;
  const std::string unknown = ScenarioErrorOf("name: a\nhead:\n  controller: wobble\n");
  EXPECT_THAT(unknown, StartsWith("bad.yaml:3: "));
  EXPECT_THAT(unknown, HasSubstr("must be one of scripted, follow_group, follow_person, scan, command"));
  EXPECT_THAT(unknown, HasSubstr("'wobble'"));
  // a VIP who is not in the group (of 5)
  const std::string stranger = ScenarioErrorOf("name: a\nhead:\n  controller: follow_person\n  vip: 7\n");
  EXPECT_THAT(stranger, StartsWith("bad.yaml:4: "));
  EXPECT_THAT(stranger, HasSubstr("head.vip must be a person of the group (1..5), got 7"));
  // a key of another controller
  const std::string other = ScenarioErrorOf("head:\n  controller: follow_group\n  vip: 2\n");
  EXPECT_THAT(other, StartsWith("bad.yaml:3: "));
  EXPECT_THAT(other, HasSubstr("vip"));
  // a command controller without its command, and a bad acceleration
  EXPECT_THAT(ScenarioErrorOf("head: {controller: command}\n"),
              HasSubstr("head.command must name the controller's command line"));
  EXPECT_THAT(ScenarioErrorOf("head: {controller: follow_group, accel_dps2: 0}\n"),
              HasSubstr("head.accel_dps2 must lie in (0, 100000], got 0"));
  // head figures need a head section, VIP figures a VIP
  const std::string figure = ScenarioErrorOf("pass:\n  - \"GROUP_IN_VIEW >= 0.5\"\n");
  EXPECT_THAT(figure, StartsWith("bad.yaml:2: "));
  EXPECT_THAT(figure, HasSubstr("is a head figure: it needs a head section"));
  EXPECT_THAT(ScenarioErrorOf("head: {controller: follow_group}\npass:\n  - \"VIP_ID_KEPT >= 0.9\"\n"),
              HasSubstr("needs a VIP (head.controller follow_group follows no person; follow_person does)"));
}

TEST(ScenarioTest, MissingFileIsNamed) {
  try {
    ReadScenarioFile("/nonexistent/tour.yaml");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "/nonexistent/tour.yaml: no such file");
  }
}

}  // namespace
}  // namespace tgrsim::harness
