#include "camera_model/cube_map.h"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "common/input_error.h"

namespace tgrsim::camera_model {
namespace {

constexpr double kHalfFacesMaxFovDeg = 180.0;  // up to here the inner half side faces suffice

int ViewportFor(const CubeAtlasLayout& layout, CubeFace face) {
  for (size_t k = 0; k < layout.viewports.size(); ++k) {
    if (layout.viewports[k].face == face) return static_cast<int>(k);
  }
  return -1;
}

// Calls row(v) for every v in [0, rows), the rows shared out over the machine's cores. Each row of
// the table depends on nothing but its own pixels: the same table on any number of threads.
template <typename Row>
void ForEachRow(int rows, const Row& row) {
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, std::max(rows, 1));
  std::vector<std::thread> helpers;
  helpers.reserve(static_cast<size_t>(threads - 1));
  for (int t = 1; t < threads; ++t) {
    helpers.emplace_back([&row, rows, threads, t] {
      for (int v = t; v < rows; v += threads) row(v);
    });
  }
  for (int v = 0; v < rows; v += threads) row(v);
  for (std::thread& helper : helpers) helper.join();
}

}  // namespace

Eigen::Matrix3d FaceRotation(CubeFace face) {
  // columns: the face's x (right), y (down) and z (forward) axes in C
  Eigen::Matrix3d R_CF;
  switch (face) {
    case CubeFace::kFront: R_CF << 1, 0, 0, 0, 1, 0, 0, 0, 1; break;
    case CubeFace::kRight:  // looks along +Cx; its right is -Cz
      R_CF << 0, 0, 1, 0, 1, 0, -1, 0, 0;
      break;
    case CubeFace::kLeft:  // looks along -Cx; its right is +Cz
      R_CF << 0, 0, -1, 0, 1, 0, 1, 0, 0;
      break;
    case CubeFace::kDown:  // looks along +Cy; its down is -Cz
      R_CF << 1, 0, 0, 0, 0, 1, 0, -1, 0;
      break;
    case CubeFace::kUp:  // looks along -Cy; its down is +Cz
      R_CF << 1, 0, 0, 0, 0, -1, 0, 1, 0;
      break;
    case CubeFace::kBack:  // looks along -Cz; its right is -Cx
      R_CF << -1, 0, 0, 0, 1, 0, 0, 0, -1;
      break;
  }
  return R_CF;
}

CubeAtlasLayout MakeCubeAtlasLayout(double fov_deg, int face_size_px) {
  if (!(fov_deg > 0.0) || fov_deg > kMaxCubeMapFovDeg) {
    throw InputError("camera: fov_deg " + ShortestText(fov_deg) + " is beyond what the cube-map renderer covers (" +
                     std::to_string(static_cast<int>(kMaxCubeMapFovDeg)) + ")");
  }
  if (face_size_px < 2 || face_size_px % 2 != 0) {
    throw InputError("renderer: face_size_px must be even and at least 2, got " + std::to_string(face_size_px));
  }
  const int w = face_size_px;
  const int half = w / 2;
  CubeAtlasLayout layout;
  layout.face_size_px = w;
  if (fov_deg <= kHalfFacesMaxFovDeg) {
    // rays with Cz >= 0 leave a side face through its half next to the front face
    layout.width_px = 2 * w;
    layout.height_px = w + half;
    layout.viewports = {
        {CubeFace::kLeft, 0, 0, half, w, 0.0, 1.0, -1.0, 1.0},          {CubeFace::kFront, half, 0, w, w, -1.0, 1.0, -1.0, 1.0},
        {CubeFace::kRight, half + w, 0, half, w, -1.0, 0.0, -1.0, 1.0}, {CubeFace::kUp, 0, w, w, half, -1.0, 1.0, 0.0, 1.0},
        {CubeFace::kDown, w, w, w, half, -1.0, 1.0, -1.0, 0.0},
    };
  } else {
    layout.width_px = 3 * w;
    layout.height_px = 2 * w;
    layout.viewports = {
        {CubeFace::kLeft, 0, 0, w, w}, {CubeFace::kFront, w, 0, w, w}, {CubeFace::kRight, 2 * w, 0, w, w},
        {CubeFace::kUp, 0, w, w, w},   {CubeFace::kDown, w, w, w, w},  {CubeFace::kBack, 2 * w, w, w, w},
    };
  }
  return layout;
}

