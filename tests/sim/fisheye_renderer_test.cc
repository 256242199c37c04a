#include "sim/fisheye_renderer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "sim/mujoco_model.h"
#include "sim/render_images.h"
#include "sim/world.h"
#include "test_scene.h"

namespace tgrsim::sim {
namespace {

namespace fs = std::filesystem;

// One model, state and renderer shared by the tests of this file (context creation costs ~0.4 s).
class FisheyeRendererTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = LoadModelFromFile(testing::kTestRoomPath).release();
    data_ = MakeData(*model_).release();
    renderer_ = new FisheyeRenderer(*model_, camera_model::DefaultFisheye(1024, 1024, 180.0), RendererConfig{});
    images_ = new FisheyeImages(renderer_->Render(*data_, testing::TestCameraPose()));
  }
  static void TearDownTestSuite() {
    delete images_;
    delete renderer_;
    DataPtr(data_).reset();
    ModelPtr(model_).reset();
  }

  static mjModel* model_;
  static mjData* data_;
  static FisheyeRenderer* renderer_;
  static FisheyeImages* images_;
};

mjModel* FisheyeRendererTest::model_ = nullptr;
mjData* FisheyeRendererTest::data_ = nullptr;
FisheyeRenderer* FisheyeRendererTest::renderer_ = nullptr;
FisheyeImages* FisheyeRendererTest::images_ = nullptr;

TEST_F(FisheyeRendererTest, InstanceAndRangeAgreeWithRayCasts) {
  const Eigen::Isometry3d X_WC = testing::TestCameraPose();
  const camera_model::CameraModel& camera = renderer_->camera();
  int checked = 0;
  int same_id = 0;
  std::vector<double> range_errors;
  for (int v = 6; v < 1024; v += 17) {
    for (int u = 6; u < 1024; u += 17) {
      const auto ray_C = camera.Unproject(Eigen::Vector2d(u, v));
      if (!ray_C) continue;
      const Eigen::Vector3d ray_W = X_WC.rotation() * *ray_C;
      const Eigen::Vector3d p_WC = X_WC.translation();
      int hit_geom = -1;
      const mjtNum distance = mj_ray(model_, data_, p_WC.data(), ray_W.data(), nullptr, 1, -1, &hit_geom);
      const int rendered = images_->geom_id.at<int>(v, u);
      ++checked;
      if (rendered == hit_geom) {
        ++same_id;
        if (hit_geom >= 0) range_errors.push_back(std::fabs(images_->range_m.at<float>(v, u) - distance));
      }
      if (hit_geom >= 0 && rendered == hit_geom) {
        EXPECT_EQ(images_->body_id.at<int>(v, u), model_->geom_bodyid[hit_geom]);
      }
    }
  }
  ASSERT_GT(checked, 2000);
  const double id_agreement = static_cast<double>(same_id) / checked;
  std::nth_element(range_errors.begin(), range_errors.begin() + range_errors.size() / 2, range_errors.end());
  const double median_error_m = range_errors[range_errors.size() / 2];
  std::printf("pixels %d, ids equal %.4f, median range error %.2f mm\n", checked, id_agreement, 1e3 * median_error_m);
  EXPECT_GE(id_agreement, 0.995);
  EXPECT_LT(median_error_m, 0.005);
}

