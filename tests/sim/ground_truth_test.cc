#include "sim/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "camera_model/camera_intrinsics.h"
#include "camera_model/camera_model.h"
#include "common/input_error.h"
#include "sim/fisheye_renderer.h"
#include "sim/frames.h"
#include "sim/mujoco_model.h"
#include "sim/person.h"
#include "sim/world.h"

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
  // hidden behind the pillar, not cut off: the whole silhouette stays in the field of view
  for (const Sample& s : samples) EXPECT_GT(s.truth.in_field, 0.97) << "at y " << s.y_m;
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

// A person walking on a circle of 3 m around the camera, from 50 to 110 degrees off its optical
// axis and facing it, out of the 180-degree field of view (512 px equidistant fisheye). The body is
// symmetric about the border plane when its centre line stands at 90 degrees, so half of it is
// inside the field of view there.
struct BorderSample {
  double angle_deg{0.0};
  PersonTruth truth;
  double reference_visibility{-1.0};  // brute force, when computed
  PixelBox reference_box;             // brute force: the pixels inside the field of view whose ray meets the body
};

void PlacePersonAtAngle(PillarWorld& world, double angle_deg) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const double radius_m = 3.0;
  world.data->mocap_pos[3 * world.mocap + 0] = radius_m * std::cos(a);
  world.data->mocap_pos[3 * world.mocap + 1] = radius_m * std::sin(a);
  const double yaw = a + std::numbers::pi;  // the person's +x (its front) towards the camera
  world.data->mocap_quat[4 * world.mocap + 0] = std::cos(0.5 * yaw);
  world.data->mocap_quat[4 * world.mocap + 1] = 0.0;
  world.data->mocap_quat[4 * world.mocap + 2] = 0.0;
  world.data->mocap_quat[4 * world.mocap + 3] = std::sin(0.5 * yaw);
  mj_forward(world.model.get(), world.data.get());
}

// Independent of the extractor: every pixel of the equidistant image plane continued to 120 degrees
// (theta = r / f, written out here), a ray through it against every geom of the person. Pixels inside
// the image and the field of view are the silhouette's in-view part; the others its cut-off part.
// Returns visible pixels / (visible + cut-off) with the rendered visible pixel count, and the box of the
// in-view part.
std::pair<double, PixelBox> BruteForceVisibility(const PillarWorld& world, const camera_model::CameraIntrinsics& in,
                                                 int visible_pixels) {
  std::vector<int> geoms;
  for (int g = 0; g < world.model->ngeom; ++g) {
    const char* name = mj_id2name(world.model.get(), mjOBJ_GEOM, g);
    if (name != nullptr && ParsePersonGeomName(name)) geoms.push_back(g);
  }
  const Eigen::Isometry3d X_WC = CameraPose();
  const Eigen::Vector3d p_WC = X_WC.translation();
  const double max_theta = 120.0 * std::numbers::pi / 180.0;
  const int reach = static_cast<int>(std::ceil(in.fx_px * max_theta)) + 1;
  long cut_off = 0;
  double left = 1e9, top = 1e9, right = -1e9, bottom = -1e9;
  for (int j = static_cast<int>(in.cy_px) - reach; j <= static_cast<int>(in.cy_px) + reach; ++j) {
    for (int i = static_cast<int>(in.cx_px) - reach; i <= static_cast<int>(in.cx_px) + reach; ++i) {
      const double mx = (i - in.cx_px) / in.fx_px;
      const double my = (j - in.cy_px) / in.fy_px;
      const double r = std::hypot(mx, my);
      const double theta = r;
      if (theta > max_theta) continue;
      const double scale = r > 0.0 ? std::sin(theta) / r : 0.0;
      const Eigen::Vector3d ray_W = X_WC.linear() * Eigen::Vector3d(scale * mx, scale * my, std::cos(theta));
      bool hit = false;
      for (const int g : geoms) {
        if (mju_rayGeom(world.data->geom_xpos + 3 * g, world.data->geom_xmat + 9 * g, world.model->geom_size + 3 * g, p_WC.data(),
                        ray_W.data(), world.model->geom_type[g]) >= 0.0) {
          hit = true;
          break;
        }
      }
      if (!hit) continue;
      const bool in_view = theta <= 0.5 * std::numbers::pi && i >= 0 && j >= 0 && i < in.width_px && j < in.height_px;
      if (in_view) {
        left = std::min(left, static_cast<double>(i));
        right = std::max(right, i + 1.0);
        top = std::min(top, static_cast<double>(j));
        bottom = std::max(bottom, j + 1.0);
      } else {
        ++cut_off;
      }
    }
  }
  const double visibility = static_cast<double>(visible_pixels) / (visible_pixels + static_cast<double>(cut_off));
  return {visibility, PixelBox{left, top, right, bottom}};
}

class FovBorderWalkTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    intrinsics_ = camera_model::DefaultFisheye(512, 512);
    const camera_model::CameraModel camera(intrinsics_);
    RendererConfig renderer_config;
    renderer_config.face_size_px = 256;
    PillarWorld world = MakePillarWorld(false);
    FisheyeRenderer renderer(*world.model, intrinsics_, renderer_config);
    GroundTruthConfig config;
    config.visibility_stride_px = 1;  // the brute force counts every pixel
    const GroundTruthExtractor extractor(*world.model, camera, config);
    samples_ = new std::vector<BorderSample>();
    for (double angle = 50.0; angle <= 110.0 + 1e-9; angle += 2.0) {
      PlacePersonAtAngle(world, angle);
      const FisheyeImages images = renderer.Render(*world.data, CameraPose(), {false, true, true});
      BorderSample sample;
      sample.angle_deg = angle;
      sample.truth = extractor.Extract(*world.data, CameraPose(), images.geom_id, images.range_m).at(0);
      if (std::abs(angle - 60.0) < 1e-9 || (angle >= 84.0 - 1e-9 && angle <= 96.0 + 1e-9)) {
        const auto [visibility, box] = BruteForceVisibility(world, intrinsics_, sample.truth.wb_pixels);
        sample.reference_visibility = visibility;
        sample.reference_box = box;
      }
      samples_->push_back(sample);
    }
  }
  static void TearDownTestSuite() {
    delete samples_;
    samples_ = nullptr;
  }
  static camera_model::CameraIntrinsics intrinsics_;
  static std::vector<BorderSample>* samples_;
};

camera_model::CameraIntrinsics FovBorderWalkTest::intrinsics_;
std::vector<BorderSample>* FovBorderWalkTest::samples_ = nullptr;

TEST_F(FovBorderWalkTest, VisibilityFallsFromOneThroughAHalfToZeroAndTheFlagFlipsOnce) {
  const std::vector<BorderSample>& samples = *samples_;
  EXPECT_GT(samples.front().truth.visibility, 0.97);
  EXPECT_FALSE(samples.back().truth.in_view);
  constexpr double kMinVisibility = 0.1;  // output.min_visibility's default
  int flips = 0;
  bool left_view = false;
  for (size_t i = 0; i < samples.size(); ++i) {
    const BorderSample& s = samples[i];
    SCOPED_TRACE("angle " + std::to_string(s.angle_deg));
    if (std::abs(s.angle_deg - 90.0) < 1e-9) {
      EXPECT_NEAR(s.truth.visibility, 0.5, 0.08);
      EXPECT_NEAR(s.truth.hs_visibility, 0.5, 0.12);
    }
    if (!s.truth.in_view) left_view = true;
    EXPECT_FALSE(left_view && s.truth.in_view) << "back in view";
    if (i == 0) continue;
    const BorderSample& previous = samples[i - 1];
    EXPECT_LE(s.truth.visibility, previous.truth.visibility + 0.02);
    flips += (s.truth.visibility >= kMinVisibility) != (previous.truth.visibility >= kMinVisibility) ? 1 : 0;
  }
  EXPECT_EQ(flips, 1);
  // the last positions in view are slivers: in the image, but not considered
  int slivers = 0;
  for (const BorderSample& s : samples) slivers += s.truth.in_view && s.truth.visibility < kMinVisibility ? 1 : 0;
  EXPECT_GE(slivers, 1);
}

