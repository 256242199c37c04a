#include "sim/ground_truth.h"

#include <cmath>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "camera_model/camera_intrinsics.h"
#include "common/input_error.h"
#include "sim/fisheye_renderer.h"
#include "sim/frames.h"
#include "sim/mujoco_model.h"
#include "sim/person.h"

namespace tgrsim::sim {
namespace {

// A small constructed world: a floor, optionally a pillar 2.5 m in front of the camera, and one
// person walking across 4 m in front of it (along world y), seen by a forward-looking fisheye 1.2 m
// above the floor.
struct PillarWorld {
  ModelPtr model;
  DataPtr data;
  int mocap{-1};
};

PillarWorld MakePillarWorld(bool with_pillar) {
  PersonLook look;
  look.height_m = 1.75;
  std::string xml =
      "<mujoco><visual><map znear='0.01' zfar='60'/></visual><worldbody>"
      "<light pos='0 0 4' dir='0 0 -1' directional='true'/>"
      "<geom name='floor' type='plane' size='20 20 0.1' rgba='0.5 0.5 0.5 1'/>";
  if (with_pillar) xml += "<geom name='pillar' type='cylinder' pos='2.5 0 1.5' size='0.3 1.5' rgba='0.8 0.8 0.7 1'/>";
  xml += PersonBodyXml(1, look, SharedOutfits()[0]);
  xml += "</worldbody></mujoco>";
  PillarWorld world{LoadModelFromXml(xml, "pillar.xml"), nullptr, -1};
  world.data = MakeData(*world.model);
  world.mocap = world.model->body_mocapid[mj_name2id(world.model.get(), mjOBJ_BODY, "person1")];
  return world;
}

void PlacePerson(PillarWorld& world, double y_m) {
  world.data->mocap_pos[3 * world.mocap + 0] = 4.0;
  world.data->mocap_pos[3 * world.mocap + 1] = y_m;
  // facing the camera
  world.data->mocap_quat[4 * world.mocap + 0] = 0.0;
  world.data->mocap_quat[4 * world.mocap + 3] = 1.0;
  mj_forward(world.model.get(), world.data.get());
}

Eigen::Isometry3d CameraPose() {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = ForwardLookingOpticalRotation();
  X_WC.translation() = Eigen::Vector3d(0.0, 0.0, 1.2);
  return X_WC;
}

struct Sample {
  double y_m{0.0};
  PersonTruth truth;
  int pixels_without_pillar{0};
};

class PillarWalkTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const camera_model::CameraIntrinsics intrinsics = camera_model::DefaultFisheye(1024, 1024);
    const camera_model::CameraModel camera(intrinsics);
    RendererConfig renderer_config;
    renderer_config.face_size_px = 512;
    PillarWorld with = MakePillarWorld(true);
    PillarWorld without = MakePillarWorld(false);
    FisheyeRenderer render_with(*with.model, intrinsics, renderer_config);
    FisheyeRenderer render_without(*without.model, intrinsics, renderer_config);
    const GroundTruthExtractor extractor(*with.model, camera, {});
    const GroundTruthExtractor reference(*without.model, camera, {});
    samples_ = new std::vector<Sample>();
    for (double y = -2.0; y <= 2.0 + 1e-9; y += 0.1) {
      PlacePerson(with, y);
      PlacePerson(without, y);
      const FisheyeImages a = render_with.Render(*with.data, CameraPose(), {false, true, true});
      const FisheyeImages b = render_without.Render(*without.data, CameraPose(), {false, true, true});
      Sample sample;
      sample.y_m = y;
      sample.truth = extractor.Extract(*with.data, CameraPose(), a.geom_id, a.range_m).at(0);
      sample.pixels_without_pillar = reference.Extract(*without.data, CameraPose(), b.geom_id, b.range_m).at(0).wb_pixels;
      samples_->push_back(sample);
    }
  }
  static void TearDownTestSuite() {
    delete samples_;
    samples_ = nullptr;
  }
  static std::vector<Sample>* samples_;
};

std::vector<Sample>* PillarWalkTest::samples_ = nullptr;

void CheckVisibilityGoesFromOneToZeroAndBack(const std::vector<Sample>& samples_in) {
  const std::vector<Sample>& samples = samples_in;
  EXPECT_GT(samples.front().truth.visibility, 0.97);
  EXPECT_GT(samples.back().truth.visibility, 0.97);
  const Sample& middle = samples[samples.size() / 2];
  EXPECT_NEAR(middle.y_m, 0.0, 1e-9);
  EXPECT_TRUE(middle.truth.in_view);
  EXPECT_LT(middle.truth.visibility, 0.03);
  // with a 0.5 consider threshold the flag is set at both ends, cleared behind the pillar
  int flips = 0;
  for (size_t i = 1; i < samples.size(); ++i) {
    flips += (samples[i].truth.visibility >= 0.5) != (samples[i - 1].truth.visibility >= 0.5) ? 1 : 0;
  }
  EXPECT_EQ(flips, 2);
}

