#include "sim/keyframes.h"

#include <cmath>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "sim/mujoco_model.h"

namespace tgrsim::sim {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A mocap body and a hinge on a fixed arm: nq 1, nmocap 1.
constexpr const char* kArm = R"(<mujoco model="arm">
<worldbody>
  <body name="base" mocap="true"><geom type="sphere" size="0.1"/></body>
  <body name="arm" pos="0 0 1">
    <joint name="elbow" type="hinge" axis="0 0 1"/>
    <body name="hand" pos="0.5 0 0"><geom type="sphere" size="0.05"/></body>
  </body>
</worldbody>
</mujoco>
)";

TEST(KeyframesTest, MujocoReadsBackTheSameDoubles) {
  // values with no short decimal form: only a round-trip spelling reads back exactly
  const double third = 1.0 / 3.0;
  const double angle = std::numbers::pi / 7.0;
  Keyframe key;
  key.name = "t0.1 dwell_E1";
  key.time_s = 0.1 + 0.2;
  key.qpos = {angle};
  key.mpos = {third, -2.0 / 7.0, 1e-17};
  // a unit quaternion about +z (MuJoCo normalises mquat; this one stays as it is, within rounding)
  key.mquat = {std::cos(0.5 * angle), 0.0, 0.0, std::sin(0.5 * angle)};
  Keyframe second = key;
  second.name = "t1.0 greeting";
  second.qpos = {-angle};
  const Keyframe keys[] = {key, second};
  const ModelPtr model = LoadModelFromXml(AppendKeyframes(kArm, keys), "arm.xml");
  ASSERT_EQ(model->nkey, 2);
  EXPECT_STREQ(mj_id2name(model.get(), mjOBJ_KEY, 0), "t0.1 dwell_E1");
  EXPECT_STREQ(mj_id2name(model.get(), mjOBJ_KEY, 1), "t1.0 greeting");
  EXPECT_EQ(model->key_time[0], 0.1 + 0.2);
  EXPECT_EQ(model->key_qpos[0], angle);
  EXPECT_EQ(model->key_qpos[1], -angle);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(model->key_mpos[k], key.mpos[static_cast<size_t>(k)]) << k;
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(model->key_mquat[k], key.mquat[static_cast<size_t>(k)], 1e-15) << k;

  // loading the second key poses the hand by the hinge angle (independent: the arm's geometry)
  DataPtr data = MakeData(*model);
  mj_resetDataKeyframe(model.get(), data.get(), 1);
  mj_forward(model.get(), data.get());
  const int hand = mj_name2id(model.get(), mjOBJ_BODY, "hand");
  EXPECT_NEAR(data->xpos[3 * hand], 0.5 * std::cos(-angle), 1e-15);
  EXPECT_NEAR(data->xpos[3 * hand + 1], 0.5 * std::sin(-angle), 1e-15);
  EXPECT_EQ(data->time, 0.1 + 0.2);
  const int base = mj_name2id(model.get(), mjOBJ_BODY, "base");
  EXPECT_EQ(data->xpos[3 * base], third);
}

TEST(KeyframesTest, KeyframeOfCopiesTheState) {
  const ModelPtr model = LoadModelFromXml(kArm, "arm.xml");
  DataPtr data = MakeData(*model);
  data->qpos[0] = 0.25;
  data->mocap_pos[1] = 3.5;
  const Keyframe key = KeyframeOf(*model, *data, "k", 2.0);
  EXPECT_EQ(key.name, "k");
  EXPECT_EQ(key.time_s, 2.0);
  EXPECT_THAT(key.qpos, ElementsAre(0.25));
  EXPECT_THAT(key.mpos, ElementsAre(0.0, 3.5, 0.0));
  EXPECT_THAT(key.mquat, ElementsAre(1.0, 0.0, 0.0, 0.0));
}

TEST(KeyframesTest, NamesAreEscaped) {
  Keyframe key;
  key.name = "t2.0 dwell_<\"A&B\">'";
  const Keyframe keys[] = {key};
  const std::string xml = AppendKeyframes(kArm, keys);
  EXPECT_THAT(xml, HasSubstr("name=\"t2.0 dwell_&lt;&quot;A&amp;B&quot;&gt;&apos;\""));
  const ModelPtr model = LoadModelFromXml(xml, "arm.xml");
  EXPECT_STREQ(mj_id2name(model.get(), mjOBJ_KEY, 0), key.name.c_str());
  // no qpos, mpos or mquat given: MuJoCo keeps the model's defaults
  EXPECT_EQ(model->key_qpos[0], 0.0);
  EXPECT_EQ(model->key_mquat[0], 1.0);
}

TEST(KeyframesTest, TextWithoutClosingTagIsRefused) { EXPECT_THROW(AppendKeyframes("<mujoco><worldbody/>", {}), InputError); }

TEST(KeyframesTest, FileReferencesFindsAssetsAndIncludes) {
  EXPECT_THAT(FileReferences(kArm), ElementsAre());
  const char* with_files = R"(<?xml version="1.0"?>
<mujoco>
  <!-- <mesh file="commented.stl"/> -->
  <include file='parts/robot.xml'/>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" width="8" height="8"/>
    <texture name="cube" type="cube" fileright="r.png" fileleft = "l.png"/>
    <mesh name="m" file="meshes/a > b.stl" scale="1 1 1"/>
    <hfield name="h" file="terrain.png" size="1 1 1 1"/>
  </asset>
  <worldbody><geom type="plane" size="1 1 1" material="profile"/></worldbody>
</mujoco>)";
  EXPECT_THAT(FileReferences(with_files), ElementsAre("parts/robot.xml", "r.png", "l.png", "meshes/a > b.stl", "terrain.png"));
}

TEST(KeyframesTest, CompiledKeyCountCompilesTheText) {
  Keyframe key;
  key.name = "a";
  Keyframe other = key;
  other.name = "b";
  const Keyframe keys[] = {key, other};
  EXPECT_EQ(CompiledKeyCount(AppendKeyframes(kArm, keys), "arm.xml"), 2);
  // a qpos of the wrong size: MuJoCo's own message
  key.qpos = {1.0, 2.0};
  const Keyframe bad[] = {key};
  try {
    CompiledKeyCount(AppendKeyframes(kArm, bad), "arm.xml");
    FAIL() << "no exception";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("arm.xml"));
    EXPECT_THAT(error.what(), HasSubstr("invalid qpos size"));
  }
}

}  // namespace
}  // namespace tgrsim::sim
