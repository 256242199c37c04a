#include "tracker/oc_sort_tracker.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "common/input_error.h"

namespace tgrsim::tracker {
namespace {

using Observation = OcSortTracker::Observation;
using Matrix74 = Eigen::Matrix<double, 7, 4>;
using Matrix47 = Eigen::Matrix<double, 4, 7>;

// SORT's constant-velocity model: the area has a velocity, the aspect ratio none.
OcSortTracker::Covariance TransitionMatrix() {
  OcSortTracker::Covariance F = OcSortTracker::Covariance::Identity();
  F(0, 4) = 1.0;
  F(1, 5) = 1.0;
  F(2, 6) = 1.0;
  return F;
}

Matrix47 MeasurementMatrix() {
  Matrix47 H = Matrix47::Zero();
  H.leftCols<4>().setIdentity();
  return H;
}

// The authors' noise: R = diag(1, 1, 10, 10); Q = diag(1, 1, 1, 1, 0.01, 0.01, 0.0001).
Eigen::Matrix4d MeasurementNoise() { return Eigen::Vector4d(1.0, 1.0, 10.0, 10.0).asDiagonal(); }
OcSortTracker::Covariance ProcessNoise() {
  OcSortTracker::Covariance Q = OcSortTracker::Covariance::Identity();
  Q(6, 6) *= 0.01;
  Q.bottomRightCorner<3, 3>() *= 0.01;
  return Q;
}

// x1, y1, x2, y2 -> centre x, centre y, area, aspect ratio (w / (h + 1e-6), as the authors).
Eigen::Vector4d ToZ(const Observation& box) {
  const double w = box[2] - box[0];
  const double h = box[3] - box[1];
  return {box[0] + w / 2.0, box[1] + h / 2.0, w * h, w / (h + 1e-6)};
}

// State -> x1, y1, x2, y2.
Eigen::Vector4d ToCorners(const OcSortTracker::State& x) {
  const double w = std::sqrt(x[2] * x[3]);
  const double h = x[2] / w;
  return {x[0] - w / 2.0, x[1] - h / 2.0, x[0] + w / 2.0, x[1] + h / 2.0};
}

Eigen::Vector2d Centre(const Eigen::Ref<const Eigen::VectorXd>& corners) {
  return {(corners[0] + corners[2]) / 2.0, (corners[1] + corners[3]) / 2.0};
}

// The unit direction (dy, dx) from box a's centre to box b's (1e-6 keeps it finite).
Eigen::Vector2d Direction(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b) {
  const Eigen::Vector2d ca = Centre(a);
  const Eigen::Vector2d cb = Centre(b);
  const double dx = cb[0] - ca[0];
  const double dy = cb[1] - ca[1];
  const double norm = std::sqrt(dx * dx + dy * dy) + 1e-6;
  return {dy / norm, dx / norm};
}

// SORT's IoU of two corner boxes (no +1 pixel); 0 where both are empty.
double CornerIou(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b) {
  const double w = std::max(0.0, std::min(a[2], b[2]) - std::max(a[0], b[0]));
  const double h = std::max(0.0, std::min(a[3], b[3]) - std::max(a[1], b[1]));
  const double intersection = w * h;
  const double denominator = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - intersection;
  return denominator != 0.0 ? intersection / denominator : 0.0;
}

// The index of (row, col) in a row-major matrix with `cols` columns.
size_t Cell(int row, int col, int cols) {
  return static_cast<size_t>(row) * static_cast<size_t>(cols) + static_cast<size_t>(col);
}

// numpy's setdiff1d: the sorted values of `all` not in `removed`.
std::vector<int> SortedWithout(std::vector<int> all, const std::vector<int>& removed) {
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  std::erase_if(all, [&](int v) { return std::find(removed.begin(), removed.end(), v) != removed.end(); });
  return all;
}

}  // namespace

void OcSortConfig::ValidateOrThrow() const {
  if (!(det_thresh >= 0.0 && det_thresh <= 1.0))
    throw FieldError(det_thresh, "tracker.det_thresh must lie in [0, 1], got " + ShortestText(det_thresh));
  if (!(iou_threshold > 0.0 && iou_threshold < 1.0)) {
    throw FieldError(iou_threshold, "tracker.iou_threshold must lie in (0, 1), got " + ShortestText(iou_threshold));
  }
  if (max_age < 1) throw FieldError(max_age, "tracker.max_age must be at least 1, got " + std::to_string(max_age));
  if (min_hits < 0) throw FieldError(min_hits, "tracker.min_hits must be >= 0, got " + std::to_string(min_hits));
  if (delta_t < 1) throw FieldError(delta_t, "tracker.delta_t must be at least 1, got " + std::to_string(delta_t));
  if (!(inertia >= 0.0 && inertia <= 10.0)) throw FieldError(inertia, "tracker.inertia must lie in [0, 10], got " + ShortestText(inertia));
}

void OcSortConfig::Visit(FieldVisitor& v) {
  v.Value("det_thresh", det_thresh);
  v.Value("iou_threshold", iou_threshold);
  v.Value("max_age", max_age);
  v.Value("min_hits", min_hits);
  v.Value("delta_t", delta_t);
  v.Value("inertia", inertia);
  v.Value("use_byte", use_byte);
}

std::unique_ptr<Tracker> MakeTracker(const OcSortConfig& config, const SequenceContext&) {
  return std::make_unique<OcSortTracker>(config);
}

OcSortTracker::Filter::Filter(const Observation& box) {
  x_.setZero();
  x_.head<4>() = ToZ(box);
  // P = 10 I, with the unobserved velocities 1000 times less certain
  P_ = Covariance::Identity();
  P_.bottomRightCorner<3, 3>() *= 1000.0;
  P_ *= 10.0;
}

void OcSortTracker::Filter::Predict() {
  static const Covariance F = TransitionMatrix();
  static const Covariance Q = ProcessNoise();
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + Q;
}

void OcSortTracker::Filter::Correct(const Eigen::Vector4d& z) {
  static const Matrix47 H = MeasurementMatrix();
  static const Eigen::Matrix4d R = MeasurementNoise();
  const Eigen::Vector4d y = z - H * x_;
  const Matrix74 PHT = P_ * H.transpose();
  const Eigen::Matrix4d S = H * PHT + R;
  const Matrix74 K = PHT * S.inverse();
  x_ = x_ + K * y;
  // Joseph form, as the authors' filter
  const Covariance I_KH = Covariance::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();
}

void OcSortTracker::Filter::Update(const std::optional<Eigen::Vector4d>& z) {
  history_.push_back(z);
  if (!z) {
    // the first miss after an observation: keep the state for the re-update
    if (observed_) saved_ = Saved{x_, P_, history_};
    observed_ = false;
    return;
  }
  if (!observed_) ReUpdate();
  observed_ = true;
  Correct(*z);
}

void OcSortTracker::Filter::ReUpdate() {
  if (!saved_) return;
  const std::vector<std::optional<Eigen::Vector4d>> new_history = history_;
  x_ = saved_->x;
  P_ = saved_->P;
  history_ = saved_->history;
  history_.pop_back();
  saved_.reset();
  std::vector<size_t> observed_at;
  for (size_t k = 0; k < new_history.size(); ++k) {
    if (new_history[k]) observed_at.push_back(k);
  }
  const size_t index1 = observed_at[observed_at.size() - 2];
  const size_t index2 = observed_at.back();
  const Eigen::Vector4d& z1 = *new_history[index1];
  const Eigen::Vector4d& z2 = *new_history[index2];
  const double w1 = std::sqrt(z1[2] * z1[3]);
  const double h1 = std::sqrt(z1[2] / z1[3]);
  const double w2 = std::sqrt(z2[2] * z2[3]);
  const double h2 = std::sqrt(z2[2] / z2[3]);
  const int gap = static_cast<int>(index2 - index1);
  const double dx = (z2[0] - z1[0]) / gap;
  const double dy = (z2[1] - z1[1]) / gap;
  const double dw = (w2 - w1) / gap;
  const double dh = (h2 - h1) / gap;
  // the virtual trajectory: one observation per frame of the gap, the last one equal to z2
  for (int i = 0; i < gap; ++i) {
    const double w = w1 + (i + 1) * dw;
    const double h = h1 + (i + 1) * dh;
    const Eigen::Vector4d virtual_z(z1[0] + (i + 1) * dx, z1[1] + (i + 1) * dy, w * h, w / h);
    history_.emplace_back(virtual_z);
    Correct(virtual_z);
    if (i != gap - 1) Predict();
  }
}

OcSortTracker::OcSortTracker(const OcSortConfig& config) : config_(config) { config_.ValidateOrThrow(); }

std::vector<std::pair<int, int>> OcSortTracker::Assign(const std::vector<double>& cost, int rows, int cols) {
  std::vector<std::pair<int, int>> pairs;
  const assignment::Assignment& a = solver_.Solve(cost, rows, cols);
  for (size_t k = 0; k < a.row_indices.size(); ++k) pairs.emplace_back(a.row_indices[k], a.col_indices[k]);
  return pairs;
}

Observation OcSortTracker::PreviousObservation(const Track& track) const {
  if (track.observations.empty()) return Observation::Constant(-1.0);
  for (int dt = config_.delta_t; dt >= 1; --dt) {
    const auto it = track.observations.find(track.age - dt);
    if (it != track.observations.end()) return it->second;
  }
  return track.observations.rbegin()->second;
}

void OcSortTracker::UpdateTrack(Track& track, const Observation& box) const {
  if (track.last_observation.sum() >= 0.0) {
    // the direction from the observation delta_t frames back (or the last one) to this one
    Observation previous = track.last_observation;
    for (int dt = config_.delta_t; dt >= 1; --dt) {
      const auto it = track.observations.find(track.age - dt);
      if (it != track.observations.end()) {
        previous = it->second;
        break;
      }
    }
    track.velocity = Direction(previous, box);
  }
  track.last_observation = box;
  track.observations[track.age] = box;
  track.time_since_update = 0;
  track.hits += 1;
  track.hit_streak += 1;
  track.filter.Update(ToZ(box));
}

std::vector<TrackBox> OcSortTracker::Update(const std::vector<Detection>& detections) {
  ++frame_count_;
  std::vector<Observation> dets;
  std::vector<Observation> dets_second;
  for (const Detection& d : detections) {
    Observation o;
    o << d.box.left, d.box.top, d.box.Right(), d.box.Bottom(), d.confidence;
    if (d.confidence > config_.det_thresh) dets.push_back(o);
    if (d.confidence > 0.1 && d.confidence < config_.det_thresh) dets_second.push_back(o);
  }
  // predict; a track whose box turned NaN leaves
  std::vector<Eigen::Vector4d> predicted;
  for (size_t t = 0; t < tracks_.size();) {
    Track& track = tracks_[t];
    State& x = track.filter.x();
    if (x[6] + x[2] <= 0.0) x[6] *= 0.0;
    track.filter.Predict();
    track.age += 1;
    if (track.time_since_update > 0) track.hit_streak = 0;
    track.time_since_update += 1;
    const Eigen::Vector4d box = ToCorners(track.filter.x());
    if (box.array().isNaN().any()) {
      tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(t));
      continue;
    }
    predicted.push_back(box);
    ++t;
  }
  const int num_dets = static_cast<int>(dets.size());
  const int num_trks = static_cast<int>(tracks_.size());
  std::vector<Observation> last_boxes;
  std::vector<Observation> previous_obs;
  for (const Track& track : tracks_) {
    last_boxes.push_back(track.last_observation);
    previous_obs.push_back(PreviousObservation(track));
  }