TEST_F(FovBorderWalkTest, VisibilityAndBoxAgreeWithABruteForceRayCastOfTheSilhouette) {
  int checked = 0;
  for (const BorderSample& s : *samples_) {
    if (s.reference_visibility < 0.0 || !s.truth.in_view) continue;
    SCOPED_TRACE("angle " + std::to_string(s.angle_deg));
    ++checked;
    EXPECT_NEAR(s.truth.visibility, s.reference_visibility, 0.03);
    // nothing hides the person here: the share inside the field of view is the visibility
    EXPECT_NEAR(s.truth.in_field, s.reference_visibility, 0.03);
    // no considered row whose visible part is under the threshold of its projected silhouette
    if (s.truth.visibility >= 0.1) {
      EXPECT_GE(s.reference_visibility, 0.1 - 0.03);
    }
    // the amodal box is the silhouette clipped to the field of view: it ends at the image circle
    EXPECT_NEAR(s.truth.wb_amodal.left_px, s.reference_box.left_px, 2.0);
    EXPECT_NEAR(s.truth.wb_amodal.right_px, s.reference_box.right_px, 2.0);
    EXPECT_NEAR(s.truth.wb_amodal.top_px, s.reference_box.top_px, 2.0);
    EXPECT_NEAR(s.truth.wb_amodal.bottom_px, s.reference_box.bottom_px, 2.0);
  }
  EXPECT_GE(checked, 5);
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

void ExpectSameBox(const PixelBox& a, const PixelBox& b, const char* what) {
  EXPECT_EQ(a.left_px, b.left_px) << what;
  EXPECT_EQ(a.top_px, b.top_px) << what;
  EXPECT_EQ(a.right_px, b.right_px) << what;
  EXPECT_EQ(a.bottom_px, b.bottom_px) << what;
}

// The instance image rendered only into the faces people reach (PersonGeomMask, as the sequence
// generator asks for it) gives the same ground truth, field by field, as the full instance image:
// on the tour world while the group greets the robot, walks out of view and stops again.
TEST(GroundTruthTest, SegmentationOfPeoplesFacesOnlyGivesTheSameTruth) {
  WorldConfig config;
  config.group_size = 6;
  config.seed = 5;
  World world(config);
  const camera_model::CameraModel camera(camera_model::DefaultFisheye(1024, 1024, 180.0));
  FisheyeRenderer renderer(world.model(), camera.intrinsics(), RendererConfig{512});
  const GroundTruthExtractor extractor(world.model(), camera, GroundTruthConfig{});
  const std::vector<char> people = extractor.PersonGeomMask();
  EXPECT_EQ(std::count(people.begin(), people.end(), 1) > 0, true);
  RenderOutputs masked;
  masked.color = false;
  masked.ids_near_geoms = &people;
  int compared = 0;
  for (int frame = 0; frame < 900; ++frame) {
    world.StepFrame();
    if (frame % 50 != 0) continue;
    const FisheyeImages full = renderer.Render(world.data(), world.CameraPose(), RenderOutputs{false, true, true, false});
    const FisheyeImages part = renderer.Render(world.data(), world.CameraPose(), masked);
    const std::vector<PersonTruth> a = extractor.Extract(world.data(), world.CameraPose(), full.geom_id, full.range_m);
    const std::vector<PersonTruth> b = extractor.Extract(world.data(), world.CameraPose(), part.geom_id, part.range_m);
    ASSERT_EQ(a.size(), b.size());
    for (size_t k = 0; k < a.size(); ++k) {
      SCOPED_TRACE("frame " + std::to_string(frame) + ", person " + std::to_string(a[k].id));
      EXPECT_EQ(a[k].in_view, b[k].in_view);
      ExpectSameBox(a[k].wb_tight, b[k].wb_tight, "wb_tight");
      ExpectSameBox(a[k].hs_tight, b[k].hs_tight, "hs_tight");
      ExpectSameBox(a[k].wb_amodal, b[k].wb_amodal, "wb_amodal");
      ExpectSameBox(a[k].hs_amodal, b[k].hs_amodal, "hs_amodal");
      EXPECT_EQ(a[k].wb_pixels, b[k].wb_pixels);
      EXPECT_EQ(a[k].hs_pixels, b[k].hs_pixels);
      EXPECT_EQ(a[k].visibility, b[k].visibility);
      EXPECT_EQ(a[k].hs_visibility, b[k].hs_visibility);
      EXPECT_EQ(a[k].in_field, b[k].in_field);
    }
    ++compared;
  }
  EXPECT_EQ(compared, 18);
}

}  // namespace
}  // namespace tgrsim::sim
