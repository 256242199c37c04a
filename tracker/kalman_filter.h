#pragma once

#include <Eigen/Core>

namespace tgrsim::tracker {

// A box as deep_sort's Kalman filter measures it: centre x, y, aspect ratio w / h, height h (px).
using BoxXyah = Eigen::Vector4d;
using StateMean = Eigen::Matrix<double, 8, 1>;  // x, y, a, h and their velocities (per frame)
using StateCov = Eigen::Matrix<double, 8, 8>;

// What the filter's box state holds (the first four state values).
enum class KalmanBox {
  kXyah,  // deep_sort / ByteTrack: centre x, y, aspect ratio w / h, height h
  kXywh,  // BoT-SORT: centre x, y, width w, height h
};

// deep_sort's constant-velocity Kalman filter, dt = 1 frame, with its noise model: standard
// deviations proportional to the box height (position weight 1/20, velocity 1/160), fixed for the
// aspect ratio (kXyah); or BoT-SORT's on (x, y, w, h), where the x and w terms scale with the width
// and the y and h terms with the height (kXywh). The measurement is the box in the same form.
class KalmanFilter {
 public:
  explicit KalmanFilter(KalmanBox box = KalmanBox::kXyah) : box_(box) {}

  struct Gaussian {
    StateMean mean = StateMean::Zero();
    StateCov covariance = StateCov::Zero();
  };

  // A new track's state from its first measurement: zero velocity, std [2 wp h, 2 wp h, 1e-2,
  // 2 wp h, 10 wv h, 10 wv h, 1e-5, 10 wv h].
  Gaussian Initiate(const BoxXyah& measurement) const;

  // One frame ahead: x += v; covariance F P F^T + Q with Q from the height before the step.
  Gaussian Predict(const Gaussian& state) const;

  // The state in measurement space (mean H x, covariance H P H^T + R, R = diag of [wp h, wp h,
  // 1e-1, wp h]^2).
  struct Projection {
    Eigen::Vector4d mean = Eigen::Vector4d::Zero();
    Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
  };
  Projection Project(const Gaussian& state) const;

  // The Kalman update with a measurement (gain from the Cholesky factor of the projected covariance).
  Gaussian Update(const Gaussian& state, const BoxXyah& measurement) const;

  // Squared Mahalanobis distance of a measurement from the projected state (deep_sort's gating).
  double GatingDistance(const Gaussian& state, const BoxXyah& measurement) const;

  // chi2inv(0.95, 4): deep_sort's gating threshold for full (x, y, a, h) measurements.
  static constexpr double kChi2Gate95 = 9.4877;

  static constexpr double kStdWeightPosition = 1.0 / 20.0;
  static constexpr double kStdWeightVelocity = 1.0 / 160.0;

 private:
  // Standard deviations of a new track's state, of the process noise and of the measurement noise,
  // for the box form of this filter and the state or measurement they scale with.
  StateMean InitialStd(const BoxXyah& measurement) const;
  StateMean ProcessStd(const StateMean& mean) const;
  Eigen::Vector4d MeasurementStd(const StateMean& mean) const;

  KalmanBox box_;
};

}  // namespace tgrsim::tracker
