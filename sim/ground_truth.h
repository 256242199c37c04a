#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>
#include <opencv2/core.hpp>

#include "camera_model/camera_model.h"

namespace tgrsim::sim {

// How ground truth is measured.
struct GroundTruthConfig {
  // Visibility counts pixels on a grid of this spacing (1 = every pixel); see GroundTruthExtractor.
  int visibility_stride_px{2};
  // Surface samples per full circle of a geom (amodal boxes); 24 keeps the silhouette error below
  // 1 % of a geom's radius.
  int samples_per_circle{24};
  // The amodal box includes the tight box (so "tight inside amodal" holds exactly); off in tests,
  // to check the projected geometry alone against the rendered pixels.
  bool amodal_includes_tight{true};

  // Throws InputError naming a bad value.
  void ValidateOrThrow() const;
};

// An image box in pixel-edge coordinates: pixel (i, j) covers [i, i + 1) x [j, j + 1), so the box of
// pixels i0..i1 is [i0, i1 + 1). Empty when right <= left or bottom <= top.
struct PixelBox {
  double left_px{0.0};
  double top_px{0.0};
  double right_px{0.0};
  double bottom_px{0.0};

  bool Empty() const { return !(right_px > left_px && bottom_px > top_px); }
  double Width() const { return right_px - left_px; }
  double Height() const { return bottom_px - top_px; }
  // Returns whether `inner` lies inside this box, allowing tolerance_px on every side.
  bool Contains(const PixelBox& inner, double tolerance_px = 0.0) const;
  // Returns whether a point (pixel-edge coordinates) lies inside.
  bool Contains(const Eigen::Vector2d& point_px) const;
};

// Ground truth of one person in one frame.
struct PersonTruth {
  int id{0};
  bool in_view{false};  // some part of the body lies inside the image (the field of view)
  PixelBox wb_tight;    // whole body: extent of its visible pixels in the instance image
  PixelBox hs_tight;    // head-shoulder (head, hair, hat, glasses, neck, shoulders)
  PixelBox wb_amodal;   // whole body projected through the camera model, clipped to the image
  PixelBox hs_amodal;
  int wb_pixels{0};  // visible whole-body pixels (all of them)
  int hs_pixels{0};
  double visibility{0.0};                 // visible share of the body's projected silhouette (see GroundTruthExtractor)
  double hs_visibility{0.0};              // the same for the head-shoulder region
  double in_field{0.0};                   // share of that silhouette inside the image and the field of
                                          // view, hidden or not (1 - the truncated share)
  Eigen::Vector3d p_W{0.0, 0.0, 0.0};     // root on the floor, world frame (m)
  Eigen::Vector3d p_C{0.0, 0.0, 0.0};     // the same point in the camera's optical frame
  Eigen::Vector3d head_W{0.0, 0.0, 0.0};  // head centre, world frame
};

// Measures the ground truth of every person ("person<k>/<part>" geoms, see person.h) in a rendered
// fisheye frame:
// - tight boxes from the instance (geom id) image, exact to the pixel;
// - amodal boxes from surface samples of every geom of the body (spheres, capsules, ellipsoids,
//   boxes, cylinders) projected through the camera model; samples outside the field of view are
//   dropped, the box is clipped to the image and includes the tight box;
// - visibility = visible / (visible + occluded + truncated) pixels of the body's projected
//   silhouette, counted on a grid of visibility_stride_px: a grid pixel inside the amodal box is
//   occluded when the instance image shows something else nearer than the body's far bound and a
//   ray through the pixel hits one of the body's geoms (mju_rayGeom); it is truncated when it lies
//   outside the image or outside the field of view and the ray through it, in the camera model
//   continued beyond its field of view (camera_model::WidestFieldOfView), hits the body. So a
//   person half outside the image reads about 0.5, a sliver at the border close to 0.
//   Self-occlusion is not occlusion. Accuracy is measured in the tests against renders with the
//   occluder removed and against a person walking out of the field of view.
class GroundTruthExtractor {
 public:
  GroundTruthExtractor(const mjModel& model, const camera_model::CameraModel& camera, const GroundTruthConfig& config);

