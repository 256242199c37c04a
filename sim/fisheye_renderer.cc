#include "sim/fisheye_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <future>
#include <numbers>
#include <utility>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "common/input_error.h"
#include "common/ordered_worker.h"
#include "sim/atlas_remap.h"
#include "sim/frames.h"
#include "sim/mujoco_guard.h"
#include "sim/offscreen_read.h"
#include "sim/osmesa_context.h"
#include "sim/plane_blocks.h"
#include "sim/segment_draw.h"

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

double CullRadius(const mjvGeom& geom) { return geom.modelrbound * (1.0 + kCullMarginRelative) + kCullMarginM; }

// A sphere's image is grown by this many pixels on every side: a pixel whose centre its surface
// covers lies within half a pixel of the exact bound, and float rounding stays far below that.
constexpr int kRegionMarginPx = 2;

// Half-open pixel ranges of a face viewport: columns from its left, rows from its bottom (GL's order).
struct ViewportPixels {
  int col_begin{0};
  int col_end{0};
  int row_begin{0};
  int row_end{0};

  bool Empty() const { return col_begin >= col_end || row_begin >= row_end; }
  void Add(const ViewportPixels& other) {
    if (other.Empty()) return;
    if (Empty()) {
      *this = other;
      return;
    }
    col_begin = std::min(col_begin, other.col_begin);
    col_end = std::max(col_end, other.col_end);
    row_begin = std::min(row_begin, other.row_begin);
    row_end = std::max(row_end, other.row_end);
  }
};

int ClampedIndex(double value, int lo, int hi) {
  return static_cast<int>(std::clamp(value, static_cast<double>(lo), static_cast<double>(hi)));
}

// The least and greatest x / z over a ball of radius r centred at (x, z) with z > r: the slopes of
// its two tangents through the eye.
std::pair<double, double> TangentSlopes(double x, double z, double r) {
  const double root = r * std::sqrt(x * x + z * z - r * r);
  const double denominator = z * z - r * r;
  return {(x * z - root) / denominator, (x * z + root) / denominator};
}

// The pixels of a viewport (frustum `f`, width x height) that a sphere (centre p_F in the face frame,
// radius r) can cover, grown by kRegionMarginPx; the whole viewport when the sphere reaches the near
// plane. Pixel column i's centre looks along a = a_min + (i + 0.5) da, row j's (from the bottom)
// along b = b_max - (j + 0.5) db: GL's +y is -b.
ViewportPixels SphereImage(const FaceFrustum& f, int width_px, int height_px, const Eigen::Vector3d& p_F, double r) {
  if (p_F.z() - r <= f.near_m) return {0, width_px, 0, height_px};
  const auto [a_lo, a_hi] = TangentSlopes(p_F.x(), p_F.z(), r);
  const auto [b_lo, b_hi] = TangentSlopes(p_F.y(), p_F.z(), r);
  const double da = (f.a_max - f.a_min) / width_px;
  const double db = (f.b_max - f.b_min) / height_px;
  ViewportPixels box;
  box.col_begin = ClampedIndex(std::floor((a_lo - f.a_min) / da - 0.5) - kRegionMarginPx, 0, width_px);
  box.col_end = ClampedIndex(std::ceil((a_hi - f.a_min) / da - 0.5) + 1 + kRegionMarginPx, 0, width_px);
  box.row_begin = ClampedIndex(std::floor((f.b_max - b_hi) / db - 0.5) - kRegionMarginPx, 0, height_px);
  box.row_end = ClampedIndex(std::ceil((f.b_max - b_lo) / db - 0.5) + 1 + kRegionMarginPx, 0, height_px);
  return box;
}

// The frustum of a part of a viewport.
FaceFrustum SubFrustum(const FaceFrustum& f, int width_px, int height_px, const ViewportPixels& box) {
  const double da = (f.a_max - f.a_min) / width_px;
  const double db = (f.b_max - f.b_min) / height_px;
  return {f.a_min + box.col_begin * da,
          f.a_min + box.col_end * da,
          f.b_max - box.row_end * db,
          f.b_max - box.row_begin * db,
          f.near_m,
          f.far_m};
}

