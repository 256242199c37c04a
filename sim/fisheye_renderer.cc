#include "sim/fisheye_renderer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"
#include "sim/frames.h"
#include "sim/mujoco_guard.h"
#include "sim/osmesa_context.h"

namespace tgrsim::sim {
namespace {

using camera_model::FaceViewport;

constexpr int kMinFaceSizePx = 16;
constexpr int kMaxFaceSizePx = 2048;   // the 3W x 2W atlas stays within llvmpipe's 8192 buffer limit
constexpr int kMinSceneGeoms = 1000;   // mjvScene capacity at least, and room for decor beyond the model's geoms
constexpr float kOutsideMap = -10.0f;  // remap coordinate that samples only the black border
constexpr double kFarDepth = 1.0;      // depth-buffer value where nothing was drawn

// Sets both eyes of the scene camera to a view from p_WC along the face frame R_WF.
void SetGlCamera(mjvScene& scene, const Eigen::Vector3d& p_WC, const Eigen::Matrix3d& R_WF, double near_m, double far_m,
                 double center, double bottom, double top) {
  // the GL camera looks along -Gz with +Gy up: forward = +Fz, up = -Fy
  const Eigen::Matrix3d R_WG = R_WF * OpticalToGlRotation().transpose();
  for (mjvGLCamera& eye : scene.camera) {
    for (int k = 0; k < 3; ++k) {
      eye.pos[k] = static_cast<float>(p_WC[k]);
      eye.forward[k] = static_cast<float>(-R_WG(k, 2));
      eye.up[k] = static_cast<float>(R_WG(k, 1));
    }
    eye.frustum_near = static_cast<float>(near_m);
    eye.frustum_far = static_cast<float>(far_m);
    eye.frustum_center = static_cast<float>(center);
    eye.frustum_bottom = static_cast<float>(bottom);
    eye.frustum_top = static_cast<float>(top);
  }
}

// The frustum of one cube-face viewport as the GL camera of SetGlCamera sees it, in face
// coordinates (a, b) = (x / z, y / z) of the face frame F (+z forward, +y down).
struct FaceFrustum {
  double a_min, a_max, b_min, b_max;  // side planes
  double near_m, far_m;
};

FaceFrustum FrustumOf(const FaceViewport& vp, double near_m, double far_m) {
  // MuJoCo widens the frustum horizontally to the viewport's aspect ratio about frustum_center
  const double half_b = 0.5 * (vp.b_max - vp.b_min);
  const double half_a = half_b * static_cast<double>(vp.width_px) / static_cast<double>(vp.height_px);
  const double centre_a = 0.5 * (vp.a_min + vp.a_max);
  return {centre_a - half_a, centre_a + half_a, vp.b_min, vp.b_max, near_m, far_m};
}

// True when a sphere (centre p_F in the face frame, radius r) lies wholly outside the frustum: then
// no fragment of what it bounds falls into the viewport. Conservative: corners count as inside.
bool SphereOutside(const FaceFrustum& f, const Eigen::Vector3d& p_F, double r) {
  if (p_F.z() + r < f.near_m || p_F.z() - r > f.far_m) return true;
  // side plane x = a z, outward normal (1, 0, -a) / |.| for the a_max side, its negation for a_min
  const auto beyond = [r](double along, double z, double slope, double sign) {
    return sign * (along - slope * z) > r * std::sqrt(1.0 + slope * slope);
  };
  return beyond(p_F.x(), p_F.z(), f.a_max, 1.0) || beyond(p_F.x(), p_F.z(), f.a_min, -1.0) ||
         beyond(p_F.y(), p_F.z(), f.b_max, 1.0) || beyond(p_F.y(), p_F.z(), f.b_min, -1.0);
}

// Bounding spheres grow by this much before the test, so that float rounding in MuJoCo's geom
// poses can never cull a geom that touches a face.
constexpr double kCullMarginM = 1e-3;
constexpr double kCullMarginRelative = 1e-3;

}  // namespace

void RendererConfig::ValidateOrThrow() const {
  if (face_size_px < kMinFaceSizePx || face_size_px > kMaxFaceSizePx || face_size_px % 2 != 0) {
    throw FieldError(face_size_px, "renderer.face_size_px must be even and within " + std::to_string(kMinFaceSizePx) + ".." +
                     std::to_string(kMaxFaceSizePx) + ", got " + std::to_string(face_size_px));
  }
  if (!(headlight_ambient >= 0.0f && headlight_ambient <= 1.0f)) {
    throw FieldError(headlight_ambient, "renderer.headlight_ambient must lie in [0, 1], got " + ShortestText(headlight_ambient));
  }
  if (!(znear_m > 0.0) || !std::isfinite(znear_m)) {
    throw FieldError(znear_m, "renderer.znear_m must be positive, got " + ShortestText(znear_m));
  }
}

struct FisheyeRenderer::Impl {
  Impl(mjModel& m, const camera_model::CameraIntrinsics& intrinsics, const RendererConfig& c)
      : model(&m), config(c), camera(intrinsics) {
    config.ValidateOrThrow();
    lut = camera_model::BuildCubeMapLut(camera, config.face_size_px);
    atlas_width = lut.layout.width_px;
    atlas_height = lut.layout.height_px;

    // the off-screen buffer holds the atlas, or a pinhole image as large as the fisheye output
    m.vis.global.offwidth = std::max(atlas_width, intrinsics.width_px);
    m.vis.global.offheight = std::max(atlas_height, intrinsics.height_px);
    m.vis.quality.offsamples = 0;  // MSAA doubles render time and would blend ids
    for (int k = 0; k < 3; ++k) {
      m.vis.headlight.ambient[k] = config.headlight_ambient;
      m.vis.headlight.diffuse[k] = 0.0f;
      m.vis.headlight.specular[k] = 0.0f;
    }
    if (!(m.stat.extent > 0.0) || !std::isfinite(m.stat.extent)) {
      throw InputError("model: <statistic extent> must be positive, got " + ShortestText(m.stat.extent));
    }
    near_m = config.znear_m;
    m.vis.map.znear = static_cast<float>(config.znear_m / m.stat.extent);
    far_m = static_cast<double>(m.vis.map.zfar) * m.stat.extent;
    if (!(far_m > near_m) || !std::isfinite(far_m)) {
      throw InputError("model: far clip <map zfar> x extent = " + ShortestText(far_m) + " m must exceed the near clip " +
                       ShortestText(near_m) + " m");
    }

    mjv_defaultOption(&option);
    mjv_defaultCamera(&free_camera);
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
    const int max_geoms = std::max(kMinSceneGeoms, 2 * m.ngeom + kMinSceneGeoms);
    try {
      GuardMujoco("mjv_makeScene", [&] { mjv_makeScene(model, &scene, max_geoms); });
      GuardMujoco("mjr_makeContext", [&] {
        mjr_makeContext(model, &context, mjFONTSCALE_100);
        mjr_setBuffer(mjFB_OFFSCREEN, &context);
      });
      if (context.currentBuffer != mjFB_OFFSCREEN) throw MujocoError("MuJoCo: off-screen buffer not available");
      face_geoms.resize(lut.layout.viewports.size());
      for (std::vector<mjvGeom>& kept : face_geoms) kept.reserve(static_cast<size_t>(scene.maxgeom));
    } catch (...) {
      // the destructor does not run for a constructor that throws
      mjr_freeContext(&context);
      mjv_freeScene(&scene);
      throw;
    }

    // look-up tables in OpenGL's bottom-up row order, so the read buffer needs no flip
    map_x = cv::Mat(lut.height_px, lut.width_px, CV_32FC1);
    map_y = cv::Mat(lut.height_px, lut.width_px, CV_32FC1);
    nearest.resize(lut.nearest.size());
    for (size_t p = 0; p < lut.nearest.size(); ++p) {
      const bool valid = lut.viewport[p] >= 0;
      map_x.ptr<float>()[p] = valid ? lut.map_x[p] : kOutsideMap;
      map_y.ptr<float>()[p] = valid ? static_cast<float>(atlas_height - 1) - lut.map_y[p] : kOutsideMap;
      if (valid) {
        const int x = lut.nearest[p] % atlas_width;
        const int y = lut.nearest[p] / atlas_width;
        nearest[p] = (atlas_height - 1 - y) * atlas_width + x;  // < 2^31: the atlas is at most 6144 x 4096
      } else {
        nearest[p] = -1;
      }
    }
    atlas_rgb.resize(static_cast<size_t>(atlas_width) * atlas_height * 3);
    atlas_depth.resize(static_cast<size_t>(atlas_width) * atlas_height);
    atlas_ids.resize(static_cast<size_t>(atlas_width) * atlas_height * 3);
  }