  // Returns the people's ground truth in the order of their ids, from the state `data` (kinematics
  // computed), the camera pose X_WC the frame was rendered from, and its geom-id and range images.
  std::vector<PersonTruth> Extract(const mjData& data, const Eigen::Isometry3d& X_WC, const cv::Mat& geom_id,
                                   const cv::Mat& range_m) const;

  // Returns the person ids found in the model, ascending.
  std::vector<int> PersonIds() const;

  // Returns one entry per model geom: 1 for a person's geom, 0 for the rest (what Extract needs
  // the instance image for: RenderOutputs::ids_near_geoms).
  std::vector<char> PersonGeomMask() const;

 private:
  struct BodyGeom {
    int geom{-1};
    bool head_shoulder{false};
    std::vector<Eigen::Vector3d> samples_G;  // surface samples in the geom's frame
    std::vector<std::pair<int, int>> edges;  // neighbouring samples (for clipping at the fov border)
  };
  struct PersonGeoms {
    int id{0};
    int root_body{-1};
    int head_geom{-1};
    std::vector<BodyGeom> geoms;
  };

  // The nearest hit of a ray (world frame, from the camera centre) on the person's geoms, or an
  // infinite distance; `head_shoulder` tells whether the nearest geom is a head-shoulder part.
  struct RayHit {
    double distance_m{0.0};
    bool head_shoulder{false};
  };
  RayHit CastRay(const mjData& data, const PersonGeoms& person, const Eigen::Vector3d& p_WC, const Eigen::Vector3d& ray_W) const;

  // Extract's steps: amodal boxes from the geoms' surface samples (and where the field of view cuts
  // them), tight boxes and visible grid pixels from the instance image, then per person the grid
  // pixels something nearer hides and those the image or the field of view cuts off (ray casts).
  struct Frame;
  void ProjectSamples(const mjData& data, const Eigen::Isometry3d& X_CW, Frame& f) const;
  void ProjectPerson(const mjData& data, const Eigen::Isometry3d& X_CW, size_t k, double width, double height,
                     std::vector<char>& valid, Frame& f) const;  // `valid`: scratch
  void CountPixels(const cv::Mat& geom_id, Frame& f) const;
  std::pair<int, int> CountOccluded(const mjData& data, size_t k, const cv::Mat& geom_id, const cv::Mat& range_m,
                                    const Eigen::Vector3d& p_WC, const Eigen::Matrix3d& R_WC, const Frame& f) const;
  // Person k's clipped boxes, then its visibility from the occluded and truncated grid pixels.
  void FinishPerson(const mjData& data, size_t k, const cv::Mat& geom_id, const cv::Mat& range_m, const Eigen::Vector3d& p_WC,
                    const Eigen::Matrix3d& R_WC, double width, double height, Frame& f) const;
  std::pair<double, double> CountTruncated(const mjData& data, size_t k, const Eigen::Vector3d& p_WC, const Eigen::Matrix3d& R_WC,
                                           const Frame& f) const;

  static constexpr int kPixelBands = 8;  // CountPixels' bands of rows

  const mjModel& model_;
  const camera_model::CameraModel& camera_;
  camera_model::CameraModel extended_camera_;  // the same model, continued beyond the field of view
  GroundTruthConfig config_;
  std::vector<PersonGeoms> people_;
  std::vector<int> person_of_geom_;           // index into people_, -1 for geoms of no person
  std::vector<char> hs_of_geom_;              // geom belongs to a head-shoulder part
  std::vector<Eigen::Vector3f> grid_rays_C_;  // unit ray per visibility grid pixel, zero outside the fov
  int grid_cols_{0};
  int grid_rows_{0};
};

}  // namespace tgrsim::sim