Eigen::Vector3d AtlasRay(const FaceViewport& viewport, double x_px, double y_px) {
  const double a = viewport.a_min + (x_px - viewport.x_px + 0.5) / viewport.width_px * (viewport.a_max - viewport.a_min);
  const double b = viewport.b_min + (y_px - viewport.y_px + 0.5) / viewport.height_px * (viewport.b_max - viewport.b_min);
  return (FaceRotation(viewport.face) * Eigen::Vector3d(a, b, 1.0)).normalized();
}

CubeMapLut BuildCubeMapLut(const CameraModel& camera, int face_size_px) {
  const CameraIntrinsics& in = camera.intrinsics();
  CubeMapLut lut;
  lut.layout = MakeCubeAtlasLayout(in.fov_deg, face_size_px);
  lut.width_px = in.width_px;
  lut.height_px = in.height_px;
  const size_t size = static_cast<size_t>(in.width_px) * static_cast<size_t>(in.height_px);
  lut.map_x.assign(size, -1.0f);
  lut.map_y.assign(size, -1.0f);
  lut.nearest.assign(size, -1);
  lut.inv_cos.assign(size, 0.0f);
  lut.viewport.assign(size, -1);

  std::array<int, 6> viewport_of{};
  std::array<Eigen::Matrix3d, 6> R_FC{};
  for (int f = 0; f < 6; ++f) {
    viewport_of[static_cast<size_t>(f)] = ViewportFor(lut.layout, static_cast<CubeFace>(f));
    R_FC[static_cast<size_t>(f)] = FaceRotation(static_cast<CubeFace>(f)).transpose();
  }
  ForEachRow(in.height_px, [&](int v) {
    for (int u = 0; u < in.width_px; ++u) {
      const auto ray = camera.Unproject(Eigen::Vector2d(u, v));
      if (!ray) continue;
      // the face the ray leaves through: its largest component
      int face = 0;
      Eigen::Index axis = 0;
      ray->cwiseAbs().maxCoeff(&axis);
      const double component = (*ray)[axis];
      if (axis == 2) face = component > 0 ? static_cast<int>(CubeFace::kFront) : static_cast<int>(CubeFace::kBack);
      if (axis == 0) face = component > 0 ? static_cast<int>(CubeFace::kRight) : static_cast<int>(CubeFace::kLeft);
      if (axis == 1) face = component > 0 ? static_cast<int>(CubeFace::kDown) : static_cast<int>(CubeFace::kUp);
      int index = viewport_of[static_cast<size_t>(face)];
      if (index < 0) continue;  // beyond the faces this layout renders (cannot happen inside its fov)
      const FaceViewport& vp = lut.layout.viewports[static_cast<size_t>(index)];
      const Eigen::Vector3d r_F = R_FC[static_cast<size_t>(face)] * *ray;
      const double a = r_F.x() / r_F.z();
      const double b = r_F.y() / r_F.z();
      // texel coordinates, pixel centres at integers, clamped inside the viewport
      double x = vp.x_px + (a - vp.a_min) / (vp.a_max - vp.a_min) * vp.width_px - 0.5;
      double y = vp.y_px + (b - vp.b_min) / (vp.b_max - vp.b_min) * vp.height_px - 0.5;
      x = std::clamp(x, static_cast<double>(vp.x_px), static_cast<double>(vp.x_px + vp.width_px - 1));
      y = std::clamp(y, static_cast<double>(vp.y_px), static_cast<double>(vp.y_px + vp.height_px - 1));
      const size_t pixel = static_cast<size_t>(v) * static_cast<size_t>(in.width_px) + static_cast<size_t>(u);
      lut.map_x[pixel] = static_cast<float>(x);
      lut.map_y[pixel] = static_cast<float>(y);
      const int nx = static_cast<int>(std::lround(x));
      const int ny = static_cast<int>(std::lround(y));
      lut.nearest[pixel] = ny * lut.layout.width_px + nx;
      lut.inv_cos[pixel] = static_cast<float>(1.0 / r_F.z());
      lut.viewport[pixel] = static_cast<signed char>(index);
    }
  });
  return lut;
}

}  // namespace tgrsim::camera_model