  // first round: IoU plus the momentum (direction consistency) term, weighted by the score
  std::vector<std::pair<int, int>> matched;
  std::vector<int> unmatched_dets;
  std::vector<int> unmatched_trks;
  std::vector<double> iou(static_cast<size_t>(num_dets) * static_cast<size_t>(num_trks));
  for (int d = 0; d < num_dets; ++d) {
    for (int t = 0; t < num_trks; ++t)
      iou[Cell(d, t, num_trks)] = CornerIou(dets[static_cast<size_t>(d)], predicted[static_cast<size_t>(t)]);
  }
  if (num_dets > 0 && num_trks > 0) {
    std::vector<int> row_count(static_cast<size_t>(num_dets), 0);
    std::vector<int> col_count(static_cast<size_t>(num_trks), 0);
    for (int d = 0; d < num_dets; ++d) {
      for (int t = 0; t < num_trks; ++t) {
        if (iou[Cell(d, t, num_trks)] > config_.iou_threshold) {
          ++row_count[static_cast<size_t>(d)];
          ++col_count[static_cast<size_t>(t)];
        }
      }
    }
    if (*std::max_element(row_count.begin(), row_count.end()) == 1 &&
        *std::max_element(col_count.begin(), col_count.end()) == 1) {
      // one candidate each: take them as they are, in row order
      for (int d = 0; d < num_dets; ++d) {
        for (int t = 0; t < num_trks; ++t) {
          if (iou[Cell(d, t, num_trks)] > config_.iou_threshold) matched.emplace_back(d, t);
        }
      }
    } else {
      std::vector<double> cost(iou.size());
      for (int t = 0; t < num_trks; ++t) {
        const Track& track = tracks_[static_cast<size_t>(t)];
        const Eigen::Vector2d inertia = track.velocity.value_or(Eigen::Vector2d::Zero());
        const double valid = previous_obs[static_cast<size_t>(t)][4] < 0.0 ? 0.0 : 1.0;
        for (int d = 0; d < num_dets; ++d) {
          const Eigen::Vector2d direction = Direction(previous_obs[static_cast<size_t>(t)], dets[static_cast<size_t>(d)]);
          const double cos = std::clamp(inertia[1] * direction[1] + inertia[0] * direction[0], -1.0, 1.0);
          const double angle = (std::numbers::pi / 2.0 - std::abs(std::acos(cos))) / std::numbers::pi;
          const double momentum = valid * angle * config_.inertia * dets[static_cast<size_t>(d)][4];
          cost[Cell(d, t, num_trks)] = -(iou[Cell(d, t, num_trks)] + momentum);
        }
      }
      matched = Assign(cost, num_dets, num_trks);
    }
  }
  {
    // pairs below the IoU threshold are no match (their rows and columns come after the others)
    std::vector<int> pair_dets;
    std::vector<int> pair_trks;
    for (const auto& [d, t] : matched) {
      pair_dets.push_back(d);
      pair_trks.push_back(t);
    }
    std::vector<int> all_dets(static_cast<size_t>(num_dets));
    std::vector<int> all_trks(static_cast<size_t>(num_trks));
    for (int d = 0; d < num_dets; ++d) all_dets[static_cast<size_t>(d)] = d;
    for (int t = 0; t < num_trks; ++t) all_trks[static_cast<size_t>(t)] = t;
    unmatched_dets = SortedWithout(all_dets, pair_dets);
    unmatched_trks = SortedWithout(all_trks, pair_trks);
    std::vector<std::pair<int, int>> kept;
    for (const auto& [d, t] : matched) {
      if (iou[Cell(d, t, num_trks)] < config_.iou_threshold) {
        unmatched_dets.push_back(d);
        unmatched_trks.push_back(t);
      } else {
        kept.emplace_back(d, t);
      }
    }
    matched = kept;
  }
  for (const auto& [d, t] : matched) UpdateTrack(tracks_[static_cast<size_t>(t)], dets[static_cast<size_t>(d)]);

