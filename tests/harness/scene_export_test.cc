// The exported scene compiled by MuJoCo from a file of its own, its keys loaded and compared with a
// world stepped here frame by frame, and with the sequence generator's frames.
#include "harness/scene_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "harness/generate.h"
#include "sim/mujoco_model.h"
#include "sim/world.h"

namespace tgrsim::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::ContainsRegex;
using ::testing::MatchesRegex;

using Model = sim::ModelPtr;
using Data = sim::DataPtr;

// A group of five, a stranger in their clothes walking through, a member leaving the view: 12 s.
Scenario StrangerScenario() {
  Scenario scenario = ReadScenarioFile(fs::path(TGRSIM_SOURCE_DIR) / "scenarios" / "stranger_in_group_clothes.yaml");
  scenario.duration_s = 12.0;
  return scenario;
}

// Writes the text into a folder of its own and compiles it there with MuJoCo's file loader.
Model CompileFromFile(const std::string& mjcf, const std::string& test_name) {
  const fs::path dir = fs::temp_directory_path() / ("tgrsim_scene_export_" + test_name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "tour.xml";
  std::ofstream(file, std::ios::binary) << mjcf;
  char error[1000] = "";
  Model model(mj_loadXML(file.c_str(), nullptr, error, sizeof(error)));
  EXPECT_NE(model, nullptr) << error;
  fs::remove_all(dir);
  return model;
}

// A fresh state of the world's model with the world's joints and mocap poses, after mj_forward.
Data ForwardCopy(sim::World& world) {
  const mjModel& m = world.model();
  const mjData& state = world.data();
  Data data(mj_makeData(&m));
  mju_copy(data->qpos, state.qpos, m.nq);
  mju_copy(data->mocap_pos, state.mocap_pos, 3 * m.nmocap);
  mju_copy(data->mocap_quat, state.mocap_quat, 4 * m.nmocap);
  mj_forward(&m, data.get());
  return data;
}

// The numbers of a key read back exactly (shortest round-trip text), but MuJoCo's compiler
// normalises each key's mquat and mj_kinematics normalises the mocap quaternions again: the
// people's orientations, and so their limbs, may differ from the world's in the last bits.
constexpr double kPoseTolerance = 1e-12;

// Expects every body (and the fisheye camera) of the exported model, loaded at a key, where the
// world puts the body of the same name; returns the largest difference.
double ExpectSamePoses(const mjModel& exported, const mjData& loaded, const mjModel& world_model, const mjData& world_data,
                       const std::string& key) {
  EXPECT_EQ(exported.nbody, world_model.nbody);
  double worst = 0.0;
  const auto expect_near = [&](double a, double b, const std::string& what) {
    EXPECT_NEAR(a, b, kPoseTolerance) << key << " " << what;
    worst = std::max(worst, std::fabs(a - b));
  };
  for (int b = 0; b < exported.nbody; ++b) {
    const char* name = mj_id2name(&exported, mjOBJ_BODY, b);
    const int w = mj_name2id(&world_model, mjOBJ_BODY, name);
    EXPECT_GE(w, 0) << name;
    if (w < 0) continue;
    for (int i = 0; i < 3; ++i) expect_near(loaded.xpos[3 * b + i], world_data.xpos[3 * w + i], std::string(name) + " xpos");
    for (int i = 0; i < 4; ++i) expect_near(loaded.xquat[4 * b + i], world_data.xquat[4 * w + i], std::string(name) + " xquat");
  }
  const int camera = mj_name2id(&exported, mjOBJ_CAMERA, sim::kRobotCamera);
  const int world_camera = mj_name2id(&world_model, mjOBJ_CAMERA, sim::kRobotCamera);
  EXPECT_GE(camera, 0);
  if (camera < 0 || world_camera < 0) return worst;
  for (int i = 0; i < 3; ++i) expect_near(loaded.cam_xpos[3 * camera + i], world_data.cam_xpos[3 * world_camera + i], "camera");
  return worst;
}

TEST(SceneExportTest, KeysLoadToTheWorldsPosesAtTheirFrames) {
  const Scenario scenario = StrangerScenario();
  SceneExportConfig config;
  config.keyframes_every_s = 2.0;
  const SceneExport scene = ExportScene(scenario, config);

  // 12 s at 25 Hz: frames at 0, 0.04, ..., 11.96; keys at 0, 2, ..., 10 (floor(11.96 / 2) + 1)
  EXPECT_EQ(scene.frames, 300);
  EXPECT_NEAR(scene.last_frame_s, 11.96, 1e-9);
  ASSERT_EQ(scene.keys, 6);
  const Model model = CompileFromFile(scene.mjcf, "poses");
  ASSERT_NE(model, nullptr);
  ASSERT_EQ(model->nkey, 6);
  EXPECT_EQ(scene.nq, model->nq);
  EXPECT_EQ(scene.nmocap, 7);  // the robot, five people, one stranger
  EXPECT_EQ(model->nmocap, 7);
  // the bodies the brief names are all there: the robot's base and head, each person's root and limbs
  for (const char* body : {"robot", "robot/neck", "robot/head", "person1", "person5", "person101", "person2/forearm_left",
                           "person2/shin_right", "person101/thigh_left"}) {
    EXPECT_GE(mj_name2id(model.get(), mjOBJ_BODY, body), 0) << body;
  }

  // the world stepped here one frame at a time; frame n + 1 is n steps from the start
  sim::World world(SequenceWorldConfig(scenario));
  SequenceGenerator generator(scenario, /*colour=*/false);
  Data loaded(mj_makeData(model.get()));
  const int pan = model->jnt_qposadr[mj_name2id(model.get(), mjOBJ_JOINT, sim::kRobotPanJoint)];
  const int tilt = model->jnt_qposadr[mj_name2id(model.get(), mjOBJ_JOINT, sim::kRobotTiltJoint)];
  const int robot = model->body_mocapid[mj_name2id(model.get(), mjOBJ_BODY, sim::kRobotBaseBody)];
  const int stranger = model->body_mocapid[mj_name2id(model.get(), mjOBJ_BODY, "person101")];
  std::vector<double> stranger_y;
  double worst = 0.0;
  int key = 0;
  for (int frame = 0; frame < 300 && key < model->nkey; ++frame) {
    if (frame > 0) world.StepFrame();
    ASSERT_TRUE(generator.Next(/*measure=*/false));
    ASSERT_EQ(generator.frame().time_s, world.tour().time_s);
    if (frame != 50 * key) continue;  // 2 s = 50 frames
    const std::string name = mj_id2name(model.get(), mjOBJ_KEY, key);
    EXPECT_EQ(model->key_time[key], world.tour().time_s) << name;
    EXPECT_EQ(name, KeyName(world.tour().time_s, sim::PhaseLabel(world.tour(), scenario.world.hall)));
    mj_resetDataKeyframe(model.get(), loaded.get(), key);
    mj_forward(model.get(), loaded.get());
    const Data reference = ForwardCopy(world);
    worst = std::max(worst, ExpectSamePoses(*model, *loaded, world.model(), *reference, name));
    // and what the generator's frame records: the head, the base
    EXPECT_EQ(loaded->qpos[pan], generator.frame().pan_rad) << name;
    EXPECT_EQ(loaded->qpos[tilt], generator.frame().tilt_rad) << name;
    EXPECT_EQ(loaded->mocap_pos[3 * robot], generator.frame().base_p_W.x()) << name;
    EXPECT_EQ(loaded->mocap_pos[3 * robot + 1], generator.frame().base_p_W.y()) << name;
    stranger_y.push_back(loaded->mocap_pos[3 * stranger + 1]);
    ++key;
  }
  EXPECT_EQ(key, 6);
  std::printf("largest pose difference over the keys: %.3g\n", worst);
  // the scripted walk (from 7 s, 0.9 m/s toward -y): the stranger stands until 6 s and walks from 8 to
  // 10 s
  ASSERT_EQ(stranger_y.size(), 6u);
  EXPECT_NEAR(stranger_y[3], stranger_y[0], 0.1);
  EXPECT_LT(stranger_y[5], stranger_y[4] - 1.0);
}

TEST(SceneExportTest, KeyCountAndTimesForAPeriodOffTheFrames) {
  Scenario scenario;  // the default tour: greeting for 7 s, then off to the first exhibit
  scenario.duration_s = 20.0;
  SceneExportConfig config;
  config.keyframes_every_s = 0.3;  // 7.5 frames at 25 Hz
  const SceneExport scene = ExportScene(scenario, config);
  EXPECT_EQ(scene.frames, 500);
  ASSERT_EQ(scene.keys, static_cast<int>(std::floor(19.96 / 0.3)) + 1);  // 67
  const Model model = CompileFromFile(scene.mjcf, "period");
  ASSERT_NE(model, nullptr);
  ASSERT_EQ(model->nkey, scene.keys);
  std::set<std::string> phases;
  for (int k = 0; k < model->nkey; ++k) {
    // the first frame at or after k * 0.3 s: frames are 0.04 s apart
    const double due_s = 0.3 * k;
    const double frame_s = std::round(std::ceil(due_s * 25.0 - 1e-6)) / 25.0;
    EXPECT_NEAR(model->key_time[k], frame_s, 1e-9) << k;
    const std::string name = mj_id2name(model.get(), mjOBJ_KEY, k);
    EXPECT_THAT(name, MatchesRegex("t[0-9]+\\.[0-9]+ (greeting|transit_E1|dwell_E1)")) << k;
    phases.insert(name.substr(name.find(' ') + 1));
  }
  EXPECT_TRUE(phases.count("greeting") == 1 && phases.size() >= 2) << "one phase only";
  EXPECT_EQ(scene.first_key_s, 0.0);
}

TEST(SceneExportTest, KeyNamesGiveTimeToTheMillisecond) {
  EXPECT_EQ(KeyName(12.0, "greeting"), "t12.0 greeting");
  EXPECT_EQ(KeyName(40.04, "dwell_E1"), "t40.04 dwell_E1");
  EXPECT_EQ(KeyName(11.959999999999999, "transit_E2"), "t11.96 transit_E2");
  EXPECT_EQ(KeyName(1.0 / 120.0, "greeting"), "t0.008 greeting");
  EXPECT_EQ(KeyName(0.0, "greeting"), "t0.0 greeting");
}

TEST(SceneExportTest, BadPeriodsAndTooManyKeysAreRefused) {
  const Scenario scenario = StrangerScenario();
  SceneExportConfig config;
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    config.keyframes_every_s = bad;
    try {
      ExportScene(scenario, config);
      FAIL() << bad;
    } catch (const InputError& error) {
      EXPECT_THAT(error.what(), ContainsRegex("a keyframe every (0|-1|nan) s: the period must be positive")) << bad;
    }
  }
  config.keyframes_every_s = 0.01;
  try {
    ExportScene(scenario, config);
    FAIL() << "0.01 s";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), ContainsRegex("a keyframe every 0\\.01 s is more often than the frames \\(one every 0\\.04 s"));
  }
  config.keyframes_every_s = 1.0;
  config.max_keys = 5;
  try {
    ExportScene(scenario, config);
    FAIL() << "max_keys";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), ContainsRegex("a keyframe every 1 s makes more than 5 keys \\(the tour reached 5\\.0 s\\)"));
  }
}

}  // namespace
}  // namespace tgrsim::harness
