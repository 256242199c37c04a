#include "tracker/deep_sort_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/input_error.h"

namespace tgrsim::tracker {
namespace {

constexpr double kInfiniteCost = 1e5;  // deep_sort's INFTY_COST

}  // namespace

void DeepSortConfig::ValidateOrThrow() const {
  if (gallery_budget < 1) throw FieldError(gallery_budget, "tracker.gallery_budget must be at least 1, got " + std::to_string(gallery_budget));
  if (!(max_cosine_distance >= 0.0 && max_cosine_distance <= 2.0)) {
    throw FieldError(max_cosine_distance, "tracker.max_cosine_distance must lie in [0, 2], got " + ShortestText(max_cosine_distance));
  }
  if (!(max_iou_distance >= 0.0 && max_iou_distance <= 1.0)) {
    throw FieldError(max_iou_distance, "tracker.max_iou_distance must lie in [0, 1], got " + ShortestText(max_iou_distance));
  }
  if (max_age < 0) throw FieldError(max_age, "tracker.max_age must be >= 0 (0: never deleted), got " + std::to_string(max_age));
  if (n_init < 1) throw FieldError(n_init, "tracker.n_init must be at least 1, got " + std::to_string(n_init));
  if (!std::isfinite(min_confidence)) throw FieldError(min_confidence, "tracker.min_confidence must be finite");
  if (matching_cascade && max_age == 0) {
    throw FieldError(matching_cascade, "tracker.matching_cascade needs a finite max_age (its depth), got max_age 0");
  }
}

DeepSortConfig DeepSortConfig::Tgrmpt() { return DeepSortConfig{}; }

DeepSortConfig DeepSortConfig::DeepSort() {
  DeepSortConfig c;
  c.matching_cascade = true;
  c.gating = true;
  c.distance = GalleryDistance::kMin;
  c.gallery_budget = 100;
  c.max_cosine_distance = 0.2;
  c.max_age = 30;
  return c;
}

DeepSortConfig DeepSortConfig::Sort() {
  DeepSortConfig c;
  c.use_appearance = false;
  c.max_age = 1;
  return c;
}

const NameTable<GalleryDistance>& NamesOf(GalleryDistance) {
  static const NameTable<GalleryDistance> kNames = {{GalleryDistance::kMin, "min"}, {GalleryDistance::kMean, "mean"}};
  return kNames;
}

void DeepSortConfig::Visit(FieldVisitor& v) {
  v.Value("use_appearance", use_appearance);
  v.Value("matching_cascade", matching_cascade);
  v.Value("gating", gating);
  VisitChoice(v, "distance", distance, NamesOf(distance));
  v.Value("gallery_budget", gallery_budget);
  v.Value("max_cosine_distance", max_cosine_distance);
  v.Value("max_iou_distance", max_iou_distance);
  v.Value("max_age", max_age);
  v.Value("n_init", n_init);
  v.Value("min_confidence", min_confidence);
}

std::unique_ptr<Tracker> MakeTracker(const DeepSortConfig& config, const SequenceContext&) {
  return std::make_unique<DeepSortTracker>(config);
}

DeepSortTracker::DeepSortTracker(const DeepSortConfig& config) : config_(config) { config_.ValidateOrThrow(); }

double GalleryCosineDistance(const std::deque<Eigen::VectorXf>& gallery, const Eigen::VectorXf& feature, GalleryDistance kind) {
  const Eigen::VectorXd b = feature.cast<double>();
  const double norm_b = b.norm();
  if (gallery.empty() || norm_b == 0.0) return 1.0;
  double min_distance = std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (const Eigen::VectorXf& sample : gallery) {
    const Eigen::VectorXd a = sample.cast<double>();
    const double norm_a = a.norm();
    const double distance = norm_a > 0.0 && a.size() == b.size() ? 1.0 - a.dot(b) / (norm_a * norm_b) : 1.0;
    min_distance = std::min(min_distance, distance);
    sum += distance;
  }
  return kind == GalleryDistance::kMin ? min_distance : sum / static_cast<double>(gallery.size());
}

DeepSortTracker::Matching DeepSortTracker::MinCostMatching(bool appearance, double max_distance,
                                                           const std::vector<int>& track_indices,
                                                           const std::vector<int>& detection_indices,
                                                           const std::vector<Detection>& detections) {
  Matching result;
  if (track_indices.empty() || detection_indices.empty()) {
    result.unmatched_tracks = track_indices;
    result.unmatched_detections = detection_indices;
    return result;
  }
  const int rows = static_cast<int>(track_indices.size());
  const int cols = static_cast<int>(detection_indices.size());
  std::vector<double> cost(static_cast<size_t>(rows) * static_cast<size_t>(cols));
  for (int r = 0; r < rows; ++r) {
    const Track& track = tracks_[static_cast<size_t>(track_indices[static_cast<size_t>(r)])];
    const Tlwh track_box = Tlwh::FromXyah(track.state.mean.head<4>());
    for (int c = 0; c < cols; ++c) {
      const Detection& det = detections[static_cast<size_t>(detection_indices[static_cast<size_t>(c)])];
      double value = 0.0;
      if (appearance) {
        if (config_.distance == GalleryDistance::kMean) {
          const Eigen::VectorXd& unit = detection_units_[static_cast<size_t>(detection_indices[static_cast<size_t>(c)])];
          value = track.gallery.empty() || unit.size() != track.unit_sum.size() || unit.isZero()
                      ? 1.0
                      : 1.0 - track.unit_sum.dot(unit) / static_cast<double>(track.gallery.size());
        } else {
          value = GalleryCosineDistance(track.gallery, det.feature, config_.distance);
        }
        if (config_.gating && filter_.GatingDistance(track.state, det.box.ToXyah()) > KalmanFilter::kChi2Gate95) {
          value = kInfiniteCost;
        }
      } else {
        value = track.time_since_update > 1 ? kInfiniteCost : 1.0 - Iou(track_box, det.box);
      }
      // deep_sort: costs above the threshold are capped just above it before assigning
      if (value > max_distance) value = max_distance + 1e-5;
      cost[static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(c)] = value;
    }
  }
  const assignment::Assignment& pairs = solver_.Solve(cost, rows, cols);
  std::vector<char> row_used(static_cast<size_t>(rows), 0);
  std::vector<char> col_used(static_cast<size_t>(cols), 0);
  for (size_t k = 0; k < pairs.row_indices.size(); ++k) {
    const int r = pairs.row_indices[k];
    const int c = pairs.col_indices[k];
    if (cost[static_cast<size_t>(r) * static_cast<size_t>(cols) + static_cast<size_t>(c)] > max_distance) continue;
    row_used[static_cast<size_t>(r)] = 1;
    col_used[static_cast<size_t>(c)] = 1;
    result.matches.emplace_back(track_indices[static_cast<size_t>(r)], detection_indices[static_cast<size_t>(c)]);
  }
  for (int r = 0; r < rows; ++r) {
    if (!row_used[static_cast<size_t>(r)]) result.unmatched_tracks.push_back(track_indices[static_cast<size_t>(r)]);
  }
  for (int c = 0; c < cols; ++c) {
    if (!col_used[static_cast<size_t>(c)]) result.unmatched_detections.push_back(detection_indices[static_cast<size_t>(c)]);
  }
  return result;
}

std::vector<TrackBox> DeepSortTracker::Update(const std::vector<Detection>& all_detections) {
  std::vector<Detection> detections;
  for (const Detection& d : all_detections) {
    if (d.confidence >= config_.min_confidence) detections.push_back(d);
  }
  detection_units_.clear();
  if (config_.use_appearance && config_.distance == GalleryDistance::kMean) {
    for (const Detection& d : detections) detection_units_.push_back(UnitVector(d.feature));
  }
  for (Track& track : tracks_) {
    track.state = filter_.Predict(track.state);
    ++track.age;
    ++track.time_since_update;
  }

  const Matching matching = Associate(detections);
  ApplyMatching(matching, detections);
  UpdateGalleries();
  std::vector<TrackBox> out;
  for (const Track& track : tracks_) {
    if (track.status != State::kConfirmed || track.time_since_update > 1) continue;
    out.push_back({track.id, Tlwh::FromXyah(track.state.mean.head<4>())});
  }
  return out;
}

DeepSortTracker::Matching DeepSortTracker::Associate(const std::vector<Detection>& detections) {
  std::vector<int> confirmed;
  std::vector<int> unconfirmed;
  for (size_t k = 0; k < tracks_.size(); ++k) {
    (tracks_[k].status == State::kConfirmed ? confirmed : unconfirmed).push_back(static_cast<int>(k));
  }
  std::vector<int> detection_indices(detections.size());
  for (size_t k = 0; k < detections.size(); ++k) detection_indices[k] = static_cast<int>(k);

  std::vector<std::pair<int, int>> matches;
  std::vector<int> unmatched_a;
  std::vector<int> unmatched_detections = detection_indices;
  if (config_.use_appearance) {
    if (config_.matching_cascade) {
      for (int level = 0; level < config_.max_age && !unmatched_detections.empty(); ++level) {
        std::vector<int> level_tracks;
        for (const int k : confirmed) {
          if (tracks_[static_cast<size_t>(k)].time_since_update == 1 + level) level_tracks.push_back(k);
        }
        if (level_tracks.empty()) continue;
        const Matching m = MinCostMatching(true, config_.max_cosine_distance, level_tracks, unmatched_detections, detections);
        matches.insert(matches.end(), m.matches.begin(), m.matches.end());
        unmatched_detections = m.unmatched_detections;
      }
      for (const int k : confirmed) {
        const bool matched = std::any_of(matches.begin(), matches.end(), [&](const auto& p) { return p.first == k; });
        if (!matched) unmatched_a.push_back(k);
      }
    } else {
      const Matching m = MinCostMatching(true, config_.max_cosine_distance, confirmed, unmatched_detections, detections);
      matches = m.matches;
      unmatched_a = m.unmatched_tracks;
      unmatched_detections = m.unmatched_detections;
    }
  } else {
    unmatched_a = confirmed;
  }
  // IoU stage: unconfirmed tracks and tracks missed for exactly this frame (all tracks without appearance)
  std::vector<int> iou_candidates = unconfirmed;
  std::vector<int> still_unmatched;
  for (const int k : unmatched_a) {
    if (!config_.use_appearance || tracks_[static_cast<size_t>(k)].time_since_update == 1) {
      iou_candidates.push_back(k);
    } else {
      still_unmatched.push_back(k);
    }
  }
  const Matching b = MinCostMatching(false, config_.max_iou_distance, iou_candidates, unmatched_detections, detections);
  matches.insert(matches.end(), b.matches.begin(), b.matches.end());
  still_unmatched.insert(still_unmatched.end(), b.unmatched_tracks.begin(), b.unmatched_tracks.end());
  return {matches, still_unmatched, b.unmatched_detections};
}

void DeepSortTracker::ApplyMatching(const Matching& matching, const std::vector<Detection>& detections) {
  for (const auto& [k, d] : matching.matches) {
    Track& track = tracks_[static_cast<size_t>(k)];
    const Detection& det = detections[static_cast<size_t>(d)];
    track.state = filter_.Update(track.state, det.box.ToXyah());
    if (config_.use_appearance) track.pending_features.push_back(det.feature);
    ++track.hits;
    track.time_since_update = 0;
    if (track.status == State::kTentative && track.hits >= config_.n_init) track.status = State::kConfirmed;
  }
  for (const int k : matching.unmatched_tracks) {
    Track& track = tracks_[static_cast<size_t>(k)];
    if (track.status == State::kTentative) {
      track.status = State::kDeleted;
    } else if (config_.max_age > 0 && track.time_since_update > config_.max_age) {
      track.status = State::kDeleted;
    }
  }
  for (const int d : matching.unmatched_detections) {
    const Detection& det = detections[static_cast<size_t>(d)];
    Track track;
    track.id = next_id_++;
    track.state = filter_.Initiate(det.box.ToXyah());
    track.status = config_.n_init <= 1 ? State::kConfirmed : State::kTentative;
    if (config_.use_appearance) track.pending_features.push_back(det.feature);
    tracks_.push_back(std::move(track));
  }
  std::erase_if(tracks_, [](const Track& t) { return t.status == State::kDeleted; });
}

void DeepSortTracker::UpdateGalleries() {
  // galleries: confirmed tracks take their new features, keeping the last gallery_budget
  for (Track& track : tracks_) {
    if (track.status != State::kConfirmed) continue;
    for (Eigen::VectorXf& f : track.pending_features) {
      const Eigen::VectorXd unit = UnitVector(f);
      if (track.unit_sum.size() != unit.size()) track.unit_sum = Eigen::VectorXd::Zero(unit.size());
      track.unit_sum += unit;
      track.gallery.push_back(std::move(f));
    }
    track.pending_features.clear();
    while (static_cast<int>(track.gallery.size()) > config_.gallery_budget) {
      const Eigen::VectorXd unit = UnitVector(track.gallery.front());
      if (unit.size() == track.unit_sum.size()) track.unit_sum -= unit;
      track.gallery.pop_front();
    }
  }
}

}  // namespace tgrsim::tracker
