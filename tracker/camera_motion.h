#pragma once

// Global (camera) motion between consecutive frames, as BoT-SORT's GMC estimates it with sparse
// optical flow: corners of the previous frame followed into this one, a partial affine fit.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace tgrsim::tracker {

// BoT-SORT's sparseOptFlow settings (tracker/gmc.py).
struct CameraMotionConfig {
  int downscale{2};       // frames are shrunk by this first
  int max_corners{1000};  // goodFeaturesToTrack: maxCorners, qualityLevel, minDistance, blockSize
  double quality_level{0.01};
  double min_distance_px{1.0};
  int block_size_px{3};
};

// Estimates, frame after frame, the 2 x 3 affine map taking the previous frame's pixels to this
// frame's (rotation, uniform scale, translation; RANSAC), identity for the first frame and where
// too few corners follow (at most 4).
class CameraMotion {
 public:
  explicit CameraMotion(const CameraMotionConfig& config = {}) : config_(config) {}
  // The map from the previous frame to `bgr`.
  Eigen::Matrix<double, 2, 3> Apply(const cv::Mat& bgr);

 private:
  CameraMotionConfig config_;
  cv::Mat previous_;
  std::vector<cv::Point2f> previous_corners_;
  bool initialised_{false};
};

}  // namespace tgrsim::tracker
