#include "camera_model/cube_map.h"

#include <cmath>
#include <numbers>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::camera_model {
namespace {

double RayAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

TEST(CubeMapTest, FaceRotationsAreProperAndLookOutward) {
  const Eigen::Vector3d looks[] = {{0, 0, 1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, -1}};
  for (int f = 0; f < 6; ++f) {
    const Eigen::Matrix3d R = FaceRotation(static_cast<CubeFace>(f));
    EXPECT_NEAR((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
    EXPECT_EQ(R.col(2), looks[f]) << "face " << f;
  }
}

TEST(CubeMapTest, LayoutsRenderThreeOrSixFacesWorth) {
  const CubeAtlasLayout half = MakeCubeAtlasLayout(180.0, 512);
  EXPECT_EQ(half.viewports.size(), 5u);
  long pixels = 0;
  for (const FaceViewport& vp : half.viewports) pixels += long{vp.width_px} * vp.height_px;
  EXPECT_EQ(pixels, 3L * 512 * 512);
  EXPECT_EQ(half.width_px * half.height_px, pixels);
  const CubeAtlasLayout full = MakeCubeAtlasLayout(250.0, 256);
  EXPECT_EQ(full.viewports.size(), 6u);
  EXPECT_THROW(MakeCubeAtlasLayout(280.0, 256), InputError);
  EXPECT_THROW(MakeCubeAtlasLayout(180.0, 255), InputError);
}

void CheckLut(const CameraIntrinsics& in, int face_size_px) {
  const CameraModel camera(in);
  const CubeMapLut lut = BuildCubeMapLut(camera, face_size_px);
  // one texel spans at most (pi/2) / (face size) radians; the sample must be within a texel of the ray
  const double texel_rad = std::numbers::pi / 2.0 / face_size_px;
  int valid = 0;
  for (int v = 0; v < in.height_px; v += 7) {
    for (int u = 0; u < in.width_px; u += 7) {
      const size_t pixel = static_cast<size_t>(v) * in.width_px + u;
      const auto ray = camera.Unproject(Eigen::Vector2d(u, v));
      ASSERT_EQ(ray.has_value(), lut.viewport[pixel] >= 0) << u << "," << v;
      if (!ray) continue;
      ++valid;
      const FaceViewport& vp = lut.layout.viewports[static_cast<size_t>(lut.viewport[pixel])];
      EXPECT_GE(lut.map_x[pixel], vp.x_px);
      EXPECT_LE(lut.map_x[pixel], vp.x_px + vp.width_px - 1);
      EXPECT_GE(lut.map_y[pixel], vp.y_px);
      EXPECT_LE(lut.map_y[pixel], vp.y_px + vp.height_px - 1);
      EXPECT_LT(RayAngle(AtlasRay(vp, lut.map_x[pixel], lut.map_y[pixel]), *ray), texel_rad) << u << "," << v;
      // the nearest texel lies in the same viewport
      const int nx = lut.nearest[pixel] % lut.layout.width_px;
      const int ny = lut.nearest[pixel] / lut.layout.width_px;
      EXPECT_GE(nx, vp.x_px);
      EXPECT_LT(nx, vp.x_px + vp.width_px);
      EXPECT_GE(ny, vp.y_px);
      EXPECT_LT(ny, vp.y_px + vp.height_px);
      // inv_cos turns depth along the face normal into range along the ray
      const Eigen::Vector3d normal = FaceRotation(vp.face).col(2);
      EXPECT_NEAR(lut.inv_cos[pixel], 1.0 / normal.dot(*ray), 1e-5);
    }
  }
  EXPECT_GT(valid, 1000);
}

TEST(CubeMapTest, LutFollowsTheCameraModel) {
  CheckLut(DefaultFisheye(512, 512, 180.0), 256);
  CheckLut(DefaultFisheye(400, 300, 120.0), 128);
  CheckLut(DefaultFisheye(512, 512, 270.0), 256);
  CameraIntrinsics kb = DefaultFisheye(512, 512, 220.0);
  kb.model = ModelType::kKannalaBrandt;
  kb.kb = {-0.01, 0.001, 0.0, 0.0};
  CheckLut(kb, 256);
}

TEST(CubeMapTest, CentrePixelSamplesTheFrontFaceCentre) {
  const CameraModel camera(DefaultFisheye(513, 513, 180.0));
  const CubeMapLut lut = BuildCubeMapLut(camera, 256);
  const size_t centre = 256 * 513 + 256;
  const FaceViewport& vp = lut.layout.viewports[static_cast<size_t>(lut.viewport[centre])];
  EXPECT_EQ(vp.face, CubeFace::kFront);
  EXPECT_NEAR(lut.map_x[centre], vp.x_px + 127.5, 1e-4);
  EXPECT_NEAR(lut.map_y[centre], vp.y_px + 127.5, 1e-4);
}

}  // namespace
}  // namespace tgrsim::camera_model