// Milliseconds since `start`; with `finish`, after the GL work queued so far is done.
double MsSince(std::chrono::steady_clock::time_point start, bool finish) {
  if (finish) mjr_finish();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// What the decoder reads and writes for one pass (FisheyeRenderer::Impl::Decode).
struct DecodeTables {
  const uint32_t* depth;         // the atlas's packed depths
  const unsigned char* id_rgba;  // the atlas's id colours, RGBA
  const int* geom_of_segment;    // per id colour: model geom id, -1 for none
  const int* body_of_segment;    // per id colour: model body id, -1 for none
  int num_scene_geoms;
  const int* texel_of;        // per output pixel: its nearest atlas texel
  const uint16_t* column_of;  // that texel's column and bottom-up row
  const uint16_t* row_of;
  const float* inv_cos;  // per output pixel: 1 / cos of its ray's angle to the face's axis
  float nf;              // near * far, far, far - near (m)
  float f;
  float f_minus_n;
  float* range_out;
  int* geom_out;
  int* body_out;
};

// Decodes output pixels [begin, end), each from its nearest texel (in a viewport drawn in part,
// only if that texel lies in the drawn rectangle): depth -> range, id colour -> geom and body id.
// One instance per set of outputs, with the tables in locals, so that the loop keeps them in
// registers and tests no flag per pixel.
template <bool kRange, bool kIds, bool kBody, bool kPartial>
void DecodeSpan(const DecodeTables& tables, size_t begin, size_t end, const mjrRect& drawn) {
  const uint32_t* const __restrict depth = tables.depth;
  const unsigned char* const __restrict id_rgba = tables.id_rgba;
  const int* const __restrict geom_table = tables.geom_of_segment;
  const int* const __restrict body_table = tables.body_of_segment;
  const int* const __restrict texel_of = tables.texel_of;
  const uint16_t* const __restrict column_of = tables.column_of;
  const uint16_t* const __restrict row_of = tables.row_of;
  const float* const __restrict inv_cos = tables.inv_cos;
  float* const __restrict range_out = tables.range_out;
  int* const __restrict geom_out = tables.geom_out;
  int* const __restrict body_out = tables.body_out;
  const float nf = tables.nf;
  const float f = tables.f;
  const float f_minus_n = tables.f_minus_n;
  const int num_scene_geoms = tables.num_scene_geoms;
  const auto left = static_cast<unsigned>(drawn.left);
  const auto bottom = static_cast<unsigned>(drawn.bottom);
  const auto width = static_cast<unsigned>(drawn.width);
  const auto height = static_cast<unsigned>(drawn.height);
  for (size_t p = begin; p < end; ++p) {
    int texel = texel_of[p];
    if constexpr (kPartial) {
      const bool inside = column_of[p] - left < width && row_of[p] - bottom < height;
      if (!inside) texel = -1;
    }
    if constexpr (kRange) {
      float r = 0.0f;
      if (!kPartial || texel >= 0) {
        const float d = DepthOfPacked(depth[texel]);  // what a float read gives, to the bit
        if (d < kFarDepth) r = nf / (f - d * f_minus_n) * inv_cos[p];
      }
      range_out[p] = r;
    }
    if constexpr (kIds) {
      int segment = 0;
      if (!kPartial || texel >= 0) {
        const unsigned char* rgb = id_rgba + static_cast<size_t>(texel) * 4;
        segment = rgb[0] + 256 * rgb[1] + 65536 * rgb[2];
        if (segment > num_scene_geoms) segment = 0;
      }
      geom_out[p] = geom_table[segment];
      if constexpr (kBody) body_out[p] = body_table[segment];
    }
  }
}

using DecodeSpanFunction = void (*)(const DecodeTables&, size_t, size_t, const mjrRect&);

template <bool kPartial>
DecodeSpanFunction ChooseDecodeSpan(bool range, bool ids, bool body) {
  if (range) {
    if (!ids) return DecodeSpan<true, false, false, kPartial>;
    return body ? DecodeSpan<true, true, true, kPartial> : DecodeSpan<true, true, false, kPartial>;
  }
  if (!ids) return DecodeSpan<false, false, false, kPartial>;
  return body ? DecodeSpan<false, true, true, kPartial> : DecodeSpan<false, true, false, kPartial>;
}

}  // namespace

double RenderProfile::total_ms() const {
  double sum = update_scene_ms + cull_ms + colour_read_ms + segment_read_ms + remap_ms + decode_ms;
  for (double ms : colour_draw_ms) sum += ms;
  for (double ms : segment_draw_ms) sum += ms;
  return sum;
}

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