TEST_F(FisheyeRendererTest, NoSeamsAtCubeFaceBorders) {
  // mean colour difference of neighbouring pixels: across a face border vs inside a face
  const camera_model::CubeMapLut& lut = renderer_->lut();
  const cv::Mat& rgb = images_->color_rgb;
  double border_sum = 0.0;
  double inside_sum = 0.0;
  long border_pairs = 0;
  long inside_pairs = 0;
  auto difference = [&](int u0, int v0, int u1, int v1) {
    const cv::Vec3b a = rgb.at<cv::Vec3b>(v0, u0);
    const cv::Vec3b b = rgb.at<cv::Vec3b>(v1, u1);
    return (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2])) / 3.0;
  };
  for (int v = 0; v + 1 < lut.height_px; ++v) {
    for (int u = 0; u + 1 < lut.width_px; ++u) {
      const auto face = [&](int uu, int vv) { return lut.viewport[static_cast<size_t>(vv) * lut.width_px + uu]; };
      const int here = face(u, v);
      if (here < 0) continue;
      for (const auto& [du, dv] : {std::pair{1, 0}, std::pair{0, 1}}) {
        const int there = face(u + du, v + dv);
        if (there < 0) continue;
        const double d = difference(u, v, u + du, v + dv);
        if (there != here) {
          border_sum += d;
          ++border_pairs;
        } else {
          inside_sum += d;
          ++inside_pairs;
        }
      }
    }
  }
  ASSERT_GT(border_pairs, 1000);
  const double border_mean = border_sum / border_pairs;
  const double inside_mean = inside_sum / inside_pairs;
  std::printf("mean colour difference: across face borders %.3f, inside faces %.3f (of 255)\n", border_mean, inside_mean);
  EXPECT_LE(border_mean, inside_mean);
}

TEST_F(FisheyeRendererTest, OutsideTheFieldOfViewIsEmpty) {
  // the image corner is outside the inscribed 180-degree circle
  EXPECT_EQ(images_->geom_id.at<int>(0, 0), -1);
  EXPECT_EQ(images_->range_m.at<float>(0, 0), 0.0f);
  EXPECT_EQ(images_->color_rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(0, 0, 0));
  // straight ahead is the pillar (centre (2.5, 1.2), radius 0.3): from (-0.4, 0.3) along
  // (cos 12, sin 12) the axis meets it after 3.0237 - sqrt(0.09 - 0.0772) = 2.911 m. Pixel (512, 512)
  // is half a pixel off the axis, near the pillar's edge where range changes ~2.5 mm per mm.
  EXPECT_EQ(images_->geom_id.at<int>(512, 512), mj_name2id(model_, mjOBJ_GEOM, "pillar"));
  EXPECT_NEAR(images_->range_m.at<float>(512, 512), 2.911, 0.03);
}

TEST_F(FisheyeRendererTest, PinholeSeesWhatTheFisheyeCentreSees) {
  const cv::Mat pinhole = renderer_->RenderPinhole(*data_, testing::TestCameraPose(), 90.0, 1024, 1024);
  ASSERT_EQ(pinhole.rows, 1024);
  // off the axis: the red ball (centre (1.5, -0.6, 1.1)) projects through a 90-degree pinhole
  // (f = 512 px, centre 511.5) and through the fisheye model onto red pixels in both images
  const Eigen::Vector3d p_CB = testing::TestCameraPose().inverse() * Eigen::Vector3d(1.5, -0.6, 1.1);
  const Eigen::Vector2d uv_pinhole(511.5 + 512.0 * p_CB.x() / p_CB.z(), 511.5 + 512.0 * p_CB.y() / p_CB.z());
  const cv::Vec3b red_pinhole =
      pinhole.at<cv::Vec3b>(static_cast<int>(std::lround(uv_pinhole.y())), static_cast<int>(std::lround(uv_pinhole.x())));
  EXPECT_GT(red_pinhole[0], 2 * red_pinhole[1]) << uv_pinhole.transpose();
  EXPECT_GT(red_pinhole[0], 2 * red_pinhole[2]);
  const Eigen::Vector2d uv_fisheye = renderer_->camera().Project(p_CB).uv_px;
  const cv::Vec3b red_fisheye = images_->color_rgb.at<cv::Vec3b>(static_cast<int>(std::lround(uv_fisheye.y())),
                                                                 static_cast<int>(std::lround(uv_fisheye.x())));
  EXPECT_GT(red_fisheye[0], 2 * red_fisheye[1]) << uv_fisheye.transpose();
  EXPECT_EQ(
      images_->geom_id.at<int>(static_cast<int>(std::lround(uv_fisheye.y())), static_cast<int>(std::lround(uv_fisheye.x()))),
      mj_name2id(model_, mjOBJ_GEOM, "ball"));
  // both look along +Cz: the centre pixels show the same wall colour
  const cv::Vec3b a = pinhole.at<cv::Vec3b>(512, 512);
  const cv::Vec3b b = images_->color_rgb.at<cv::Vec3b>(512, 512);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 6);
  const fs::path out = fs::path(TGRSIM_RENDER_OUTPUT_DIR);
  fs::create_directories(out);
  cv::Mat bgr;
  cv::cvtColor(pinhole, bgr, cv::COLOR_RGB2BGR);
  cv::imwrite((out / "pinhole_rgb.png").string(), bgr);
}

