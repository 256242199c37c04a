#include "harness/scenario.h"

#include <cmath>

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
  EXPECT_EQ(ScenarioErrorOf("camera:\n  fov_deg: 300\n"), "bad.yaml:2: camera.fov_deg must be at most 270 for the renderer, got 300");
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
  EXPECT_EQ(ScenarioErrorOf("hall:\n  exhibits: [{position: [6, 12]}]\n"), "bad.yaml:2: hall.exhibits must list 4 exhibits, got 1");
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