  ~Impl() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }

  // After a scene update: each viewport's share of scene.geoms (in the scene's order, each keeping
  // its segid, so ids decode through the full list), for both passes of the frame. Without culling
  // (or with shadows: a geom outside a face can cast a shadow into it) every face draws every geom.
  void CullFaces(const Eigen::Isometry3d& X_WC) {
    draw_counts = {};
    cull_active = config.cull_per_face && !config.shadows;
    if (!cull_active) return;
    const Eigen::Matrix3d R_WC = X_WC.rotation();
    for (size_t f = 0; f < lut.layout.viewports.size(); ++f) {
      const FaceViewport& vp = lut.layout.viewports[f];
      const FaceFrustum frustum = FrustumOf(vp, near_m, far_m);
      const Eigen::Matrix3d R_FW = (R_WC * camera_model::FaceRotation(vp.face)).transpose();
      std::vector<mjvGeom>& kept = face_geoms[f];
      kept.clear();
      for (int k = 0; k < scene.ngeom; ++k) {
        const mjvGeom& geom = scene.geoms[k];
        if (geom.modelrbound > 0.0f) {  // 0: a plane or a decor geom, drawn everywhere
          const Eigen::Vector3d p_WG(geom.pos[0], geom.pos[1], geom.pos[2]);
          const double r = geom.modelrbound * (1.0 + kCullMarginRelative) + kCullMarginM;
          if (SphereOutside(frustum, R_FW * (p_WG - X_WC.translation()), r)) continue;
        }
        kept.push_back(geom);
      }
    }
  }