  // optional second round (BYTE): low-score boxes against the predictions of the tracks left
  if (config_.use_byte && !dets_second.empty() && !unmatched_trks.empty()) {
    const int rows = static_cast<int>(dets_second.size());
    const int cols = static_cast<int>(unmatched_trks.size());
    std::vector<double> left(static_cast<size_t>(rows) * static_cast<size_t>(cols));
    for (int d = 0; d < rows; ++d) {
      for (int t = 0; t < cols; ++t) {
        left[Cell(d, t, cols)] = CornerIou(dets_second[static_cast<size_t>(d)],
                                           predicted[static_cast<size_t>(unmatched_trks[static_cast<size_t>(t)])]);
      }
    }
    if (*std::max_element(left.begin(), left.end()) > config_.iou_threshold) {
      std::vector<double> cost(left.size());
      for (size_t k = 0; k < left.size(); ++k) cost[k] = -left[k];
      std::vector<int> removed;
      for (const auto& [d, t] : Assign(cost, rows, cols)) {
        if (left[Cell(d, t, cols)] < config_.iou_threshold) continue;
        const int track = unmatched_trks[static_cast<size_t>(t)];
        UpdateTrack(tracks_[static_cast<size_t>(track)], dets_second[static_cast<size_t>(d)]);
        removed.push_back(track);
      }
      unmatched_trks = SortedWithout(unmatched_trks, removed);
    }
  }