// With shadows on, a shadow-casting light darkens the floor under a slab; with them off the pass
// has no shadow map (none is allocated: MuJoCo's default costs 64 MiB per context) and the floor
// there is as bright as in the open.
TEST(FisheyeRendererShadowTest, ShadowsOnlyWithShadowsOn) {
  ModelPtr model = LoadModelFromXml(R"(<mujoco>
  <statistic extent="4" center="0 0 1"/>
  <visual><quality shadowsize="1024"/></visual>
  <worldbody>
    <light directional="true" pos="0 0 5" dir="0 0 -1" diffuse="0.6 0.6 0.6" castshadow="true"/>
    <geom name="floor" type="plane" size="5 5 0.1" rgba="0.8 0.8 0.8 1"/>
    <geom name="slab" type="box" pos="0 0 1" size="0.4 0.4 0.05" rgba="0.2 0.4 0.8 1"/>
  </worldbody>
</mujoco>)",
                                    "shadow test");
  DataPtr data = MakeData(*model);
  mj_forward(model.get(), data.get());
  // looking straight down from 2 m beside the slab (C: x along W's +y, y along +x, z down)
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  X_WC.translation() = Eigen::Vector3d(1.5, 0.0, 2.0);
  const auto floor_pixel = [&](const FisheyeRenderer& renderer, const cv::Mat& rgb, const Eigen::Vector3d& p_W) {
    const Eigen::Vector2d uv = renderer.camera().Project(X_WC.inverse() * p_W).uv_px;
    const cv::Vec3b c = rgb.at<cv::Vec3b>(static_cast<int>(std::lround(uv.y())), static_cast<int>(std::lround(uv.x())));
    return static_cast<int>(c[0]) + c[1] + c[2];
  };
  const Eigen::Vector3d shaded_W(-0.1, 0.1, 0.0);  // under the slab; the ray from the camera passes beside it
  const Eigen::Vector3d open_W(1.5, 1.5, 0.0);
  RendererConfig with;
  with.shadows = true;
  RendererConfig without;
  for (const bool shadows : {true, false}) {
    SCOPED_TRACE(shadows ? "shadows on" : "shadows off");
    FisheyeRenderer renderer(*model, camera_model::DefaultFisheye(512, 512, 180.0), shadows ? with : without);
    const cv::Mat rgb = renderer.Render(*data, X_WC, {true, false, false, false}).color_rgb;
    const int shaded = floor_pixel(renderer, rgb, shaded_W);
    const int open = floor_pixel(renderer, rgb, open_W);
    if (shadows) {
      EXPECT_LT(shaded, open - 60) << shaded << " vs " << open;
    } else {
      EXPECT_NEAR(shaded, open, 12) << shaded << " vs " << open;
    }
  }
}