  // Renders every viewport of the atlas with the current scene flags, each with its CullFaces share.
  void RenderFaces(const Eigen::Isometry3d& X_WC) {
    const Eigen::Matrix3d R_WC = X_WC.rotation();
    mjvGeom* const all_geoms = scene.geoms;
    const int all_count = scene.ngeom;
    for (size_t f = 0; f < lut.layout.viewports.size(); ++f) {
      const FaceViewport& vp = lut.layout.viewports[f];
      const Eigen::Matrix3d R_WF = R_WC * camera_model::FaceRotation(vp.face);
      // face coordinates (a, b) at the near plane; GL's +y is -b
      SetGlCamera(scene, X_WC.translation(), R_WF, near_m, far_m, 0.5 * (vp.a_min + vp.a_max) * near_m, -vp.b_max * near_m,
                  -vp.b_min * near_m);
      const mjrRect rect{vp.x_px, atlas_height - vp.y_px - vp.height_px, vp.width_px, vp.height_px};
      if (cull_active) {
        scene.geoms = face_geoms[f].data();
        scene.ngeom = static_cast<int>(face_geoms[f].size());
      }
      draw_counts.all += all_count;
      draw_counts.drawn += scene.ngeom;
      try {
        GuardMujoco("mjr_render", [&] { mjr_render(rect, &scene, &context); });
      } catch (...) {
        scene.geoms = all_geoms;
        scene.ngeom = all_count;
        throw;
      }
      scene.geoms = all_geoms;
      scene.ngeom = all_count;
    }
  }

