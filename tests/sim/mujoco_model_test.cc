#include "sim/mujoco_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

using ::testing::HasSubstr;

TEST(MujocoModelTest, CompileErrorsNameTheModel) {
  try {
    LoadModelFromXml("<mujoco><worldbody><geom type='sphere' size='-1'/></worldbody></mujoco>", "bad_scene.xml");
    FAIL() << "no exception";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("bad_scene.xml: MuJoCo cannot compile the model"));
  }
  EXPECT_THROW(LoadModelFromFile("/nonexistent/scene.xml"), InputError);
}

TEST(MujocoModelTest, LoadsAndRunsForward) {
  const ModelPtr model = LoadModelFromXml(
      "<mujoco><worldbody><body name='b' pos='1 2 3'><geom type='sphere' size='0.1'/></body></worldbody></mujoco>",
      "one_ball.xml");
  const DataPtr data = MakeData(*model);
  const int body = mj_name2id(model.get(), mjOBJ_BODY, "b");
  EXPECT_DOUBLE_EQ(data->xpos[3 * body + 2], 3.0);  // mj_forward ran: poses are valid
}

}  // namespace
}  // namespace tgrsim::sim