  // recovery (OCR): detections left against the last observations of the tracks left
  if (!unmatched_dets.empty() && !unmatched_trks.empty()) {
    const int rows = static_cast<int>(unmatched_dets.size());
    const int cols = static_cast<int>(unmatched_trks.size());
    std::vector<double> left(static_cast<size_t>(rows) * static_cast<size_t>(cols));
    for (int d = 0; d < rows; ++d) {
      for (int t = 0; t < cols; ++t) {
        left[Cell(d, t, cols)] = CornerIou(dets[static_cast<size_t>(unmatched_dets[static_cast<size_t>(d)])],
                                           last_boxes[static_cast<size_t>(unmatched_trks[static_cast<size_t>(t)])]);
      }
    }
    if (*std::max_element(left.begin(), left.end()) > config_.iou_threshold) {
      std::vector<double> cost(left.size());
      for (size_t k = 0; k < left.size(); ++k) cost[k] = -left[k];
      std::vector<int> removed_dets;
      std::vector<int> removed_trks;
      for (const auto& [d, t] : Assign(cost, rows, cols)) {
        if (left[Cell(d, t, cols)] < config_.iou_threshold) continue;
        const int det = unmatched_dets[static_cast<size_t>(d)];
        const int track = unmatched_trks[static_cast<size_t>(t)];
        UpdateTrack(tracks_[static_cast<size_t>(track)], dets[static_cast<size_t>(det)]);
        removed_dets.push_back(det);
        removed_trks.push_back(track);
      }
      unmatched_dets = SortedWithout(unmatched_dets, removed_dets);
      unmatched_trks = SortedWithout(unmatched_trks, removed_trks);
    }
  }
  for (int t : unmatched_trks) tracks_[static_cast<size_t>(t)].filter.Update(std::nullopt);
  for (int d : unmatched_dets) tracks_.emplace_back(next_id_++, dets[static_cast<size_t>(d)]);

  // report, last tracks first, and forget tracks lost for longer than max_age
  std::vector<TrackBox> out;
  for (size_t i = tracks_.size(); i-- > 0;) {
    const Track& track = tracks_[i];
    const Eigen::Vector4d corners =
        track.last_observation.sum() < 0.0 ? ToCorners(track.filter.x()) : Eigen::Vector4d(track.last_observation.head<4>());
    if (track.time_since_update < 1 && (track.hit_streak >= config_.min_hits || frame_count_ <= config_.min_hits)) {
      out.push_back({track.id, {corners[0], corners[1], corners[2] - corners[0], corners[3] - corners[1]}});
    }
    if (track.time_since_update > config_.max_age) tracks_.erase(tracks_.begin() + static_cast<std::ptrdiff_t>(i));
  }
  return out;
}

}  // namespace tgrsim::tracker
