#include "search/space.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/script.h"

namespace tgrsim::search {
namespace space_test {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kBase = TGRSIM_SOURCE_DIR "/scenarios/lookalikes_crossing.yaml";

// A space file in the test's temporary folder, named after the test (one file per test).
fs::path WriteSpaceFile(const std::string& text) {
  const std::string test = testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path path = fs::path(testing::TempDir()) / ("search_space_test_" + test + ".yaml");
  std::ofstream(path) << text;
  return path;
}

// The message ReadSearchSpace throws for a space file of `text`, or "" when it reads.
struct Refusal {
  std::string file;
  std::string message;
};
Refusal RefusalOf(const std::string& text) {
  const fs::path path = WriteSpaceFile(text);
  try {
    ReadSearchSpace(path);
  } catch (const InputError& error) {
    return {path.string(), error.what()};
  }
  return {path.string(), ""};
}

// A space whose line 4 is the parameter under test (line 3 a good one).
std::string SpaceWithParameter(const std::string& parameter) {
  return "base: " + kBase +
         "\n"                                                                 // 1
         "parameters:\n"                                                      // 2
         "  - {key: \"script.actions[0].speed_mps\", uniform: [0.3, 1.0]}\n"  // 3
         "  - " +
         parameter +
         "\n"                                                               // 4
         "objective:\n"                                                     // 5
         "  - {criterion: \"event cross_p5_p3: ids_kept\", scale: 2.0}\n";  // 6
}

// A space whose line 6 is the objective term under test (line 5 a good one).
std::string SpaceWithObjective(const std::string& term) {
  return "base: " + kBase +
         "\n"                                                                  // 1
         "parameters:\n"                                                       // 2
         "  - {key: \"script.actions[0].distance_m\", uniform: [0.8, 2.4]}\n"  // 3
         "objective:\n"                                                        // 4
         "  - {criterion: \"event cross_p5_p3: ids_kept\", scale: 2.0}\n"      // 5
         "  - " +
         term + "\n";  // 6
}

TEST(SpaceTest, AnUnknownKeyPathIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithParameter("{key: \"script.actions[0].distance_km\", uniform: [1, 2]}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("unknown key path 'script.actions[0].distance_km'"));
}

TEST(SpaceTest, AnIndexPastTheBasesListIsAnUnknownKeyPath) {
  // the base has one action: [1] does not exist
  const Refusal r = RefusalOf(SpaceWithParameter("{key: \"script.actions[1].distance_m\", uniform: [1, 2]}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("script.actions[1].distance_m"));
}

// A key path into a list the base scenario leaves at its default (the hall's exhibits: in the
// scenario spelled out, not in the base's YAML) is refused at the parameter's line.
TEST(SpaceTest, AKeyPathIntoAListLeftAtItsDefaultIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithParameter("{key: \"hall.exhibits[1].position[0]\", uniform: [14, 16]}"));
  EXPECT_THAT(r.message, HasSubstr("hall.exhibits[1]"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
}

TEST(SpaceTest, AnEmptyUniformRangeIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithParameter("{key: \"script.actions[0].distance_m\", uniform: [1.2, 1.2]}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("[1.2, 1.2]"));
}

TEST(SpaceTest, ARangeWhoseLowIsAboveItsHighIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithParameter("{key: \"script.actions[0].distance_m\", uniform: [2.4, 0.9]}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("[2.4, 0.9]"));
  EXPECT_THAT(r.message, HasSubstr("empty"));
}

TEST(SpaceTest, AnIntegerRangeOfOneValueIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithParameter("{key: seed, integer: [7, 7]}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("[7, 7]"));
}

TEST(SpaceTest, AnIntegerRangeOfFractionsIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithParameter("{key: seed, integer: [1, 2.5]}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("2.5"));
}

TEST(SpaceTest, AChoiceThatIsNotAValueOfItsKeyIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithParameter("{key: \"script.actions[0].side\", choice: [left, up]}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("the value up is not valid"));
}

TEST(SpaceTest, ARangeExtremeThatMakesTheScenarioInvalidIsRefusedAtItsLine) {
  // a cross's distance_m must lie in [0.8, 10]
  const Refusal r = RefusalOf(SpaceWithParameter("{key: \"script.actions[0].distance_m\", uniform: [0.5, 2.4]}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("the value 0.5 is not valid"));
  EXPECT_THAT(r.message, HasSubstr("[0.8, 10]"));
}

TEST(SpaceTest, AHighExtremeThatMakesTheScenarioInvalidIsRefusedToo) {
  const Refusal r = RefusalOf(SpaceWithParameter("{key: \"script.actions[0].distance_m\", uniform: [2, 12]}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("the value 12 is not valid"));
}

TEST(SpaceTest, AParameterGivenTwiceIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithParameter("{key: \"script.actions[0].speed_mps\", uniform: [0.4, 0.9]}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("given twice"));
}

TEST(SpaceTest, AnObjectiveNamingAnUnknownFigureIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithObjective("{criterion: \"FOO >= 1\"}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":6: "));
  EXPECT_THAT(r.message, HasSubstr("unknown metric 'FOO'"));
}

TEST(SpaceTest, AnObjectiveNamingAnUnknownEventIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithObjective("{criterion: \"event nope: ids_kept\", scale: 1}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":6: "));
  EXPECT_THAT(r.message, HasSubstr("nope"));
}

TEST(SpaceTest, AZeroScaleIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithObjective("{criterion: \"HOTA >= 0.5\", scale: 0}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":6: "));
  EXPECT_THAT(r.message, HasSubstr("scale must be > 0, got 0"));
}

TEST(SpaceTest, ANegativeScaleIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithObjective("{criterion: \"HOTA >= 0.5\", scale: -0.25}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":6: "));
  EXPECT_THAT(r.message, HasSubstr("got -0.25"));
}

TEST(SpaceTest, AnUnknownTopLevelKeyIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithObjective("{criterion: \"HOTA >= 0.5\"}") + "budget: 40\n");  // line 7
  EXPECT_THAT(r.message, StartsWith(r.file + ":7: "));
  EXPECT_THAT(r.message, HasSubstr("unknown key 'budget'"));
}

TEST(SpaceTest, AnUnknownParameterKeyIsRefusedAtItsLine) {
  const Refusal r = RefusalOf(SpaceWithParameter("{key: seed, integer: [1, 3], step: 1}"));
  EXPECT_THAT(r.message, StartsWith(r.file + ":4: "));
  EXPECT_THAT(r.message, HasSubstr("unknown key 'step'"));
}

// A good space: line numbers as below, `set` merged into the base.
std::string GoodSpace() {
  return "name: good\n"
         "base: " +
         kBase +
         "\n"
         "set:\n"
         "  camera: {width_px: 320, height_px: 320}\n"
         "  group: {size: 6}\n"
         "parameters:\n"
         "  - {key: \"script.actions[0].distance_m\", uniform: [0.8, 2.4]}\n"
         "  - {key: seed, integer: [1, 3]}\n"
         "  - {key: \"script.actions[0].side\", choice: [left, right]}\n"
         "objective:\n"
         "  - {criterion: \"event cross_p5_p3: ids_kept\", scale: 2.0}\n"
         "  - {criterion: \"HOTA >= 0.5\", scale: 0.1}\n";
}

TEST(SpaceTest, AGoodSpaceIsReadWithItsParametersAndObjective) {
  const SearchSpace space = ReadSearchSpace(WriteSpaceFile(GoodSpace()));
  EXPECT_EQ(space.name, "good");
  EXPECT_EQ(space.base_file, fs::path(kBase));
  ASSERT_EQ(space.parameters.size(), 3u);
  EXPECT_EQ(space.parameters[0].key, "script.actions[0].distance_m");
  EXPECT_EQ(space.parameters[0].kind, Parameter::Kind::kUniform);
  EXPECT_DOUBLE_EQ(space.parameters[0].low, 0.8);
  EXPECT_DOUBLE_EQ(space.parameters[0].high, 2.4);
  EXPECT_EQ(space.parameters[0].line, 7);
  EXPECT_EQ(space.parameters[1].kind, Parameter::Kind::kInteger);
  EXPECT_EQ(space.parameters[2].kind, Parameter::Kind::kChoice);
  EXPECT_EQ(space.parameters[2].choice_texts, (std::vector<std::string>{"left", "right"}));
  ASSERT_EQ(space.objective.size(), 2u);
  EXPECT_EQ(space.objective[0].criterion.event, "cross_p5_p3");
  EXPECT_DOUBLE_EQ(space.objective[0].scale, 2.0);
  EXPECT_EQ(space.objective[1].criterion.metric, "HOTA");
  EXPECT_DOUBLE_EQ(space.objective[1].scale, 0.1);
  EXPECT_EQ(space.objective[1].line, 12);
  EXPECT_FALSE(space.fingerprint.empty());
}

TEST(SpaceTest, TheNameDefaultsToTheFilesStem) {
  const fs::path path = WriteSpaceFile(SpaceWithObjective("{criterion: \"HOTA >= 0.5\"}"));
  EXPECT_EQ(ReadSearchSpace(path).name, path.stem().string());
}

TEST(SpaceTest, SetIsMergedIntoTheBaseKeyByKey) {
  const SearchSpace space = ReadSearchSpace(WriteSpaceFile(GoodSpace()));
  // from set
  EXPECT_EQ(space.base_scenario.camera.width_px, 320);
  EXPECT_EQ(space.base_scenario.camera.height_px, 320);
  EXPECT_EQ(space.base_scenario.world.group_size, 6);
  // the base's other keys of the same sections are kept: group {seed: 9, same_cloth: true}
  EXPECT_EQ(space.base_scenario.world.group_seed, 9u);
  EXPECT_TRUE(space.base_scenario.world.same_cloth);
  EXPECT_EQ(space.base_scenario.world.seed, 22u);
  ASSERT_EQ(space.base_scenario.world.script.actions.size(), 1u);
  EXPECT_DOUBLE_EQ(space.base_scenario.world.script.actions[0].distance_m, 1.2);
  // the base's pass list is not the runs' (the objective is)
  EXPECT_TRUE(space.base_scenario.pass.empty());
}

TEST(SpaceTest, ScenarioAtTheLowCornerTakesEveryLowValue) {
  const SearchSpace space = ReadSearchSpace(WriteSpaceFile(GoodSpace()));
  const harness::Scenario s = space.ScenarioAt({0.0, 0.0, 0.0});
  ASSERT_EQ(s.world.script.actions.size(), 1u);
  EXPECT_DOUBLE_EQ(s.world.script.actions[0].distance_m, 0.8);
  EXPECT_EQ(s.world.seed, 1u);
  EXPECT_EQ(s.world.script.actions[0].side, sim::Side::kLeft);
  // the rest is the base with set
  EXPECT_EQ(s.camera.width_px, 320);
  EXPECT_DOUBLE_EQ(s.world.script.actions[0].speed_mps, 0.35);
}

TEST(SpaceTest, ScenarioJustBelowTheHighCornerTakesEveryHighValue) {
  const SearchSpace space = ReadSearchSpace(WriteSpaceFile(GoodSpace()));
  const double top = std::nextafter(1.0, 0.0);
  const harness::Scenario s = space.ScenarioAt({top, top, top});
  EXPECT_DOUBLE_EQ(s.world.script.actions[0].distance_m, 2.4);
  EXPECT_EQ(s.world.seed, 3u);
  EXPECT_EQ(s.world.script.actions[0].side, sim::Side::kRight);
}

TEST(SpaceTest, AUniformParameterMapsTheUnitIntervalLinearly) {
  const SearchSpace space = ReadSearchSpace(WriteSpaceFile(GoodSpace()));
  // 0.8 + u * 1.6
  EXPECT_NEAR(space.ScenarioAt({0.5, 0.0, 0.0}).world.script.actions[0].distance_m, 1.6, 1e-9);
  EXPECT_NEAR(space.ScenarioAt({0.25, 0.0, 0.0}).world.script.actions[0].distance_m, 1.2, 1e-9);
  EXPECT_EQ(space.parameters[0].TextAt(0.25), "1.2");
}

TEST(SpaceTest, AnIntegerParameterMapsThirdsOfTheUnitIntervalToItsValues) {
  const SearchSpace space = ReadSearchSpace(WriteSpaceFile(GoodSpace()));
  const Parameter& seed = space.parameters[1];
  // [1, 3]: [0, 1/3) -> 1, [1/3, 2/3) -> 2, [2/3, 1) -> 3
  EXPECT_EQ(seed.TextAt(0.0), "1");
  EXPECT_EQ(seed.TextAt(0.33), "1");
  EXPECT_EQ(seed.TextAt(0.34), "2");
  EXPECT_EQ(seed.TextAt(0.66), "2");
  EXPECT_EQ(seed.TextAt(0.67), "3");
  EXPECT_EQ(seed.TextAt(0.999), "3");
  EXPECT_EQ(space.ScenarioAt({0.0, 0.5, 0.0}).world.seed, 2u);
  EXPECT_EQ(space.ScenarioAt({0.0, 0.9, 0.0}).world.seed, 3u);
  EXPECT_EQ(seed.Bins(10), 3);
  EXPECT_EQ(seed.BinOf(0.5, 10), 1);
}

TEST(SpaceTest, AChoiceParameterMapsHalvesToItsValues) {
  const SearchSpace space = ReadSearchSpace(WriteSpaceFile(GoodSpace()));
  EXPECT_EQ(space.ScenarioAt({0.0, 0.0, 0.25}).world.script.actions[0].side, sim::Side::kLeft);
  EXPECT_EQ(space.ScenarioAt({0.0, 0.0, 0.49}).world.script.actions[0].side, sim::Side::kLeft);
  EXPECT_EQ(space.ScenarioAt({0.0, 0.0, 0.5}).world.script.actions[0].side, sim::Side::kRight);
  EXPECT_EQ(space.parameters[2].TextAt(0.75), "right");
  EXPECT_EQ(space.parameters[2].Bins(10), 2);
}

TEST(SpaceTest, TheScenariosPassListIsTheObjective) {
  const SearchSpace space = ReadSearchSpace(WriteSpaceFile(GoodSpace()));
  const harness::Scenario s = space.ScenarioAt({0.5, 0.5, 0.5});
  ASSERT_EQ(s.pass.size(), 2u);
  EXPECT_EQ(s.pass[0].Text(), "event cross_p5_p3: ids_kept");
  EXPECT_EQ(s.pass[1].Text(), "HOTA >= 0.5");
}

TEST(SpaceTest, ScenarioAtLeavesTheBaseUnchanged) {
  const SearchSpace space = ReadSearchSpace(WriteSpaceFile(GoodSpace()));
  space.ScenarioAt({0.0, 0.0, 0.9});
  EXPECT_EQ(FindKeyPath(space.base, "script.actions[0].distance_m").as<double>(), 1.2);
  EXPECT_EQ(FindKeyPath(space.base, "script.actions[0].side").as<std::string>(), "left");
  EXPECT_FALSE(FindKeyPath(space.base, "pass").IsDefined());
}

// A hand-built tree: {a: {b: 1}, list: [{x: 1}, {x: 2}], s: text}.
YAML::Node HandTree() { return YAML::Load("{a: {b: 1}, list: [{x: 1}, {x: 2}], s: text}"); }

TEST(KeyPathTest, FindKeyPathWalksMapsAndListIndices) {
  const YAML::Node tree = HandTree();
  EXPECT_EQ(FindKeyPath(tree, "a.b").as<int>(), 1);
  EXPECT_EQ(FindKeyPath(tree, "list[0].x").as<int>(), 1);
  EXPECT_EQ(FindKeyPath(tree, "list[1].x").as<int>(), 2);
  EXPECT_TRUE(FindKeyPath(tree, "list[1]").IsMap());
  EXPECT_EQ(FindKeyPath(tree, "s").as<std::string>(), "text");
}

TEST(KeyPathTest, FindKeyPathOfAMissingKeyIsUndefined) {
  const YAML::Node tree = HandTree();
  EXPECT_FALSE(FindKeyPath(tree, "a.c").IsDefined());
  EXPECT_FALSE(FindKeyPath(tree, "list[2].x").IsDefined());
  EXPECT_FALSE(FindKeyPath(tree, "a[0]").IsDefined());
  EXPECT_FALSE(FindKeyPath(tree, "nothing.below").IsDefined());
  // looking does not add keys
  EXPECT_EQ(tree.size(), 3u);
  EXPECT_EQ(tree["a"].size(), 1u);
}

TEST(KeyPathTest, SetKeyPathSetsANestedMapValue) {
  YAML::Node tree = HandTree();
  SetKeyPath(tree, "a.b", YAML::Node(5));
  EXPECT_EQ(tree["a"]["b"].as<int>(), 5);
  EXPECT_EQ(tree["a"].size(), 1u);
}

TEST(KeyPathTest, SetKeyPathSetsAValueInsideAListElementAndOnlyThere) {
  YAML::Node tree = HandTree();
  SetKeyPath(tree, "list[1].x", YAML::Node(7));
  EXPECT_EQ(tree["list"][1]["x"].as<int>(), 7);
  EXPECT_EQ(tree["list"][0]["x"].as<int>(), 1);
  EXPECT_EQ(tree["list"].size(), 2u);
}

TEST(KeyPathTest, SetKeyPathReplacesAWholeListElement) {
  YAML::Node tree = HandTree();
  SetKeyPath(tree, "list[0]", YAML::Node(3));
  EXPECT_EQ(tree["list"][0].as<int>(), 3);
  EXPECT_EQ(tree["list"][1]["x"].as<int>(), 2);
}

TEST(KeyPathTest, SetKeyPathCreatesMissingMaps) {
  YAML::Node tree = HandTree();
  SetKeyPath(tree, "new.deep.key", YAML::Node("v"));
  ASSERT_TRUE(tree["new"].IsMap());
  ASSERT_TRUE(tree["new"]["deep"].IsMap());
  EXPECT_EQ(tree["new"]["deep"]["key"].as<std::string>(), "v");
  SetKeyPath(tree, "a.c", YAML::Node(2));  // a new key beside an existing one
  EXPECT_EQ(tree["a"]["b"].as<int>(), 1);
  EXPECT_EQ(tree["a"]["c"].as<int>(), 2);
}

TEST(KeyPathTest, SetKeyPathOfAMissingListIndexThrowsNamingTheKey) {
  YAML::Node tree = HandTree();
  try {
    SetKeyPath(tree, "list[5].x", YAML::Node(1));
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("list[5].x"));
  }
  EXPECT_EQ(tree["list"].size(), 2u);
}

TEST(KeyPathTest, SetKeyPathThroughAScalarThrowsNamingTheKey) {
  YAML::Node tree = HandTree();
  try {
    SetKeyPath(tree, "s.inner", YAML::Node(1));
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("s.inner"));
  }
  EXPECT_EQ(tree["s"].as<std::string>(), "text");
}

TEST(KeyPathTest, AMalformedKeyPathThrows) {
  YAML::Node tree = HandTree();
  EXPECT_THROW(SetKeyPath(tree, "", YAML::Node(1)), InputError);
  EXPECT_THROW(SetKeyPath(tree, "list[x].x", YAML::Node(1)), InputError);
  EXPECT_THROW(SetKeyPath(tree, "a.", YAML::Node(1)), InputError);
  EXPECT_THROW(SetKeyPath(tree, "[0]", YAML::Node(1)), InputError);
  EXPECT_THROW(FindKeyPath(tree, "a..b"), InputError);
}

}  // namespace space_test
}  // namespace tgrsim::search