// One rendering pass's GL state: an OSMesa context, current on the thread that made it (and the
// only thread that may use it), MuJoCo's scene and render context, each face's share of the
// scene's geoms and the atlas read back from the off-screen buffer.
struct PassContext {
  // Without shadows the context gets no shadow map: MuJoCo allocates and clears one of
  // <quality shadowsize>^2 depths (64 MiB at the default 4096) that no pass without shadows reads.
  PassContext(const mjModel& model, int max_geoms, size_t num_faces, bool shadows) {
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
    try {
      GuardMujoco("mjv_makeScene", [&] { mjv_makeScene(&model, &scene, max_geoms); });
      GuardMujoco("mjr_makeContext", [&] {
        mjModel sized = model;  // a shallow copy: mjr_makeContext only reads the model
        if (!shadows) sized.vis.quality.shadowsize = 0;
        mjr_makeContext(&sized, &context, mjFONTSCALE_100);
        mjr_setBuffer(mjFB_OFFSCREEN, &context);
      });
      if (context.currentBuffer != mjFB_OFFSCREEN) throw MujocoError("MuJoCo: off-screen buffer not available");
      planes = std::make_unique<PlaneBlocks>(model, context);
      face_geoms.resize(num_faces);
      face_frustum.resize(num_faces);
      face_region.assign(num_faces, mjrRect{0, 0, 0, 0});
      face_own_draw.assign(num_faces, 0);
      for (std::vector<mjvGeom>& kept : face_geoms) kept.reserve(static_cast<size_t>(scene.maxgeom));
    } catch (...) {
      // the destructor does not run for a constructor that throws
      planes.reset();
      mjr_freeContext(&context);
      mjv_freeScene(&scene);
      throw;
    }
  }
  ~PassContext() {
    planes.reset();  // its lists first, in this GL context
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
  PassContext(const PassContext&) = delete;
  PassContext& operator=(const PassContext&) = delete;

  OsMesaContext gl;  // made current first: mjr_makeContext needs it
  mjvScene scene{};
  mjrContext context{};
  std::unique_ptr<PlaneBlocks> planes;           // the planes' lists, drawn in blocks a face can see
  std::vector<std::vector<mjvGeom>> face_geoms;  // per viewport: its share of scene.geoms (CullFaces)
  std::vector<FaceFrustum> face_frustum;         // per viewport: the frustum of what it draws (ChooseRegions)
  bool culled{false};                            // whether this frame's faces draw their shares
  // per viewport: the part of it this pass draws, in the atlas's bottom-up pixels (width 0: none;
  // ChooseRegions), and whether DrawSegmentIds draws it (else mjr_render, the whole viewport)
  std::vector<mjrRect> face_region;
  std::vector<char> face_own_draw;
  FisheyeRenderer::DrawCounts draw_counts;  // this pass's draws in the last frame
  // read-back buffers, sized on first use: RGBA bytes and packed 24-bit depths as GL copies them
  // (sim/offscreen_read.h)
  std::vector<unsigned char> atlas_rgba;
  std::vector<uint32_t> atlas_depth;
  std::vector<unsigned char> atlas_ids;
};

// A thread that owns a second PassContext and runs one job at a time on it: the segmentation pass,
// while the caller's thread renders the colour pass (llvmpipe draws a pass on one thread and fills
// it on its own threads: two passes at once keep both cores busy). A GL context belongs to the
// thread that made it, so the pass is made, used and freed by tasks on the worker's thread.
class PassWorker {
 public:
  // Starts making the pass on the worker's thread and returns: the caller goes on with its own work
  // meanwhile; the first pass() or Start() waits for it (and rethrows what making it threw).
  explicit PassWorker(std::function<std::unique_ptr<PassContext>()> make_pass) {
    Launch([this, make_pass = std::move(make_pass)] { pass_ = make_pass(); });
  }
  ~PassWorker() {
    thread_.Push([this] { pass_.reset(); });
    thread_.Finish();  // its tasks catch their errors: nothing to rethrow
  }
  PassWorker(const PassWorker&) = delete;
  PassWorker& operator=(const PassWorker&) = delete;

  // The worker's pass, for the caller to prepare while no job runs (scene update, culling).
  PassContext& pass() {
    WaitUntilMade();
    return *pass_;
  }

  // Starts a job on the worker's pass; Wait() for it before the next.
  void Start(std::function<void(PassContext&)> job) {
    WaitUntilMade();
    Launch([this, job = std::move(job)] { job(*pass_); });
  }
  // Waits for the job; rethrows what it threw.
  void Wait() { finished_.get(); }

 private:
  void WaitUntilMade() {
    if (made_) return;
    Wait();
    made_ = true;
  }

  void Launch(std::function<void()> task) {
    done_ = std::promise<void>();
    finished_ = done_.get_future();
    thread_.Push([this, task = std::move(task)] {
      try {
        task();
        done_.set_value();
      } catch (...) {
        done_.set_exception(std::current_exception());
      }
    });
  }

