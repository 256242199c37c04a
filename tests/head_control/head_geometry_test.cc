// Image points and base-frame directions against each other (round trips over the whole image for
// every camera model and several head poses) and against rays rotated by hand.
#include "head_control/head_geometry.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "camera_model/camera_intrinsics.h"

namespace tgrsim::head_control {
namespace {

using camera_model::CameraIntrinsics;
using camera_model::CameraModel;
using camera_model::ModelType;
using camera_model::Projection;

constexpr double kGeoPi = std::numbers::pi;
constexpr double kGeoDeg = kGeoPi / 180.0;

// A camera of each model as the camera model's tests configure them (tests/camera_model/).
CameraIntrinsics GeoCameraOf(ModelType model) {
  CameraIntrinsics in = camera_model::DefaultFisheye(1024, 1024, 180.0);
  in.model = model;
  switch (model) {
    case ModelType::kPinhole:
      in.width_px = 640;
      in.height_px = 480;
      in.fx_px = 400.0;
      in.fy_px = 410.0;
      in.cx_px = 320.5;
      in.cy_px = 239.0;
      in.fov_deg = 120.0;
      break;
    case ModelType::kEquidistant: break;
    case ModelType::kKannalaBrandt:
      in.fov_deg = 200.0;
      in.kb = {-0.02, 0.003, -0.0004, 0.00002};
      in.fx_px = 300.0;
      in.fy_px = 310.0;
      break;
    case ModelType::kDoubleSphere:
      in.xi = -0.2;
      in.alpha = 0.6;
      in.fx_px = 350.0;
      in.fy_px = 350.0;
      break;
  }
  return in;
}

// Every model by its name (a model added to the table is covered here at once), each as configured
// above and again on a wide 1280 x 720 image with the default focal length and centre.
std::vector<CameraIntrinsics> GeoEveryCamera() {
  std::vector<CameraIntrinsics> cameras;
  for (const std::string& name : camera_model::NamesOf(ModelType{}).Names()) {
    const ModelType model = *camera_model::NamesOf(ModelType{}).Find(name);
    cameras.push_back(GeoCameraOf(model));
    CameraIntrinsics wide = GeoCameraOf(model);
    wide.width_px = 1280;
    wide.height_px = 720;
    camera_model::UseDefaultFocalAndCentre(wide);
    cameras.push_back(wide);
  }
  return cameras;
}

Eigen::Vector3d GeoRayOf(const Direction& d) {
  return {std::cos(d.elevation_rad) * std::cos(d.azimuth_rad), std::cos(d.elevation_rad) * std::sin(d.azimuth_rad),
          std::sin(d.elevation_rad)};
}

// A box whose centre is uv.
HeadTrack GeoBoxAround(const Eigen::Vector2d& uv) { return {1, uv.x() - 15.0, uv.y() - 30.0, 30.0, 60.0, 0.9}; }

struct GeoPose {
  double pan_rad;
  double tilt_rad;
};

const std::vector<GeoPose>& GeoPoses() {
  static const std::vector<GeoPose> kPoses = {{0.0, 0.0},
                                              {30.0 * kGeoDeg, 0.0},
                                              {-75.0 * kGeoDeg, 20.0 * kGeoDeg},
                                              {150.0 * kGeoDeg, -30.0 * kGeoDeg},
                                              {-170.0 * kGeoDeg, 35.0 * kGeoDeg}};
  return kPoses;
}

// The requirement: a box centre turned into a direction projects back within 0.5 px, for
// every camera model; box centres on a grid over the whole image (those the model unprojects), in
// several head poses.
TEST(HeadGeometryTest, ABoxCentreTurnedIntoADirectionProjectsBackWithinHalfAPixel) {
  const std::vector<CameraIntrinsics> cameras = GeoEveryCamera();
  ASSERT_EQ(cameras.size(), 2 * camera_model::NamesOf(ModelType{}).Names().size());
  for (const CameraIntrinsics& in : cameras) {
    const CameraModel camera(in);
    const std::string label =
        std::string(camera_model::ModelName(in.model)) + " " + std::to_string(in.width_px) + "x" + std::to_string(in.height_px);
    for (const GeoPose& pose : GeoPoses()) {
      int checked = 0;
      int invalid = 0;
      double worst_px = 0.0;
      double worst_ray_px = 0.0;
      for (int j = 0; j <= 30; ++j) {
        for (int i = 0; i <= 30; ++i) {
          const Eigen::Vector2d uv((in.width_px - 1) * i / 30.0, (in.height_px - 1) * j / 30.0);
          const std::optional<Eigen::Vector3d> ray = PixelRay_R(camera, uv, pose.pan_rad, pose.tilt_rad);
          const std::optional<Direction> d = TrackDirection(camera, GeoBoxAround(uv), pose.pan_rad, pose.tilt_rad);
          ASSERT_EQ(ray.has_value(), d.has_value()) << label << " at " << uv.transpose();
          if (!ray) continue;
          EXPECT_NEAR(ray->norm(), 1.0, 1e-9);
          const Projection back = ProjectRay_R(camera, GeoRayOf(*d), pose.pan_rad, pose.tilt_rad);
          const Projection back_ray = ProjectRay_R(camera, *ray, pose.pan_rad, pose.tilt_rad);
          if (!back.valid || !back_ray.valid) {
            ++invalid;
            ADD_FAILURE() << label << " pan " << pose.pan_rad << " tilt " << pose.tilt_rad << ": pixel " << uv.transpose()
                          << " unprojects, but its direction does not project";
            continue;
          }
          worst_px = std::max(worst_px, (back.uv_px - uv).norm());
          worst_ray_px = std::max(worst_ray_px, (back_ray.uv_px - uv).norm());
          ++checked;
        }
      }
      EXPECT_GT(checked, 300) << label;  // most of the 961 grid points lie in the field of view
      EXPECT_EQ(invalid, 0) << label;
      EXPECT_LT(worst_px, 0.5) << label << " pan " << pose.pan_rad << " tilt " << pose.tilt_rad;
      EXPECT_LT(worst_ray_px, 0.5) << label << " pan " << pose.pan_rad << " tilt " << pose.tilt_rad;
    }
  }
}

// By hand on the default 180-degree equidistant fisheye (f = 512 / (pi / 2) px, centre (511.5,
// 511.5)), where a pixel r = f theta from the centre is a ray theta off the optical axis:
// - the principal point looks along the head's +x; R = Rz(pan) Ry(tilt): with pan 30 deg, tilt 0
//   that is azimuth 30 deg, elevation 0; Ry(+10 deg) turns +x to (cos 10, 0, -sin 10): elevation
//   -10 deg (positive tilt looks down), azimuth still 30 deg;
// - a pixel f * 20 deg right of the centre is C = (sin 20, 0, cos 20), in the head (cos 20,
//   -sin 20, 0): 20 deg to the right, azimuth pan - 20 deg; f * 15 deg below the centre is H =
//   (cos 15, 0, -sin 15): elevation -15 deg;
// - right of the centre with tilt 10 deg: Ry(10 deg) (cos 20, -sin 20, 0) = (cos 10 cos 20,
//   -sin 20, -sin 10 cos 20): azimuth pan + atan2(-sin 20, cos 10 cos 20), elevation
//   asin(-sin 10 cos 20).
TEST(HeadGeometryTest, KnownRaysByHand) {
  const CameraIntrinsics in = camera_model::DefaultFisheye();
  const CameraModel camera(in);
  const double f = in.fx_px;
  const Eigen::Vector2d centre(in.cx_px, in.cy_px);
  const double pan = 30.0 * kGeoDeg;
  auto direction = [&](const Eigen::Vector2d& uv, double tilt) {
    const std::optional<Direction> d = TrackDirection(camera, GeoBoxAround(uv), pan, tilt);
    EXPECT_TRUE(d.has_value()) << uv.transpose();
    return d.value_or(Direction{});
  };
  const Direction ahead = direction(centre, 0.0);
  EXPECT_NEAR(ahead.azimuth_rad, 30.0 * kGeoDeg, 1e-12);
  EXPECT_NEAR(ahead.elevation_rad, 0.0, 1e-12);
  const Direction down = direction(centre, 10.0 * kGeoDeg);
  EXPECT_NEAR(down.azimuth_rad, 30.0 * kGeoDeg, 1e-12);
  EXPECT_NEAR(down.elevation_rad, -10.0 * kGeoDeg, 1e-12);
  const Direction up = direction(centre, -10.0 * kGeoDeg);
  EXPECT_NEAR(up.elevation_rad, 10.0 * kGeoDeg, 1e-12);

  const Eigen::Vector2d right = centre + Eigen::Vector2d(f * 20.0 * kGeoDeg, 0.0);
  const Direction to_right = direction(right, 0.0);
  EXPECT_LT(WrapAngle(to_right.azimuth_rad - pan), 0.0);
  EXPECT_NEAR(to_right.azimuth_rad, 10.0 * kGeoDeg, 1e-9);
  EXPECT_NEAR(to_right.elevation_rad, 0.0, 1e-9);
  const Direction to_left = direction(centre - Eigen::Vector2d(f * 20.0 * kGeoDeg, 0.0), 0.0);
  EXPECT_NEAR(to_left.azimuth_rad, 50.0 * kGeoDeg, 1e-9);
  const Direction below = direction(centre + Eigen::Vector2d(0.0, f * 15.0 * kGeoDeg), 0.0);
  EXPECT_NEAR(below.azimuth_rad, 30.0 * kGeoDeg, 1e-9);
  EXPECT_NEAR(below.elevation_rad, -15.0 * kGeoDeg, 1e-9);

  const double c10 = std::cos(10.0 * kGeoDeg), s10 = std::sin(10.0 * kGeoDeg);
  const double c20 = std::cos(20.0 * kGeoDeg), s20 = std::sin(20.0 * kGeoDeg);
  const Direction right_down = direction(right, 10.0 * kGeoDeg);
  EXPECT_NEAR(right_down.azimuth_rad, pan + std::atan2(-s20, c10 * c20), 1e-9);
  EXPECT_NEAR(right_down.elevation_rad, std::asin(-s10 * c20), 1e-9);

  // the same rays the other way: the direction pan - 20 deg, level, lands f * 20 deg right of the centre
  const Projection p = ProjectRay_R(camera, GeoRayOf({10.0 * kGeoDeg, 0.0}), pan, 0.0);
  ASSERT_TRUE(p.valid);
  EXPECT_NEAR(p.uv_px.x(), right.x(), 1e-9);
  EXPECT_NEAR(p.uv_px.y(), right.y(), 1e-9);
  // straight up with the head level: 90 deg above the axis, the top of the image circle
  const Projection top = ProjectRay_R(camera, Eigen::Vector3d(0.0, 0.0, 1.0), 0.0, 0.0);
  ASSERT_TRUE(top.valid);
  EXPECT_NEAR(top.uv_px.x(), centre.x(), 1e-9);
  EXPECT_NEAR(top.uv_px.y(), centre.y() - f * kGeoPi / 2.0, 1e-9);
  // behind the head: outside a 180-degree field of view; the image corner unprojects to nothing
  EXPECT_FALSE(ProjectRay_R(camera, Eigen::Vector3d(-1.0, 0.0, 0.0), 0.0, 0.0).valid);
  EXPECT_TRUE(ProjectRay_R(camera, Eigen::Vector3d(-1.0, 0.0, 0.0), kGeoPi, 0.0).valid);
  EXPECT_FALSE(PixelRay_R(camera, Eigen::Vector2d(0.0, 0.0), 0.0, 0.0).has_value());
  EXPECT_FALSE(TrackDirection(camera, GeoBoxAround(Eigen::Vector2d(5.0, 5.0)), 0.0, 0.0).has_value());
}

TEST(HeadGeometryTest, WrapAngleLandsInMinusPiToPi) {
  EXPECT_EQ(WrapAngle(0.0), 0.0);
  EXPECT_EQ(WrapAngle(1.0), 1.0);
  EXPECT_EQ(WrapAngle(-1.0), -1.0);
  EXPECT_EQ(WrapAngle(kGeoPi), kGeoPi);
  EXPECT_EQ(WrapAngle(-kGeoPi), kGeoPi);  // (-pi, pi]: -pi itself becomes pi
  EXPECT_NEAR(WrapAngle(2.0 * kGeoPi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(WrapAngle(-2.0 * kGeoPi - 0.1), -0.1, 1e-12);
  EXPECT_NEAR(WrapAngle(7.0), 7.0 - 2.0 * kGeoPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-7.0), -7.0 + 2.0 * kGeoPi, 1e-12);
  EXPECT_NEAR(WrapAngle(100.0), 100.0 - 32.0 * kGeoPi, 1e-12);
  EXPECT_NEAR(std::fabs(WrapAngle(3.0 * kGeoPi)), kGeoPi, 1e-12);
  EXPECT_NEAR(WrapAngle(350.0 * kGeoDeg), -10.0 * kGeoDeg, 1e-12);
  // any angle: inside (-pi, pi] and a whole number of turns from where it started
  for (int k = -2000; k <= 2000; ++k) {
    const double angle = k * 0.0137 - 0.003 * k * std::fabs(static_cast<double>(k)) / 100.0;
    const double wrapped = WrapAngle(angle);
    EXPECT_GT(wrapped, -kGeoPi) << angle;
    EXPECT_LE(wrapped, kGeoPi) << angle;
    const double turns = (angle - wrapped) / (2.0 * kGeoPi);
    EXPECT_NEAR(turns, std::round(turns), 1e-9) << angle;
  }
}

}  // namespace
}  // namespace tgrsim::head_control