  // One scene update; a full geom buffer would silently drop geoms, so it is an error.
  void UpdateScene(mjData& data) {
    GuardMujoco("mjv_updateScene", [&] { mjv_updateScene(model, &data, &option, nullptr, &free_camera, mjCAT_ALL, &scene); });
    if (scene.ngeom >= scene.maxgeom) {
      throw MujocoError("renderer: the scene needs more than " + std::to_string(scene.maxgeom) + " visual geoms");
    }
  }

  void SetSegmentation(bool on) {
    scene.flags[mjRND_SEGMENT] = on ? 1 : 0;
    scene.flags[mjRND_IDCOLOR] = on ? 1 : 0;
    scene.flags[mjRND_SHADOW] = !on && config.shadows ? 1 : 0;
  }

  mjModel* model;
  RendererConfig config;
  camera_model::CameraModel camera;
  camera_model::CubeMapLut lut;
  int atlas_width{0};
  int atlas_height{0};
  double near_m{0.0};  // near clip plane (m)
  double far_m{0.0};   // far clip plane (m)
  OsMesaContext gl;    // must be current before mjr_makeContext
  mjvOption option{};
  mjvCamera free_camera{};
  mjvScene scene{};
  mjrContext context{};
  cv::Mat map_x;
  cv::Mat map_y;
  std::vector<int> nearest;
  std::vector<unsigned char> atlas_rgb;
  std::vector<float> atlas_depth;
  std::vector<unsigned char> atlas_ids;
  std::vector<std::vector<mjvGeom>> face_geoms;  // per viewport: its share of scene.geoms (CullFaces)
  bool cull_active{false};                        // whether this frame's faces draw their shares
  DrawCounts draw_counts;
};

FisheyeRenderer::FisheyeRenderer(mjModel& model, const camera_model::CameraIntrinsics& intrinsics, const RendererConfig& config)
    : impl_(std::make_unique<Impl>(model, intrinsics, config)) {}

FisheyeRenderer::~FisheyeRenderer() = default;

FisheyeRenderer::DrawCounts FisheyeRenderer::last_draw_counts() const { return impl_->draw_counts; }
void FisheyeRenderer::SetCullPerFace(bool on) { impl_->config.cull_per_face = on; }
const camera_model::CameraModel& FisheyeRenderer::camera() const { return impl_->camera; }
const camera_model::CubeMapLut& FisheyeRenderer::lut() const { return impl_->lut; }

FisheyeImages FisheyeRenderer::Render(mjData& data, const Eigen::Isometry3d& X_WC, const RenderOutputs& outputs) {
  FisheyeImages images;
  RenderInto(data, X_WC, outputs, images);
  return images;
}

