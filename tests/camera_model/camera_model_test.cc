#include "camera_model/camera_model.h"

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/ccalib/omnidir.hpp>

namespace tgrsim::camera_model {
namespace {

constexpr double kPi = std::numbers::pi;

CameraIntrinsics Equidistant(double fov_deg) { return DefaultFisheye(1024, 1024, fov_deg); }

CameraIntrinsics KannalaBrandt(double fov_deg) {
  CameraIntrinsics in = DefaultFisheye(1024, 1024, 180.0);
  in.model = ModelType::kKannalaBrandt;
  in.fov_deg = fov_deg;
  in.kb = {-0.02, 0.003, -0.0004, 0.00002};
  in.fx_px = 300.0;
  in.fy_px = 310.0;
  return in;
}

CameraIntrinsics DoubleSphere(double fov_deg) {
  CameraIntrinsics in = DefaultFisheye(1024, 1024, 180.0);
  in.model = ModelType::kDoubleSphere;
  in.fov_deg = fov_deg;
  in.xi = -0.2;
  in.alpha = 0.6;
  in.fx_px = 350.0;
  in.fy_px = 350.0;
  return in;
}

CameraIntrinsics Pinhole() {
  CameraIntrinsics in;
  in.model = ModelType::kPinhole;
  in.width_px = 640;
  in.height_px = 480;
  in.fx_px = 400.0;
  in.fy_px = 410.0;
  in.cx_px = 320.5;
  in.cy_px = 239.0;
  in.fov_deg = 120.0;
  return in;
}

// Rays on rings from the axis out to max_theta, all around.
std::vector<Eigen::Vector3d> RaysWithin(double max_theta) {
  std::vector<Eigen::Vector3d> rays;
  for (int i = 0; i <= 60; ++i) {
    const double theta = max_theta * i / 60.0;
    for (int j = 0; j < 48; ++j) {
      const double phi = 2.0 * kPi * j / 48.0 + 0.01;
      rays.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  }
  return rays;
}

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return std::atan2(a.cross(b).norm(), a.dot(b)); }

void ExpectRoundTrip(const CameraIntrinsics& in) {
  const CameraModel camera(in);
  double worst = 0.0;
  for (const Eigen::Vector3d& ray : RaysWithin(in.MaxTheta())) {
    const Projection projection = camera.Project(3.7 * ray);
    ASSERT_TRUE(projection.valid) << ModelName(in.model) << " theta " << AngleFromAxis(ray);
    const auto back = camera.Unproject(projection.uv_px);
    ASSERT_TRUE(back.has_value()) << ModelName(in.model) << " theta " << AngleFromAxis(ray);
    EXPECT_NEAR(back->norm(), 1.0, 1e-12);
    worst = std::max(worst, AngleBetween(*back, ray));
  }
  EXPECT_LT(worst, 1e-9) << ModelName(in.model);
}

TEST(CameraModelTest, RoundTripsOverTheWholeFieldOfView) {
  ExpectRoundTrip(Equidistant(180.0));
  ExpectRoundTrip(Equidistant(270.0));
  ExpectRoundTrip(KannalaBrandt(180.0));
  ExpectRoundTrip(KannalaBrandt(220.0));
  ExpectRoundTrip(DoubleSphere(180.0));
  ExpectRoundTrip(DoubleSphere(195.0));
  ExpectRoundTrip(Pinhole());
}

TEST(CameraModelTest, PixelToRayToPixelRoundTrips) {
  for (const CameraIntrinsics& in : {Equidistant(180.0), KannalaBrandt(200.0), DoubleSphere(180.0), Pinhole()}) {
    const CameraModel camera(in);
    double worst_px = 0.0;
    int checked = 0;
    for (int v = 0; v < in.height_px; v += 37) {
      for (int u = 0; u < in.width_px; u += 37) {
        const auto ray = camera.Unproject(Eigen::Vector2d(u, v));
        if (!ray) continue;
        const Projection p = camera.Project(*ray);
        ASSERT_TRUE(p.valid);
        worst_px = std::max(worst_px, (p.uv_px - Eigen::Vector2d(u, v)).norm());
        ++checked;
      }
    }
    EXPECT_GT(checked, 100) << ModelName(in.model);
    EXPECT_LT(worst_px, 1e-7) << ModelName(in.model);
  }
}

TEST(CameraModelTest, DefaultFisheyeInscribesTheImageCircle) {
  const CameraModel camera(DefaultFisheye());
  // a ray 90 degrees off the axis lands on the circle of radius 512 around the centre
  const Projection right = camera.Project(Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_TRUE(right.valid);
  EXPECT_NEAR(right.uv_px.x(), 511.5 + 512.0, 1e-9);
  EXPECT_NEAR(right.uv_px.y(), 511.5, 1e-9);
  const Projection axis = camera.Project(Eigen::Vector3d(0.0, 0.0, 2.0));
  EXPECT_NEAR(axis.uv_px.x(), 511.5, 1e-12);
}

TEST(CameraModelTest, FieldOfViewEdge) {
  const CameraModel camera(Equidistant(180.0));
  const double eps = 1e-6;
  // at the edge: valid; just beyond: projected but flagged invalid, and not unprojected
  const Projection edge = camera.Project(Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_TRUE(edge.valid);
  const Projection beyond = camera.Project(Eigen::Vector3d(std::cos(eps), 0.0, -std::sin(eps)));
  EXPECT_FALSE(beyond.valid);
  EXPECT_GT(beyond.uv_px.x(), edge.uv_px.x());
  EXPECT_FALSE(camera.Unproject(beyond.uv_px).has_value());
  EXPECT_FALSE(camera.Unproject(Eigen::Vector2d(0.0, 0.0)).has_value());  // image corner, outside the circle
  EXPECT_FALSE(camera.Project(Eigen::Vector3d(0.0, 0.0, -1.0)).valid);    // straight behind
  EXPECT_FALSE(camera.Project(Eigen::Vector3d(0.0, 0.0, 0.0)).valid);     // the centre itself
  // the pinhole model never projects points behind the camera
  EXPECT_FALSE(CameraModel(Pinhole()).Project(Eigen::Vector3d(0.1, 0.0, -1.0)).valid);
}

TEST(CameraModelTest, AgreesWithOpenCvFisheyeInFrontOfTheCamera) {
  // OpenCV's fisheye model is Kannala-Brandt: theta_d = theta (1 + k1 theta^2 + ... + k4 theta^8)
  CameraIntrinsics in = KannalaBrandt(180.0);
  const CameraModel camera(in);
  std::vector<cv::Point3d> points;
  for (const Eigen::Vector3d& ray : RaysWithin(85.0 * kPi / 180.0)) points.emplace_back(2 * ray.x(), 2 * ray.y(), 2 * ray.z());
  const cv::Matx33d K(in.fx_px, 0, in.cx_px, 0, in.fy_px, in.cy_px, 0, 0, 1);
  const cv::Vec4d D(in.kb[0], in.kb[1], in.kb[2], in.kb[3]);
  std::vector<cv::Point2d> opencv;
  cv::fisheye::projectPoints(points, opencv, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D);
  double worst = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    const Projection p = camera.Project(Eigen::Vector3d(points[k].x, points[k].y, points[k].z));
    worst = std::max(worst, std::hypot(p.uv_px.x() - opencv[k].x, p.uv_px.y() - opencv[k].y));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(CameraModelTest, DoubleSphereWithZeroAlphaIsOpenCvsOmnidirModel) {
  // alpha = 0 reduces the double sphere model to the unified (Mei) model that cv::omnidir uses
  CameraIntrinsics in = DoubleSphere(180.0);
  in.alpha = 0.0;
  in.xi = 0.9;
  const CameraModel camera(in);
  std::vector<cv::Point3d> points;
  for (const Eigen::Vector3d& ray : RaysWithin(80.0 * kPi / 180.0)) points.emplace_back(ray.x(), ray.y(), ray.z());
  const cv::Matx33d K(in.fx_px, 0, in.cx_px, 0, in.fy_px, in.cy_px, 0, 0, 1);
  std::vector<cv::Point2d> opencv;
  cv::omnidir::projectPoints(points, opencv, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, in.xi, cv::Vec4d(0, 0, 0, 0));
  double worst = 0.0;
  for (size_t k = 0; k < points.size(); ++k) {
    const Projection p = camera.Project(Eigen::Vector3d(points[k].x, points[k].y, points[k].z));
    worst = std::max(worst, std::hypot(p.uv_px.x() - opencv[k].x, p.uv_px.y() - opencv[k].y));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(CameraModelTest, DoubleSphereWithHalfAlphaIsStereographic) {
  // xi = 0, alpha = 0.5: the denominator is (|p| + z) / 2, so r = 2 tan(theta / 2) (derived by hand)
  CameraIntrinsics in = DoubleSphere(180.0);
  in.xi = 0.0;
  in.alpha = 0.5;
  in.cx_px = 500.25;  // off-centre, anisotropic: the formula must apply fx, fy, cx, cy as given
  in.cy_px = 480.0;
  in.fx_px = 300.0;
  in.fy_px = 280.0;
  const CameraModel camera(in);
  for (const double theta_deg : {0.0, 10.0, 45.0, 80.0, 90.0}) {
    const double theta = theta_deg * kPi / 180.0;
    const double phi = 0.7;
    const Eigen::Vector3d ray(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    const Projection p = camera.Project(ray);
    const double r = 2.0 * std::tan(theta / 2.0);
    EXPECT_NEAR(p.uv_px.x(), in.cx_px + in.fx_px * r * std::cos(phi), 1e-9) << theta_deg;
    EXPECT_NEAR(p.uv_px.y(), in.cy_px + in.fy_px * r * std::sin(phi), 1e-9) << theta_deg;
  }
}

TEST(CameraModelTest, EquidistantByHandOffCentre) {
  // r = f theta with fx != fy and an off-centre principal point (derived by hand)
  CameraIntrinsics in = Equidistant(200.0);
  in.fx_px = 250.0;
  in.fy_px = 260.0;
  in.cx_px = 530.0;
  in.cy_px = 490.0;
  const CameraModel camera(in);
  const double theta = 95.0 * kPi / 180.0;
  const Projection p = camera.Project(Eigen::Vector3d(0.0, -std::sin(theta), std::cos(theta)));
  EXPECT_TRUE(p.valid);
  EXPECT_NEAR(p.uv_px.x(), 530.0, 1e-9);
  EXPECT_NEAR(p.uv_px.y(), 490.0 - 260.0 * theta, 1e-9);
}

TEST(CameraModelTest, KannalaBrandtBeyondNinetyDegreesStaysInvertible) {
  // where cv::fisheye loses rays with z <= 0, the model here keeps them
  const CameraModel camera(KannalaBrandt(220.0));
  const Eigen::Vector3d behind_side = Eigen::Vector3d(1.0, 0.2, -0.3).normalized();  // 106 degrees off axis
  const Projection p = camera.Project(behind_side);
  ASSERT_TRUE(p.valid);
  const auto back = camera.Unproject(p.uv_px);
  ASSERT_TRUE(back.has_value());
  EXPECT_LT(AngleBetween(*back, behind_side), 1e-9);
}

// The widest field of view continues the model's own projection past the camera's field of view.
TEST(CameraModelTest, WidestFieldOfViewContinuesTheProjection) {
  const CameraIntrinsics narrow = Equidistant(180.0);
  const CameraIntrinsics wide = WidestFieldOfView(narrow);
  EXPECT_DOUBLE_EQ(wide.fov_deg, 350.0);
  const CameraModel camera(narrow);
  const CameraModel extended(wide);
  // 100 degrees off the axis, to the right: r = f theta, beyond the image circle (radius f pi / 2)
  const double theta = 100.0 * kPi / 180.0;
  const Eigen::Vector3d ray(std::sin(theta), 0.0, std::cos(theta));
  EXPECT_FALSE(camera.Project(ray).valid);
  const Projection p = extended.Project(ray);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.uv_px.x(), narrow.cx_px + narrow.fx_px * theta, 1e-9);
  EXPECT_NEAR(p.uv_px.y(), narrow.cy_px, 1e-9);
  const auto back = extended.Unproject(p.uv_px);
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR((*back - ray).norm(), 0.0, 1e-12);
  EXPECT_FALSE(camera.Unproject(p.uv_px).has_value());
  // inside the field of view both agree
  const Eigen::Vector3d inside(0.3, -0.2, 0.9);
  EXPECT_NEAR((camera.Project(inside).uv_px - extended.Project(inside).uv_px).norm(), 0.0, 1e-12);
}

TEST(CameraModelTest, WidestFieldOfViewStopsWhereTheModelStopsBeingOneToOne) {
  // Kannala-Brandt with k1 = -0.1: r'(theta) = 1 - 0.3 theta^2 vanishes at theta = 1 / sqrt(0.3)
  CameraIntrinsics kb = DefaultFisheye(1024, 1024, 120.0);
  kb.model = ModelType::kKannalaBrandt;
  kb.kb = {-0.1, 0.0, 0.0, 0.0};
  const double limit_deg = 180.0 / kPi / std::sqrt(0.3);  // 104.6 degrees
  const CameraIntrinsics wide = WidestFieldOfView(kb);
  EXPECT_LT(wide.fov_deg / 2.0, limit_deg);
  EXPECT_GT(wide.fov_deg / 2.0, limit_deg - 0.2);
  // pinhole: up to 89 degrees off the axis; never narrower than the camera's own field of view
  CameraIntrinsics pinhole = DefaultFisheye(640, 480, 90.0);
  pinhole.model = ModelType::kPinhole;
  pinhole.fx_px = pinhole.fy_px = 320.0;
  EXPECT_DOUBLE_EQ(WidestFieldOfView(pinhole).fov_deg, 178.0);
  CameraIntrinsics ds = DefaultFisheye(1024, 1024, 180.0);
  ds.model = ModelType::kDoubleSphere;
  ds.xi = -0.2;
  ds.alpha = 0.6;
  ds.fx_px = ds.fy_px = 300.0;
  const CameraIntrinsics ds_wide = WidestFieldOfView(ds);
  EXPECT_GE(ds_wide.fov_deg, 180.0);
  EXPECT_NO_THROW(ds_wide.ValidateOrThrow());
}

}  // namespace
}  // namespace tgrsim::camera_model
