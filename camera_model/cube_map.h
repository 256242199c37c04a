#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "camera_model/camera_model.h"

namespace tgrsim::camera_model {

// Widest field of view the cube map covers (deg): beyond it the back face would be needed past its
// edges.
inline constexpr double kMaxCubeMapFovDeg = 270.0;

// The six faces of a cube map around the optical frame C.
enum class CubeFace { kFront, kRight, kLeft, kDown, kUp, kBack };  // +Cz, +Cx, -Cx, +Cy, -Cy, -Cz

// Rotation R_CF from a face's optical frame F (looks along +Fz, +Fy down) to C.
Eigen::Matrix3d FaceRotation(CubeFace face);

// The part of one face rendered into a viewport of the atlas. Face coordinates (a, b) of a ray r
// are (Fx . r, Fy . r) / (Fz . r) in [-1, 1]; a viewport covers [a_min, a_max] x [b_min, b_max].
struct FaceViewport {
  CubeFace face{CubeFace::kFront};
  int x_px{0};  // left column in the atlas (rows counted from the top)
  int y_px{0};  // top row in the atlas
  int width_px{0};
  int height_px{0};
  double a_min{-1.0}, a_max{1.0}, b_min{-1.0}, b_max{1.0};
};

// The cube faces (or half faces) a field of view needs, packed into one atlas image.
struct CubeAtlasLayout {
  int face_size_px{0};  // W: a whole face is W x W pixels
  int width_px{0};      // atlas size
  int height_px{0};
  std::vector<FaceViewport> viewports;
};

// Returns the atlas for a field of view up to 270 degrees: up to 180, the front face and the four
// inner half faces (2W x 1.5W); beyond, all six whole faces (3W x 2W). face_size_px must be even.
// Throws InputError for a field of view above 270 degrees or a bad face size.
CubeAtlasLayout MakeCubeAtlasLayout(double fov_deg, int face_size_px);

// For every output pixel of a camera model, where to sample the atlas.
struct CubeMapLut {
  CubeAtlasLayout layout;
  int width_px{0};  // output image size
  int height_px{0};
  std::vector<float> map_x;           // atlas column to sample (linear interpolation), -1 outside the fov
  std::vector<float> map_y;           // atlas row (from the top), -1 outside the fov
  std::vector<int> nearest;           // atlas index y * width + x of the nearest texel of the same face, -1 outside
  std::vector<float> inv_cos;         // 1 / (Fz . r): multiplies the face's depth z into range along the ray
  std::vector<signed char> viewport;  // index into layout.viewports, -1 outside the fov
};

// Builds the look-up table: every output pixel is unprojected, given to the face its ray leaves
// through (the largest component), and clamped inside that face's viewport so that sampling never
// bleeds across a face border.
CubeMapLut BuildCubeMapLut(const CameraModel& camera, int face_size_px);

// Returns the ray (in C) through the centre of atlas texel (x, y) of a viewport.
Eigen::Vector3d AtlasRay(const FaceViewport& viewport, double x_px, double y_px);

}  // namespace tgrsim::camera_model