void FisheyeRenderer::RenderInto(mjData& data, const Eigen::Isometry3d& X_WC, const RenderOutputs& outputs,
                                 FisheyeImages& images) {
  Impl& s = *impl_;
  const mjrRect atlas{0, 0, s.atlas_width, s.atlas_height};
  s.UpdateScene(data);
  s.CullFaces(X_WC);
  // the segmentation pass draws the same depth as the colour pass: range comes from whichever runs
  const bool range_from_segmentation = outputs.instance;
  if (outputs.color || (outputs.range && !range_from_segmentation)) {
    s.SetSegmentation(false);
    s.RenderFaces(X_WC);
    const bool depth = outputs.range && !range_from_segmentation;
    GuardMujoco("mjr_readPixels", [&] {
      mjr_readPixels(outputs.color ? s.atlas_rgb.data() : nullptr, depth ? s.atlas_depth.data() : nullptr, atlas, &s.context);
    });
  }
  if (outputs.instance) {
    s.SetSegmentation(true);
    s.RenderFaces(X_WC);
    GuardMujoco("mjr_readPixels",
                [&] { mjr_readPixels(s.atlas_ids.data(), outputs.range ? s.atlas_depth.data() : nullptr, atlas, &s.context); });
    s.SetSegmentation(false);
  }

  const int width = s.lut.width_px;
  const int height = s.lut.height_px;
  if (outputs.color) {
    const cv::Mat atlas_rgb(s.atlas_height, s.atlas_width, CV_8UC3, s.atlas_rgb.data());
    cv::remap(atlas_rgb, images.color_rgb, s.map_x, s.map_y, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  }
  // create() keeps buffers of the right size and type: no page faults on every frame
  if (!outputs.color) images.color_rgb.release();
  if (outputs.range) {
    images.range_m.create(height, width, CV_32FC1);
  } else {
    images.range_m.release();
  }
  if (outputs.instance) {
    images.geom_id.create(height, width, CV_32SC1);
    if (outputs.body_ids) {
      images.body_id.create(height, width, CV_32SC1);
    } else {
      images.body_id.release();
    }
  } else {
    images.geom_id.release();
    images.body_id.release();
  }
  if (outputs.range || outputs.instance) {
    // MuJoCo 2.2.2 keeps standard (not reversed) depth: z = n f / (f - d (f - n))
    const float nf = static_cast<float>(s.near_m * s.far_m);
    const float f = static_cast<float>(s.far_m);
    const float f_minus_n = static_cast<float>(s.far_m - s.near_m);
    const int num_scene_geoms = s.scene.ngeom;
    // nearest sampling: never blend depths or ids across a surface or a face border
    cv::parallel_for_(cv::Range(0, height), [&](const cv::Range& rows) {
      for (int v = rows.start; v < rows.end; ++v) {
        for (int u = 0; u < width; ++u) {
          const size_t p = static_cast<size_t>(v) * width + u;
          const int texel = s.nearest[p];
          if (outputs.range) {
            float range = 0.0f;
            if (texel >= 0) {
              const float d = s.atlas_depth[static_cast<size_t>(texel)];
              if (d < kFarDepth) range = nf / (f - d * f_minus_n) * s.lut.inv_cos[p];
            }
            images.range_m.ptr<float>()[p] = range;
          }
          if (outputs.instance) {
            int geom = -1;
            if (texel >= 0) {
              const unsigned char* rgb = &s.atlas_ids[static_cast<size_t>(texel) * 3];
              const int id = rgb[0] + 256 * rgb[1] + 65536 * rgb[2];  // segid + 1; 0 is background
              if (id > 0 && id <= num_scene_geoms && s.scene.geoms[id - 1].objtype == mjOBJ_GEOM) {
                geom = s.scene.geoms[id - 1].objid;
              }
            }
            images.geom_id.ptr<int>()[p] = geom;
            if (outputs.body_ids) images.body_id.ptr<int>()[p] = geom >= 0 ? s.model->geom_bodyid[geom] : -1;
          }
        }
      }
    });
  }
}

cv::Mat FisheyeRenderer::RenderPinhole(mjData& data, const Eigen::Isometry3d& X_WC, double fovy_deg, int width_px,
                                       int height_px) {
  Impl& s = *impl_;
  if (width_px < 1 || height_px < 1 || width_px > s.model->vis.global.offwidth || height_px > s.model->vis.global.offheight) {
    throw InputError("renderer: pinhole size " + std::to_string(width_px) + " x " + std::to_string(height_px) +
                     " does not fit the off-screen buffer");
  }
  if (!(fovy_deg > 0.0 && fovy_deg < 180.0)) {
    throw InputError("renderer: pinhole fovy_deg must lie in (0, 180), got " + ShortestText(fovy_deg));
  }
  s.UpdateScene(data);
  s.SetSegmentation(false);
  const double top = s.near_m * std::tan(0.5 * fovy_deg * std::numbers::pi / 180.0);
  SetGlCamera(s.scene, X_WC.translation(), X_WC.rotation(), s.near_m, s.far_m, 0.0, -top, top);
  const mjrRect rect{0, 0, width_px, height_px};
  cv::Mat bottom_up(height_px, width_px, CV_8UC3);
  GuardMujoco("mjr_render", [&] { mjr_render(rect, &s.scene, &s.context); });
  GuardMujoco("mjr_readPixels", [&] { mjr_readPixels(bottom_up.data, nullptr, rect, &s.context); });
  cv::Mat image;
  cv::flip(bottom_up, image, 0);
  return image;
}

}  // namespace tgrsim::sim