TEST_F(FisheyeRendererTest, WritesImagesToLookAt) {
  const fs::path out = fs::path(TGRSIM_RENDER_OUTPUT_DIR);
  fs::create_directories(out);
  WriteFisheyeImages(*images_, out);
  for (const char* name : {"fisheye_rgb.png", "fisheye_range.png", "fisheye_range_mm.png", "fisheye_instance.png"}) {
    const cv::Mat image = cv::imread((out / name).string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(image.cols, 1024) << name;
  }
  // the 16-bit range image keeps millimetres: the centre pixel reads back as the rendered range
  const cv::Mat millimetres = cv::imread((out / "fisheye_range_mm.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_NEAR(millimetres.at<uint16_t>(512, 512), 1000.0 * images_->range_m.at<float>(512, 512), 0.5);
}

// Renders the room through another camera and checks ids and range against mj_ray.
struct OtherCamera {
  const char* name;
  camera_model::CameraIntrinsics intrinsics;
  const char* test_name;  // ctest's name for the case
};

// Names a case in test listings (instead of its bytes).
void PrintTo(const OtherCamera& camera, std::ostream* out) { *out << camera.name; }

class OtherCamerasTest : public ::testing::TestWithParam<OtherCamera> {};

TEST_P(OtherCamerasTest, InstanceAndRangeAgreeWithRayCasts) {
  const camera_model::CameraIntrinsics& in = GetParam().intrinsics;
  ModelPtr model = LoadModelFromFile(testing::kTestRoomPath);
  DataPtr data = MakeData(*model);
  FisheyeRenderer renderer(*model, in, RendererConfig{});
  const Eigen::Isometry3d X_WC = testing::TestCameraPose();
  const FisheyeImages images = renderer.Render(*data, X_WC, RenderOutputs{false, true, true});
  int checked = 0;
  int same = 0;
  std::vector<double> errors;
  for (int v = 3; v < in.height_px; v += 9) {
    for (int u = 3; u < in.width_px; u += 9) {
      const auto ray_C = renderer.camera().Unproject(Eigen::Vector2d(u, v));
      if (!ray_C) continue;
      const Eigen::Vector3d ray_W = X_WC.rotation() * *ray_C;
      int hit = -1;
      const mjtNum distance = mj_ray(model.get(), data.get(), X_WC.translation().data(), ray_W.data(), nullptr, 1, -1, &hit);
      ++checked;
      if (images.geom_id.at<int>(v, u) != hit) continue;
      ++same;
      if (hit >= 0) errors.push_back(std::fabs(images.range_m.at<float>(v, u) - distance));
    }
  }
  ASSERT_GT(checked, 1000);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  const double agreement = static_cast<double>(same) / checked;
  std::printf("%s: pixels %d, ids equal %.4f, median range error %.2f mm\n", GetParam().name, checked, agreement,
              1e3 * errors[errors.size() / 2]);
  // smaller images than the 1024 x 1024 target: a larger share of pixels sits on an edge
  EXPECT_GE(agreement, 0.99);
  EXPECT_LT(errors[errors.size() / 2], 0.005);
}

camera_model::CameraIntrinsics WideEquidistant() { return camera_model::DefaultFisheye(640, 640, 250.0); }

camera_model::CameraIntrinsics OffCentreKannalaBrandt() {
  camera_model::CameraIntrinsics in = camera_model::DefaultFisheye(720, 540, 200.0);
  in.model = camera_model::ModelType::kKannalaBrandt;
  in.kb = {-0.01, 0.001, 0.0, 0.0};
  in.fx_px = 150.0;
  in.fy_px = 160.0;
  in.cx_px = 380.0;
  in.cy_px = 250.0;
  return in;
}

camera_model::CameraIntrinsics DoubleSphereCamera() {
  camera_model::CameraIntrinsics in = camera_model::DefaultFisheye(600, 600, 190.0);
  in.model = camera_model::ModelType::kDoubleSphere;
  in.xi = -0.2;
  in.alpha = 0.6;
  in.fx_px = 180.0;
  in.fy_px = 180.0;
  return in;
}

camera_model::CameraIntrinsics WidePinhole() {
  camera_model::CameraIntrinsics in;
  in.model = camera_model::ModelType::kPinhole;
  in.width_px = 800;
  in.height_px = 600;
  in.fx_px = 300.0;
  in.fy_px = 300.0;
  in.cx_px = 420.0;
  in.cy_px = 280.0;
  in.fov_deg = 150.0;
  return in;
}

INSTANTIATE_TEST_SUITE_P(
    Cameras, OtherCamerasTest,
    ::testing::Values(OtherCamera{"equidistant 250 deg (six faces)", WideEquidistant(), "Equidistant250"},
                      OtherCamera{"kannala-brandt 200 deg, off-centre", OffCentreKannalaBrandt(), "KannalaBrandt200"},
                      OtherCamera{"double sphere 190 deg", DoubleSphereCamera(), "DoubleSphere190"},
                      OtherCamera{"pinhole 150 deg, off-centre", WidePinhole(), "Pinhole150"}),
    [](const ::testing::TestParamInfo<OtherCamera>& case_info) { return std::string(case_info.param.test_name); });

// Per-face culling draws each geom only into the faces its bounding sphere reaches, and the
// segmentation pass runs on a second thread with its own GL context: the images must be the very
// bytes of drawing every geom everywhere with both passes on one thread, on the tour world (hall,
// robot, six people) through every camera kind, while the group greets the robot, fills the view
// and walks out of it.
TEST(FaceCullingTest, ImagesAreByteIdenticalToDrawingEveryGeomInEveryFace) {
  struct Case {
    const char* name;
    camera_model::CameraIntrinsics intrinsics;
    int face_size_px;
  };
  const std::vector<Case> cases = {{"default fisheye 1024, faces 512", camera_model::DefaultFisheye(1024, 1024, 180.0), 512},
                                   {"equidistant 250 deg (six faces)", WideEquidistant(), 256},
                                   {"kannala-brandt 200 deg, off-centre", OffCentreKannalaBrandt(), 256},
                                   {"double sphere 190 deg", DoubleSphereCamera(), 256},
                                   {"pinhole 150 deg, off-centre", WidePinhole(), 256}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    WorldConfig config;
    config.group_size = 6;
    config.seed = 5;
    World world(config);
    FisheyeRenderer renderer(world.model(), c.intrinsics, RendererConfig{c.face_size_px});
    FisheyeRenderer::DrawCounts culled_total;
    int frames = 0;
    for (int frame = 0; frame < 900; ++frame) {  // 36 s: greeting, the first transit and stop
      world.StepFrame();
      if (frame % 100 != 0) continue;
      renderer.SetCullPerFace(false);
      renderer.SetParallelPasses(false);
      const FisheyeImages all = renderer.Render(world.data(), world.CameraPose());
      const FisheyeRenderer::DrawCounts every = renderer.last_draw_counts();
      renderer.SetCullPerFace(true);
      renderer.SetParallelPasses(true);
      const FisheyeImages culled = renderer.Render(world.data(), world.CameraPose());
      const FisheyeRenderer::DrawCounts counts = renderer.last_draw_counts();
      EXPECT_EQ(every.drawn, every.all);
      EXPECT_EQ(counts.all, every.all);
      culled_total.drawn += counts.drawn;
      culled_total.all += counts.all;
      ++frames;
      EXPECT_EQ(cv::norm(all.color_rgb, culled.color_rgb, cv::NORM_INF), 0.0) << "frame " << frame;
      EXPECT_EQ(cv::countNonZero(all.range_m != culled.range_m), 0) << "frame " << frame;
      EXPECT_EQ(cv::countNonZero(all.geom_id != culled.geom_id), 0) << "frame " << frame;
      EXPECT_EQ(cv::countNonZero(all.body_id != culled.body_id), 0) << "frame " << frame;
    }
    const double share = static_cast<double>(culled_total.drawn) / static_cast<double>(culled_total.all);
    std::printf("%s: %d frames, %.1f%% of the geom draws left after culling\n", c.name, frames, 100.0 * share);
    EXPECT_LT(share, 0.7);  // culling does happen: a person stands in one or two faces
  }
}

// With a geom mask the segmentation pass draws only where a wanted geom can be seen: every pixel is
// the full render's or nothing (-1, range 0), a wanted geom's pixels are all kept, pixels are left
// out while the group stands outside the view, and a mask of the wrong size is refused. Both passes
// on one thread (the segmentation drawn by DrawSegmentIds, then the next frame's colour pass by
// mjr_render in the same GL context) give the very same images.
TEST(FaceCullingTest, SegmentationOnlyWhereWantedGeomsCanBeSeen) {
  WorldConfig config;
  config.group_size = 6;
  config.seed = 5;
  World world(config);
  FisheyeRenderer renderer(world.model(), camera_model::DefaultFisheye(1024, 1024, 180.0), RendererConfig{512});
  const mjModel& m = world.model();
  std::vector<char> people(static_cast<size_t>(m.ngeom), 0);
  for (int g = 0; g < m.ngeom; ++g) {
    const char* name = mj_id2name(&m, mjOBJ_GEOM, g);
    people[static_cast<size_t>(g)] = name != nullptr && std::string(name).rfind("person", 0) == 0 ? 1 : 0;
  }
  RenderOutputs masked;
  masked.ids_near_geoms = &people;
  long long left_out_pixels = 0;
  long long person_pixels = 0;
  for (int frame = 0; frame < 900; ++frame) {  // 36 s: greeting, the first transit and stop
    world.StepFrame();
    if (frame % 100 != 0) continue;
    const FisheyeImages full = renderer.Render(world.data(), world.CameraPose());
    const FisheyeImages part = renderer.Render(world.data(), world.CameraPose(), masked);
    EXPECT_EQ(cv::norm(full.color_rgb, part.color_rgb, cv::NORM_INF), 0.0) << "frame " << frame;
    renderer.SetParallelPasses(false);
    const FisheyeImages serial = renderer.Render(world.data(), world.CameraPose(), masked);
    renderer.SetParallelPasses(true);
    EXPECT_EQ(cv::norm(serial.color_rgb, part.color_rgb, cv::NORM_INF), 0.0) << "frame " << frame;
    EXPECT_EQ(cv::countNonZero(serial.range_m != part.range_m), 0) << "frame " << frame;
    EXPECT_EQ(cv::countNonZero(serial.geom_id != part.geom_id), 0) << "frame " << frame;
    EXPECT_EQ(cv::countNonZero(serial.body_id != part.body_id), 0) << "frame " << frame;
    for (int v = 0; v < full.geom_id.rows; ++v) {
      for (int u = 0; u < full.geom_id.cols; ++u) {
        const int g_full = full.geom_id.at<int>(v, u);
        const int g_part = part.geom_id.at<int>(v, u);
        const float r_part = part.range_m.at<float>(v, u);
        if (g_full >= 0 && people[static_cast<size_t>(g_full)] != 0) {
          ++person_pixels;
          ASSERT_EQ(g_part, g_full) << "frame " << frame << " pixel " << u << ", " << v;
        }
        if (g_part == g_full && r_part == full.range_m.at<float>(v, u) &&
            part.body_id.at<int>(v, u) == full.body_id.at<int>(v, u)) {
          continue;
        }
        ASSERT_EQ(g_part, -1) << "frame " << frame << " pixel " << u << ", " << v;
        ASSERT_EQ(r_part, 0.0f);
        ASSERT_EQ(part.body_id.at<int>(v, u), -1);
        ++left_out_pixels;
      }
    }
  }
  std::printf("%lld pixels left out of the segmentation, %lld person pixels kept\n", left_out_pixels, person_pixels);
  EXPECT_GT(person_pixels, 0);
  EXPECT_GT(left_out_pixels, 0);  // faces without people are left out
  std::vector<char> wrong_size(people.size() + 1, 0);
  masked.ids_near_geoms = &wrong_size;
  EXPECT_THROW(renderer.Render(world.data(), world.CameraPose(), masked), InputError);
}

}  // namespace
}  // namespace tgrsim::sim