  std::unique_ptr<PassContext> pass_;
  bool made_{false};  // whether the caller has waited for the pass to be made
  std::promise<void> done_;
  std::future<void> finished_;
  OrderedWorker thread_{1};  // last: its thread stops before what its tasks use goes
};

struct FisheyeRenderer::Impl {
  Impl(mjModel& m, const camera_model::CameraIntrinsics& intrinsics, const RendererConfig& c)
      : model(&m), config(c), camera(intrinsics) {
    config.ValidateOrThrow();
    const camera_model::CubeAtlasLayout layout = camera_model::MakeCubeAtlasLayout(intrinsics.fov_deg, config.face_size_px);
    atlas_width = layout.width_px;
    atlas_height = layout.height_px;
    num_faces = layout.viewports.size();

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
    max_geoms = std::max(kMinSceneGeoms, 2 * m.ngeom + kMinSceneGeoms);
    // the model is set up: the segmentation pass's context is made on its thread meanwhile
    if (config.parallel_passes) Worker();
    lut = camera_model::BuildCubeMapLut(camera, config.face_size_px);
    main_pass = std::make_unique<PassContext>(m, max_geoms, num_faces, config.shadows);

    // look-up tables in OpenGL's bottom-up row order, so the read buffer needs no flip
    cv::Mat map_x(lut.height_px, lut.width_px, CV_32FC1);
    cv::Mat map_y(lut.height_px, lut.width_px, CV_32FC1);
    nearest.resize(lut.nearest.size());
    texel_column.assign(lut.nearest.size(), 0);
    texel_row.assign(lut.nearest.size(), 0);
    for (size_t p = 0; p < lut.nearest.size(); ++p) {
      const bool valid = lut.viewport[p] >= 0;
      map_x.ptr<float>()[p] = valid ? lut.map_x[p] : kOutsideMap;
      map_y.ptr<float>()[p] = valid ? static_cast<float>(atlas_height - 1) - lut.map_y[p] : kOutsideMap;
      if (valid) {
        const int x = lut.nearest[p] % atlas_width;
        const int y = lut.nearest[p] / atlas_width;
        nearest[p] = (atlas_height - 1 - y) * atlas_width + x;  // < 2^31: the atlas is at most 6144 x 4096
        texel_column[p] = static_cast<uint16_t>(x);
        texel_row[p] = static_cast<uint16_t>(atlas_height - 1 - y);
      } else {
        nearest[p] = -1;
      }
    }
    // each output row's runs of pixels that take their texels from one viewport
    span_begin.assign(static_cast<size_t>(lut.height_px) + 1, 0);
    for (int v = 0; v < lut.height_px; ++v) {
      const size_t row = static_cast<size_t>(v) * static_cast<size_t>(lut.width_px);
      for (int u = 0; u < lut.width_px;) {
        const signed char viewport = lut.viewport[row + static_cast<size_t>(u)];
        int end = u + 1;
        while (end < lut.width_px && lut.viewport[row + static_cast<size_t>(end)] == viewport) ++end;
        if (viewport >= 0) spans.push_back({u, end, viewport});
        u = end;
      }
      span_begin[static_cast<size_t>(v) + 1] = spans.size();
    }
    colour_remap = AtlasRemap(map_x, map_y, atlas_width, atlas_height);
  }

  // The segmentation pass's worker, started by the constructor with parallel passes (else on first
  // use); its pass is made from the model alone, while this thread goes on.
  PassWorker& Worker() {
    if (!worker) {
      worker =
          std::make_unique<PassWorker>([model = model, max_geoms = max_geoms, num_faces = num_faces, shadows = config.shadows] {
            return std::make_unique<PassContext>(*model, max_geoms, num_faces, shadows);
          });
    }
    return *worker;
  }

  // After a scene update: each viewport's share of the pass's scene.geoms (in the scene's order, each
  // keeping its segid, so ids decode through the full list). Without culling (or with shadows: a
  // geom outside a face can cast a shadow into it) every face draws every geom.
  void CullFaces(PassContext& pass, const Eigen::Isometry3d& X_WC) const {
    pass.culled = config.cull_per_face && !config.shadows;
    if (!pass.culled) return;
    const Eigen::Matrix3d R_WC = X_WC.rotation();
    for (size_t f = 0; f < lut.layout.viewports.size(); ++f) {
      const FaceViewport& vp = lut.layout.viewports[f];
      const FaceFrustum frustum = FrustumOf(vp, near_m, far_m);
      const Eigen::Matrix3d R_FW = (R_WC * camera_model::FaceRotation(vp.face)).transpose();
      std::vector<mjvGeom>& kept = pass.face_geoms[f];
      kept.clear();
      for (int k = 0; k < pass.scene.ngeom; ++k) {
        const mjvGeom& geom = pass.scene.geoms[k];
        if (geom.modelrbound > 0.0f) {  // 0: a plane or a decor geom, drawn everywhere
          const Eigen::Vector3d p_WG(geom.pos[0], geom.pos[1], geom.pos[2]);
          if (SphereOutside(frustum, R_FW * (p_WG - X_WC.translation()), CullRadius(geom))) continue;
        }
        kept.push_back(geom);
      }
    }
  }

