#include "tracker/camera_motion.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

namespace tgrsim::tracker {

Eigen::Matrix<double, 2, 3> CameraMotion::Apply(const cv::Mat& bgr) {
  Eigen::Matrix<double, 2, 3> H = Eigen::Matrix<double, 2, 3>::Identity();
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  if (config_.downscale > 1) {
    cv::resize(gray, gray, cv::Size(bgr.cols / config_.downscale, bgr.rows / config_.downscale));
  }
  std::vector<cv::Point2f> corners;
  cv::goodFeaturesToTrack(gray, corners, config_.max_corners, config_.quality_level, config_.min_distance_px, cv::noArray(),
                          config_.block_size_px, false, 0.04);
  if (!initialised_) {
    previous_ = gray;
    previous_corners_ = corners;
    initialised_ = true;
    return H;
  }
  std::vector<cv::Point2f> previous_points;
  std::vector<cv::Point2f> current_points;
  if (!previous_corners_.empty()) {
    std::vector<cv::Point2f> followed;
    std::vector<unsigned char> status;
    std::vector<float> error;
    cv::calcOpticalFlowPyrLK(previous_, gray, previous_corners_, followed, status, error);
    for (size_t k = 0; k < status.size(); ++k) {
      if (status[k] == 0) continue;
      previous_points.push_back(previous_corners_[k]);
      current_points.push_back(followed[k]);
    }
  }
  if (previous_points.size() > 4) {
    const cv::Mat affine = cv::estimateAffinePartial2D(previous_points, current_points, cv::noArray(), cv::RANSAC);
    if (!affine.empty()) {
      for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 3; ++c) H(r, c) = affine.at<double>(r, c);
      }
      H(0, 2) *= config_.downscale;
      H(1, 2) *= config_.downscale;
    }
  }
  previous_ = gray;
  previous_corners_ = corners;
  return H;
}

}  // namespace tgrsim::tracker
