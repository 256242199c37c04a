#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

#include "camera_model/camera_model.h"
#include "camera_model/cube_map.h"

namespace tgrsim::sim {

// Renderer settings; defaults are the measured speed/quality trade-off on 2 cores (llvmpipe).
struct RendererConfig {
  int face_size_px{512};           // cube face W: 1024 x 1024 fisheye output from W = 512 faces
  bool shadows{false};             // shadow-casting lights cost about 2x render time
  float headlight_ambient{0.45f};  // the headlight is ambient only: a lit one follows the faces, seams
  double znear_m{0.05};            // near clip plane (m); the far plane is the model's (zfar * extent)
  // Draw each model geom only into the cube faces whose frustum its bounding sphere reaches (the
  // images are byte-identical: a geom outside a face's frustum cannot change its pixels). Off only
  // to check that, and always off with shadows (a geom outside a face can cast a shadow into it).
  bool cull_per_face{true};
  // Render the segmentation pass on a second thread with its own GL context while this thread
  // renders the colour pass (the images are the same: each pass is drawn as it would be alone).
  bool parallel_passes{true};

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// Which images Render produces.
struct RenderOutputs {
  bool color{true};
  bool range{true};
  bool instance{true};
  bool body_ids{true};  // with instance: also the body-id image
  // With instance and per-face culling: draw the segmentation pass (ids, and the range it gives)
  // only where a geom of this mask can be seen (one entry per model geom, non-zero: wanted): in each
  // cube face, the pixels the wanted geoms' bounding spheres can cover (none in a face they do not
  // reach), the same ids and depths as a full render's; every other pixel is -1 and range 0. For
  // the ground truth of people: a person's pixels are all kept, and a pixel whose ray cannot meet a
  // person cannot hide one. Null: every pixel.
  const std::vector<char>* ids_near_geoms{nullptr};
};

// One rendered fisheye view. Pixels outside the field of view: black, range 0, ids -1.
struct FisheyeImages {
  cv::Mat color_rgb;  // CV_8UC3, channels R, G, B (convert to BGR to write with OpenCV)
  cv::Mat range_m;    // CV_32FC1, metric distance along each pixel's ray (m); 0 where nothing was hit
  cv::Mat geom_id;    // CV_32SC1, model geom id seen by each pixel, -1 for none
  cv::Mat body_id;    // CV_32SC1, model body id of that geom, -1 for none
};

// Where one render's time went, stage by stage (FisheyeRenderer::SetProfiling). Each stage ends with
// mjr_finish, so the GL work it queued is charged to it; without the overlap between CPU and the
// rasteriser's threads the stages add up to a little more than an unprofiled render.
struct RenderProfile {
  double update_scene_ms{0.0};          // mjv_updateScene
  double cull_ms{0.0};                  // per-face geom lists
  std::vector<double> colour_draw_ms;   // colour pass, per atlas viewport (empty: no colour pass)
  double colour_read_ms{0.0};           // its read-back
  std::vector<double> segment_draw_ms;  // segmentation pass, per atlas viewport
  double segment_read_ms{0.0};          // its read-back (ids and depth)
  double remap_ms{0.0};                 // colour atlas -> fisheye (bilinear)
  double decode_ms{0.0};                // depth -> range, id colours -> geom and body ids

  double total_ms() const;
};

// Renders seamless fisheye RGB, range and instance images of a MuJoCo scene off-screen: the cube
// faces (or half faces) the field of view needs are rendered after one scene update into one
// off-screen buffer, read once per pass, and remapped with the camera model's look-up table
// (linear for colour, nearest for range and ids). Owns the OSMesa and MuJoCo render contexts, and
// with parallel_passes a thread with a second pair of them for the segmentation pass.
class FisheyeRenderer {
 public:
  // Sets the model's off-screen buffer size, sample count and headlight for this renderer (so the
  // model must not be shared with another renderer), creates the contexts, builds the LUT.
  FisheyeRenderer(mjModel& model, const camera_model::CameraIntrinsics& intrinsics, const RendererConfig& config);
  ~FisheyeRenderer();
  FisheyeRenderer(const FisheyeRenderer&) = delete;
  FisheyeRenderer& operator=(const FisheyeRenderer&) = delete;

  // Renders the state `data` seen from the optical camera pose X_WC.
  FisheyeImages Render(mjData& data, const Eigen::Isometry3d& X_WC, const RenderOutputs& outputs = {});

  // The same into `images`, reusing its buffers when they have the right size and type (so a frame
  // loop does not allocate); images not asked for are released. The buffers must not be shared.
  void RenderInto(mjData& data, const Eigen::Isometry3d& X_WC, const RenderOutputs& outputs, FisheyeImages& images);

  // Renders one pinhole RGB image (CV_8UC3, R, G, B) of width x height pixels with the given
  // vertical field of view, for comparison and debugging; sizes must fit the off-screen buffer.
  cv::Mat RenderPinhole(mjData& data, const Eigen::Isometry3d& X_WC, double fovy_deg, int width_px, int height_px);

  // Geoms drawn in all faces and passes of the last render, and what drawing every geom into every
  // face would have been (equal when culling is off).
  struct DrawCounts {
    long long drawn{0};
    long long all{0};
  };
  DrawCounts last_draw_counts() const;
  // Turns RendererConfig::cull_per_face on or off for the next renders (tests and benchmarks
  // compare both in one process: one OSMesa context per thread).
  void SetCullPerFace(bool on);
  // Turns RendererConfig::parallel_passes on or off for the next renders.
  void SetParallelPasses(bool on);

  // Turns the stage profile on or off for the next renders; last_profile() is the last one's.
  void SetProfiling(bool on);
  const RenderProfile& last_profile() const;

  // Returns the camera model.
  const camera_model::CameraModel& camera() const;
  // Returns the cube-map look-up table.
  const camera_model::CubeMapLut& lut() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tgrsim::sim
