#include "tracker/kalman_filter.h"

#include <Eigen/Cholesky>

namespace tgrsim::tracker {
namespace {

StateCov MotionMatrix() {
  StateCov f = StateCov::Identity();
  for (int i = 0; i < 4; ++i) f(i, 4 + i) = 1.0;
  return f;
}

Eigen::Matrix<double, 4, 8> UpdateMatrix() {
  Eigen::Matrix<double, 4, 8> h = Eigen::Matrix<double, 4, 8>::Zero();
  for (int i = 0; i < 4; ++i) h(i, i) = 1.0;
  return h;
}

}  // namespace

StateMean KalmanFilter::InitialStd(const BoxXyah& measurement) const {
  const double h = measurement[3];
  const double wp = kStdWeightPosition;
  const double wv = kStdWeightVelocity;
  StateMean std;
  if (box_ == KalmanBox::kXyah) {
    std << 2 * wp * h, 2 * wp * h, 1e-2, 2 * wp * h, 10 * wv * h, 10 * wv * h, 1e-5, 10 * wv * h;
  } else {
    const double w = measurement[2];
    std << 2 * wp * w, 2 * wp * h, 2 * wp * w, 2 * wp * h, 10 * wv * w, 10 * wv * h, 10 * wv * w, 10 * wv * h;
  }
  return std;
}

StateMean KalmanFilter::ProcessStd(const StateMean& mean) const {
  const double h = mean[3];
  StateMean std;
  if (box_ == KalmanBox::kXyah) {
    std << kStdWeightPosition * h, kStdWeightPosition * h, 1e-2, kStdWeightPosition * h, kStdWeightVelocity * h,
        kStdWeightVelocity * h, 1e-5, kStdWeightVelocity * h;
  } else {
    const double w = mean[2];
    std << kStdWeightPosition * w, kStdWeightPosition * h, kStdWeightPosition * w, kStdWeightPosition * h, kStdWeightVelocity * w,
        kStdWeightVelocity * h, kStdWeightVelocity * w, kStdWeightVelocity * h;
  }
  return std;
}

Eigen::Vector4d KalmanFilter::MeasurementStd(const StateMean& mean) const {
  const double h = mean[3];
  if (box_ == KalmanBox::kXyah) return {kStdWeightPosition * h, kStdWeightPosition * h, 1e-1, kStdWeightPosition * h};
  const double w = mean[2];
  return {kStdWeightPosition * w, kStdWeightPosition * h, kStdWeightPosition * w, kStdWeightPosition * h};
}

KalmanFilter::Gaussian KalmanFilter::Initiate(const BoxXyah& measurement) const {
  Gaussian state;
  state.mean.head<4>() = measurement;
  const StateMean std = InitialStd(measurement);
  state.covariance = std.array().square().matrix().asDiagonal();
  return state;
}

KalmanFilter::Gaussian KalmanFilter::Predict(const Gaussian& state) const {
  const StateMean std = ProcessStd(state.mean);
  const StateCov f = MotionMatrix();
  Gaussian out;
  out.mean = f * state.mean;
  out.covariance = f * state.covariance * f.transpose();
  out.covariance.diagonal() += std.array().square().matrix();
  return out;
}

KalmanFilter::Projection KalmanFilter::Project(const Gaussian& state) const {
  const Eigen::Matrix<double, 4, 8> hm = UpdateMatrix();
  Projection p;
  p.mean = hm * state.mean;
  p.covariance = hm * state.covariance * hm.transpose();
  const Eigen::Vector4d std = MeasurementStd(state.mean);
  p.covariance.diagonal() += std.array().square().matrix();
  return p;
}

KalmanFilter::Gaussian KalmanFilter::Update(const Gaussian& state, const BoxXyah& measurement) const {
  const Projection p = Project(state);
  const Eigen::Matrix<double, 4, 8> hm = UpdateMatrix();
  // K = P H^T S^-1, solved with the Cholesky factor of S
  const Eigen::LLT<Eigen::Matrix4d> llt(p.covariance);
  const Eigen::Matrix<double, 8, 4> gain = llt.solve(hm * state.covariance.transpose()).transpose();
  Gaussian out;
  out.mean = state.mean + gain * (measurement - p.mean);
  out.covariance = state.covariance - gain * p.covariance * gain.transpose();
  return out;
}

double KalmanFilter::GatingDistance(const Gaussian& state, const BoxXyah& measurement) const {
  const Projection p = Project(state);
  const Eigen::LLT<Eigen::Matrix4d> llt(p.covariance);
  const Eigen::Vector4d z = llt.matrixL().solve(measurement - p.mean);
  return z.squaredNorm();
}

}  // namespace tgrsim::tracker