  // Renders every viewport of the atlas with the pass's scene flags, each with its CullFaces share;
  // with profiling, each viewport's time goes into `face_ms`.
  void RenderFaces(PassContext& pass, const Eigen::Isometry3d& X_WC, std::vector<double>& face_ms) const {
    face_ms.clear();
    pass.draw_counts = {};
    mjvScene& scene = pass.scene;
    const Eigen::Matrix3d R_WC = X_WC.rotation();
    mjvGeom* const all_geoms = scene.geoms;
    const int all_count = scene.ngeom;
    for (size_t f = 0; f < lut.layout.viewports.size(); ++f) {
      const FaceViewport& vp = lut.layout.viewports[f];
      const Eigen::Matrix3d R_WF = R_WC * camera_model::FaceRotation(vp.face);
      // face coordinates (a, b) at the near plane; GL's +y is -b
      SetGlCamera(scene, X_WC.translation(), R_WF, near_m, far_m, 0.5 * (vp.a_min + vp.a_max) * near_m, -vp.b_max * near_m,
                  -vp.b_min * near_m);
      const mjrRect rect = ViewportRect(vp);
      if (pass.face_region[f].width == 0) continue;
      if (pass.culled) {
        // the planes' blocks this face's frustum can reach (before the geoms are swapped: the
        // plane's pose is read from the scene)
        const FaceFrustum& frustum = pass.face_frustum[f];
        const Eigen::Matrix3d R_FW = R_WF.transpose();
        pass.planes->Choose(scene, [&](const Eigen::Vector3d& centre_W, double radius_m) {
          return !SphereOutside(frustum, R_FW * (centre_W - X_WC.translation()),
                                radius_m * (1.0 + kCullMarginRelative) + kCullMarginM);
        });
        scene.geoms = pass.face_geoms[f].data();
        scene.ngeom = static_cast<int>(pass.face_geoms[f].size());
      } else {
        pass.planes->ChooseAll();
      }
      pass.draw_counts.all += all_count;
      pass.draw_counts.drawn += scene.ngeom;
      try {
        const auto start = std::chrono::steady_clock::now();
        if (pass.face_own_draw[f] != 0) {
          DrawSegmentIds(rect, pass.face_region[f], scene, pass.face_geoms[f], pass.context);
        } else {
          GuardMujoco("mjr_render", [&] { mjr_render(rect, &scene, &pass.context); });
        }
        if (profiling) face_ms.push_back(MsSince(start, true));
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
  void UpdateScene(PassContext& pass, mjData& data) {
    GuardMujoco("mjv_updateScene",
                [&] { mjv_updateScene(model, &data, &option, nullptr, &free_camera, mjCAT_ALL, &pass.scene); });
    if (pass.scene.ngeom >= pass.scene.maxgeom) {
      throw MujocoError("renderer: the scene needs more than " + std::to_string(pass.scene.maxgeom) + " visual geoms");
    }
  }

  void SetSegmentation(mjvScene& scene, bool on) const {
    scene.flags[mjRND_SEGMENT] = on ? 1 : 0;
    scene.flags[mjRND_IDCOLOR] = on ? 1 : 0;
    scene.flags[mjRND_SHADOW] = !on && config.shadows ? 1 : 0;
  }

  // Reads the whole atlas: RGBA bytes into `rgba` and packed depths into `depth` where they are not
  // null (one read each: reading each viewport or region alone costs more, docs/benchmarks.md).
  void ReadAtlas(PassContext& pass, unsigned char* rgba, uint32_t* depth) const {
    const mjrRect atlas{0, 0, atlas_width, atlas_height};
    if (rgba != nullptr) ReadOffscreenRgba(atlas, pass.context, rgba);
    if (depth != nullptr) ReadOffscreenDepthStencil(atlas, pass.context, depth);
  }

  unsigned char* RgbaBuffer(std::vector<unsigned char>& buffer) const {
    buffer.resize(static_cast<size_t>(atlas_width) * atlas_height * 4);
    return buffer.data();
  }
  uint32_t* DepthBuffer(PassContext& pass) const {
    pass.atlas_depth.resize(static_cast<size_t>(atlas_width) * atlas_height);
    return pass.atlas_depth.data();
  }

  // A viewport of the atlas in GL's bottom-up pixels.
  mjrRect ViewportRect(const FaceViewport& vp) const {
    return {vp.x_px, atlas_height - vp.y_px - vp.height_px, vp.width_px, vp.height_px};
  }

  // What a pass draws of each face: every face whole; or, with culling and a geom mask, only the
  // pixels a wanted geom's bounding sphere can cover in each face (none where no wanted geom
  // reaches the face), and of its share only the geoms whose spheres reach those pixels (planes
  // always). Those pixels are drawn by DrawSegmentIds: the same ids and depths as mjr_render's.
  void ChooseRegions(PassContext& pass, const Eigen::Isometry3d& X_WC, const std::vector<char>* wanted_geoms) const {
    const bool choose = wanted_geoms != nullptr && pass.culled;
    const Eigen::Matrix3d R_WC = X_WC.rotation();
    for (size_t f = 0; f < pass.face_geoms.size(); ++f) {
      const FaceViewport& vp = lut.layout.viewports[f];
      const mjrRect whole = ViewportRect(vp);
      const FaceFrustum frustum = FrustumOf(vp, near_m, far_m);
      pass.face_region[f] = whole;
      pass.face_own_draw[f] = 0;
      pass.face_frustum[f] = frustum;
      if (!choose) continue;
      const Eigen::Matrix3d R_FW = (R_WC * camera_model::FaceRotation(vp.face)).transpose();
      const auto in_face = [&](const mjvGeom& geom) {
        return Eigen::Vector3d(R_FW * (Eigen::Vector3d(geom.pos[0], geom.pos[1], geom.pos[2]) - X_WC.translation()));
      };
      std::vector<mjvGeom>& kept = pass.face_geoms[f];
      ViewportPixels box;
      for (const mjvGeom& geom : kept) {
        if (geom.objtype == mjOBJ_GEOM && (*wanted_geoms)[static_cast<size_t>(geom.objid)] != 0) {
          box.Add(SphereImage(frustum, vp.width_px, vp.height_px, in_face(geom), CullRadius(geom)));
        }
      }
      if (box.Empty()) {
        pass.face_region[f].width = 0;
        continue;
      }
      if (!CanDrawSegmentIds(pass.scene, kept)) continue;  // mjr_render draws the whole face
      const FaceFrustum part = SubFrustum(frustum, vp.width_px, vp.height_px, box);
      std::erase_if(kept, [&](const mjvGeom& geom) {
        return geom.modelrbound > 0.0f && SphereOutside(part, in_face(geom), CullRadius(geom));
      });
      pass.face_region[f] = {whole.left + box.col_begin, whole.bottom + box.row_begin, box.col_end - box.col_begin,
                             box.row_end - box.row_begin};
      pass.face_own_draw[f] = 1;
      pass.face_frustum[f] = part;
    }
  }

  // The colour pass: colour (and depth, for a range without ids) read back; the colour remapped.
  void ColourPass(PassContext& pass, const Eigen::Isometry3d& X_WC, const RenderOutputs& outputs, bool depth,
                  FisheyeImages& images) {
    ChooseRegions(pass, X_WC, nullptr);
    SetSegmentation(pass.scene, false);
    RenderFaces(pass, X_WC, profile.colour_draw_ms);
    auto clock = std::chrono::steady_clock::now();
    ReadAtlas(pass, outputs.color ? RgbaBuffer(pass.atlas_rgba) : nullptr, depth ? DepthBuffer(pass) : nullptr);
    if (profiling) profile.colour_read_ms = MsSince(clock, true);
    if (outputs.color) {
      clock = std::chrono::steady_clock::now();
      colour_remap.Apply(pass.atlas_rgba, images.color_rgb);
      if (profiling) profile.remap_ms = MsSince(clock, false);
    }
    if (depth) {
      clock = std::chrono::steady_clock::now();
      Decode(pass, outputs, /*ids=*/false, images);
      if (profiling) profile.decode_ms = MsSince(clock, false);
    }
  }

  // The segmentation pass: id colours (and depth, for the range) read back and decoded.
  void SegmentPass(PassContext& pass, const Eigen::Isometry3d& X_WC, const RenderOutputs& outputs, FisheyeImages& images) {
    ChooseRegions(pass, X_WC, outputs.ids_near_geoms);
    SetSegmentation(pass.scene, true);
    GuardMujoco("mjr_setBuffer", [&] { mjr_setBuffer(mjFB_OFFSCREEN, &pass.context); });
    RenderFaces(pass, X_WC, profile.segment_draw_ms);
    auto clock = std::chrono::steady_clock::now();
    // the whole atlas in one read: reading each region alone costs more (docs/benchmarks.md)
    ReadAtlas(pass, RgbaBuffer(pass.atlas_ids), outputs.range ? DepthBuffer(pass) : nullptr);
    SetSegmentation(pass.scene, false);
    if (profiling) profile.segment_read_ms = MsSince(clock, true);
    clock = std::chrono::steady_clock::now();
    Decode(pass, outputs, /*ids=*/true, images);
    if (profiling) profile.decode_ms = MsSince(clock, false);
  }

  // One pass over the output pixels, each taking its nearest atlas texel (never blending depths or
  // ids across a surface or a face border): depth -> range, id colour -> geom and body id.
  void Decode(const PassContext& pass, const RenderOutputs& outputs, bool ids, FisheyeImages& images) {
    // the id colour R + 256 G + 65536 B is the scene geom index + 1 (0: background); this frame's
    // table turns it into model geom and body ids
    const int num_scene_geoms = pass.scene.ngeom;
    if (ids) {
      geom_of_segment.assign(static_cast<size_t>(num_scene_geoms) + 1, -1);
      body_of_segment.assign(static_cast<size_t>(num_scene_geoms) + 1, -1);
      for (int k = 0; k < num_scene_geoms; ++k) {
        const mjvGeom& geom = pass.scene.geoms[k];
        if (geom.objtype != mjOBJ_GEOM) continue;
        geom_of_segment[static_cast<size_t>(k) + 1] = geom.objid;
        body_of_segment[static_cast<size_t>(k) + 1] = model->geom_bodyid[geom.objid];
      }
    }
    const bool range = outputs.range;
    const bool body = ids && outputs.body_ids;
    const DecodeTables tables{pass.atlas_depth.data(), pass.atlas_ids.data(), geom_of_segment.data(), body_of_segment.data(),
                              num_scene_geoms, nearest.data(), texel_column.data(), texel_row.data(), lut.inv_cos.data(),
                              // MuJoCo 2.2.2 keeps standard (not reversed) depth: z = n f / (f - d (f - n))
                              static_cast<float>(near_m * far_m), static_cast<float>(far_m), static_cast<float>(far_m - near_m),
                              range ? images.range_m.ptr<float>() : nullptr, ids ? images.geom_id.ptr<int>() : nullptr,
                              body ? images.body_id.ptr<int>() : nullptr};
    const DecodeSpanFunction decode_whole = ChooseDecodeSpan<false>(range, ids, body);
    const DecodeSpanFunction decode_part = ChooseDecodeSpan<true>(range, ids, body);
    const int width = lut.width_px;
    const mjrRect* const region = pass.face_region.data();
    // per viewport: 0 not drawn, 1 drawn whole, 2 drawn in part (then each texel is checked)
    std::vector<char> coverage(pass.face_region.size(), 0);
    for (size_t v = 0; v < pass.face_region.size(); ++v) {
      const mjrRect& drawn = pass.face_region[v];
      const FaceViewport& vp = lut.layout.viewports[v];
      coverage[v] = drawn.width <= 0 ? 0 : (drawn.width == vp.width_px && drawn.height == vp.height_px ? 1 : 2);
    }
    // pixels [begin, end) see nothing: outside the field of view, or in a viewport (or the part of
    // one) this pass did not draw, whose texels hold an older frame
    const auto nothing = [&](size_t begin, size_t end) {
      if (range) std::fill(tables.range_out + begin, tables.range_out + end, 0.0f);
      if (ids) std::fill(tables.geom_out + begin, tables.geom_out + end, -1);
      if (body) std::fill(tables.body_out + begin, tables.body_out + end, -1);
    };
    cv::parallel_for_(cv::Range(0, lut.height_px), [&](const cv::Range& rows) {
      for (int v = rows.start; v < rows.end; ++v) {
        const size_t row = static_cast<size_t>(v) * static_cast<size_t>(width);
        size_t done = row;  // pixels before this one are decoded
        for (size_t k = span_begin[static_cast<size_t>(v)]; k < span_begin[static_cast<size_t>(v) + 1]; ++k) {
          const Span& span = spans[k];
          const size_t begin = row + static_cast<size_t>(span.begin);
          const size_t end = row + static_cast<size_t>(span.end);
          nothing(done, begin);
          done = end;
          const char covered = coverage[static_cast<size_t>(span.viewport)];
          if (covered == 0) {
            nothing(begin, end);
          } else if (covered == 1) {
            decode_whole(tables, begin, end, region[span.viewport]);
          } else {
            decode_part(tables, begin, end, region[span.viewport]);
          }
        }
        nothing(done, row + static_cast<size_t>(width));
      }
    });
  }

  mjModel* model;
  RendererConfig config;
  camera_model::CameraModel camera;
  camera_model::CubeMapLut lut;
  int atlas_width{0};
  int atlas_height{0};
  double near_m{0.0};   // near clip plane (m)
  double far_m{0.0};    // far clip plane (m)
  int max_geoms{0};     // scene capacity
  size_t num_faces{0};  // atlas viewports
  mjvOption option{};
  mjvCamera free_camera{};
  std::unique_ptr<PassContext> main_pass;  // on the constructing thread: every pass, or the colour pass
  std::unique_ptr<PassWorker> worker;      // the segmentation pass beside the colour pass (parallel_passes)
  AtlasRemap colour_remap;                 // the colour atlas into the fisheye image
  std::vector<int> nearest;                // per output pixel: its nearest atlas texel (bottom-up rows), -1 outside
  std::vector<uint16_t> texel_column;      // per output pixel: that texel's column and bottom-up row
  std::vector<uint16_t> texel_row;
  struct Span {
    int begin;  // output columns [begin, end) of one row
    int end;
    signed char viewport;  // whose texels they take
  };
  std::vector<Span> spans;           // row by row, left to right; pixels outside the field of view are in none
  std::vector<size_t> span_begin;    // per output row: its first span; one more entry at the end
  std::vector<int> geom_of_segment;  // per id colour: model geom id, -1 for none (this frame)
  std::vector<int> body_of_segment;  // per id colour: model body id, -1 for none
  DrawCounts draw_counts;
  bool profiling{false};
  RenderProfile profile;
};

FisheyeRenderer::FisheyeRenderer(mjModel& model, const camera_model::CameraIntrinsics& intrinsics, const RendererConfig& config)
    : impl_(std::make_unique<Impl>(model, intrinsics, config)) {}

FisheyeRenderer::~FisheyeRenderer() = default;

FisheyeRenderer::DrawCounts FisheyeRenderer::last_draw_counts() const { return impl_->draw_counts; }
void FisheyeRenderer::SetCullPerFace(bool on) { impl_->config.cull_per_face = on; }
void FisheyeRenderer::SetParallelPasses(bool on) { impl_->config.parallel_passes = on; }
void FisheyeRenderer::SetProfiling(bool on) { impl_->profiling = on; }
const RenderProfile& FisheyeRenderer::last_profile() const { return impl_->profile; }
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
  if (outputs.ids_near_geoms != nullptr && outputs.ids_near_geoms->size() != static_cast<size_t>(s.model->ngeom)) {
    throw InputError("renderer: the geom mask (ids_near_geoms) has " + std::to_string(outputs.ids_near_geoms->size()) +
                     " entries, the model " + std::to_string(s.model->ngeom) + " geoms");
  }
  s.profile = {};
  s.draw_counts = {};
  // the segmentation pass draws the same depth as the colour pass: range comes from whichever runs
  const bool segment_pass = outputs.instance;
  const bool colour_depth = outputs.range && !segment_pass;
  const bool colour_pass = outputs.color || colour_depth;

  // output buffers first (both passes write into them); create() keeps buffers of the right size
  // and type: no page faults on every frame
  const int width = s.lut.width_px;
  const int height = s.lut.height_px;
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

  auto clock = std::chrono::steady_clock::now();
  PassContext& main = *s.main_pass;
  const bool parallel = s.config.parallel_passes && colour_pass && segment_pass;
  PassContext* const segment = parallel ? &s.Worker().pass() : &main;
  // scene updates and culling on this thread, which owns `data`; the worker only renders
  s.UpdateScene(main, data);
  if (segment != &main) s.UpdateScene(*segment, data);
  if (s.profiling) s.profile.update_scene_ms = MsSince(clock, false);
  clock = std::chrono::steady_clock::now();
  s.CullFaces(main, X_WC);
  if (segment != &main) s.CullFaces(*segment, X_WC);
  if (s.profiling) s.profile.cull_ms = MsSince(clock, false);

  const auto add_counts = [&s](const PassContext& pass) {
    s.draw_counts.drawn += pass.draw_counts.drawn;
    s.draw_counts.all += pass.draw_counts.all;
  };
  if (parallel) {
    s.worker->Start([&](PassContext& pass) { s.SegmentPass(pass, X_WC, outputs, images); });
    try {
      s.ColourPass(main, X_WC, outputs, false, images);
    } catch (...) {
      try {
        s.worker->Wait();
      } catch (...) {  // the colour pass's error is the one reported
      }
      throw;
    }
    s.worker->Wait();
    add_counts(main);
    add_counts(*segment);
    return;
  }
  if (colour_pass) {
    s.ColourPass(main, X_WC, outputs, colour_depth, images);
    add_counts(main);
  }
  if (segment_pass) {
    s.SegmentPass(main, X_WC, outputs, images);
    add_counts(main);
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
  PassContext& pass = *s.main_pass;
  s.UpdateScene(pass, data);
  s.SetSegmentation(pass.scene, false);
  const double top = s.near_m * std::tan(0.5 * fovy_deg * std::numbers::pi / 180.0);
  SetGlCamera(pass.scene, X_WC.translation(), X_WC.rotation(), s.near_m, s.far_m, 0.0, -top, top);
  const mjrRect rect{0, 0, width_px, height_px};
  cv::Mat bottom_up(height_px, width_px, CV_8UC3);
  pass.planes->ChooseAll();  // every plane whole: a pinhole view is not a cube face
  GuardMujoco("mjr_render", [&] { mjr_render(rect, &pass.scene, &pass.context); });
  GuardMujoco("mjr_readPixels", [&] { mjr_readPixels(bottom_up.data, nullptr, rect, &pass.context); });
  cv::Mat image;
  cv::flip(bottom_up, image, 0);
  return image;
}

}  // namespace tgrsim::sim