void CheckVisibilityAgreesWithRendersWithoutThePillar(const std::vector<Sample>& samples_in) {
  // independent figure: visible pixels with the pillar / visible pixels when it is removed
  double worst = 0.0;
  for (const Sample& sample : samples_in) {
    ASSERT_GT(sample.pixels_without_pillar, 500);
    const double reference = static_cast<double>(sample.truth.wb_pixels) / sample.pixels_without_pillar;
    worst = std::max(worst, std::abs(sample.truth.visibility - reference));
  }
  ::testing::Test::RecordProperty("worst_visibility_error", std::to_string(worst));
  EXPECT_LT(worst, 0.025);  // measured 0.020 at 1024 px, stride 2
}

void CheckTightBoxShrinksAmodalBoxDoesNot(const std::vector<Sample>& samples_in) {
  const std::vector<Sample>& samples = samples_in;
  const double amodal_width = samples.front().truth.wb_amodal.Width();
  bool some_partial = false;
  for (const Sample& sample : samples) {
    const PersonTruth& t = sample.truth;
    EXPECT_NEAR(t.wb_amodal.Width(), amodal_width, 0.25 * amodal_width) << "y = " << sample.y_m;
    EXPECT_TRUE(t.wb_amodal.Contains(t.wb_tight)) << "y = " << sample.y_m;
    if (t.visibility > 0.2 && t.visibility < 0.6) {
      some_partial = true;
      EXPECT_LT(t.wb_tight.Width(), 0.8 * t.wb_amodal.Width()) << "y = " << sample.y_m;
    }
  }
  EXPECT_TRUE(some_partial);
}

void CheckAmodalBoxOfAnUnoccludedPersonMatchesItsPixels(const std::vector<Sample>& samples_in) {
  // geometry projected through the camera model against the rasterised instance image
  for (const Sample& sample : samples_in) {
    const PersonTruth& t = sample.truth;
    if (t.visibility < 0.999) continue;
    EXPECT_NEAR(t.wb_amodal.left_px, t.wb_tight.left_px, 1.5) << "y = " << sample.y_m;
    EXPECT_NEAR(t.wb_amodal.right_px, t.wb_tight.right_px, 1.5) << "y = " << sample.y_m;
    EXPECT_NEAR(t.wb_amodal.top_px, t.wb_tight.top_px, 1.5) << "y = " << sample.y_m;
    EXPECT_NEAR(t.wb_amodal.bottom_px, t.wb_tight.bottom_px, 1.5) << "y = " << sample.y_m;
  }
}

void CheckHeadShoulderBoxHoldsTheHeadAtTheTopOfTheBody(const std::vector<Sample>& samples_in) {
  const camera_model::CameraModel camera(camera_model::DefaultFisheye(1024, 1024));
  for (const Sample& sample : samples_in) {
    const PersonTruth& t = sample.truth;
    const camera_model::Projection head = camera.Project(CameraPose().inverse() * t.head_W);
    ASSERT_TRUE(head.valid);
    EXPECT_TRUE(t.hs_amodal.Contains(Eigen::Vector2d(head.uv_px.x() + 0.5, head.uv_px.y() + 0.5)));
    EXPECT_TRUE(t.wb_amodal.Contains(t.hs_amodal, 1e-9));
    EXPECT_NEAR(t.hs_amodal.top_px, t.wb_amodal.top_px, 1.0);
    EXPECT_LT(t.hs_amodal.Height(), 0.4 * t.wb_amodal.Height());
  }
}

// One test, one pass over the world: each gtest case runs in its own process under ctest.
TEST_F(PillarWalkTest, PersonWalkingBehindAPillar) {
  {
    SCOPED_TRACE("VisibilityGoesFromOneToZeroAndBack");
    CheckVisibilityGoesFromOneToZeroAndBack(*samples_);
  }
  {
    SCOPED_TRACE("VisibilityAgreesWithRendersWithoutThePillar");
    CheckVisibilityAgreesWithRendersWithoutThePillar(*samples_);
  }
  {
    SCOPED_TRACE("TightBoxShrinksAmodalBoxDoesNot");
    CheckTightBoxShrinksAmodalBoxDoesNot(*samples_);
  }
  {
    SCOPED_TRACE("AmodalBoxOfAnUnoccludedPersonMatchesItsPixels");
    CheckAmodalBoxOfAnUnoccludedPersonMatchesItsPixels(*samples_);
  }
  {
    SCOPED_TRACE("HeadShoulderBoxHoldsTheHeadAtTheTopOfTheBody");
    CheckHeadShoulderBoxHoldsTheHeadAtTheTopOfTheBody(*samples_);
  }
}

TEST(GroundTruthConfigTest, NamesBadValues) {
  GroundTruthConfig config;
  config.visibility_stride_px = 0;
  try {
    config.ValidateOrThrow();
    FAIL();
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "ground_truth.visibility_stride_px must lie in 1..16, got 0");
  }
}

}  // namespace
}  // namespace tgrsim::sim
