#include "tracker/bot_sort_tracker.h"

#include <algorithm>
#include <set>
#include <string>

#include "common/input_error.h"
#include "tracker/byte_association.h"

namespace tgrsim::tracker {
namespace {

Eigen::Vector4d ToXywh(const Tlwh& box) {
  return {box.left + box.width / 2.0, box.top + box.height / 2.0, box.width, box.height};
}

// SciPy's cosine distance 1 - u.v / (|u| |v|), at least 0.
double CosineDistance(const Eigen::VectorXd& u, const Eigen::VectorXd& v) {
  const double denominator = std::sqrt(u.dot(u)) * std::sqrt(v.dot(v));
  if (!(denominator > 0.0)) return 1.0;
  return std::max(0.0, 1.0 - u.dot(v) / denominator);
}

}  // namespace

const NameTable<CameraMotionMethod>& NamesOf(CameraMotionMethod) {
  static const NameTable<CameraMotionMethod> kNames = {{CameraMotionMethod::kSparseOpticalFlow, "sparse_optical_flow"},
                                                       {CameraMotionMethod::kNone, "none"}};
  return kNames;
}

void BotSortConfig::ValidateOrThrow() const {
  CheckUnitInterval({{"tracker.track_high_thresh", track_high_thresh},
                     {"tracker.track_low_thresh", track_low_thresh},
                     {"tracker.new_track_thresh", new_track_thresh},
                     {"tracker.match_thresh", match_thresh},
                     {"tracker.second_match_thresh", second_match_thresh},
                     {"tracker.unconfirmed_thresh", unconfirmed_thresh},
                     {"tracker.duplicate_iou_distance", duplicate_iou_distance},
                     {"tracker.proximity_thresh", proximity_thresh},
                     {"tracker.appearance_thresh", appearance_thresh},
                     {"tracker.feature_momentum", feature_momentum}});
  if (track_low_thresh > track_high_thresh) {
    throw FieldError(track_low_thresh, "tracker.track_low_thresh must be at most tracker.track_high_thresh, got " + ShortestText(track_low_thresh) +
                     " > " + ShortestText(track_high_thresh));
  }
  if (track_buffer < 0) throw FieldError(track_buffer, "tracker.track_buffer must be >= 0, got " + std::to_string(track_buffer));
  if (!(aspect_ratio_thresh > 0.0))
    throw FieldError(aspect_ratio_thresh, "tracker.aspect_ratio_thresh must be positive, got " + ShortestText(aspect_ratio_thresh));
  if (!(min_box_area >= 0.0)) throw FieldError(min_box_area, "tracker.min_box_area must be >= 0, got " + ShortestText(min_box_area));
  if (!(frame_rate_hz > 0.0)) throw FieldError(frame_rate_hz, "tracker.frame_rate_hz must be positive, got " + ShortestText(frame_rate_hz));
}

void BotSortConfig::Visit(FieldVisitor& v) {
  v.Value("track_high_thresh", track_high_thresh);
  v.Value("track_low_thresh", track_low_thresh);
  v.Value("new_track_thresh", new_track_thresh);
  v.Value("track_buffer", track_buffer);
  v.Value("match_thresh", match_thresh);
  v.Value("second_match_thresh", second_match_thresh);
  v.Value("unconfirmed_thresh", unconfirmed_thresh);
  v.Value("duplicate_iou_distance", duplicate_iou_distance);
  v.Value("with_reid", with_reid);
  v.Value("proximity_thresh", proximity_thresh);
  v.Value("appearance_thresh", appearance_thresh);
  v.Value("feature_momentum", feature_momentum);
  VisitChoice(v, "camera_motion", camera_motion, NamesOf(camera_motion));
  v.Value("aspect_ratio_thresh", aspect_ratio_thresh);
  v.Value("min_box_area", min_box_area);
}

std::unique_ptr<Tracker> MakeTracker(const BotSortConfig& config, const SequenceContext& sequence) {
  BotSortConfig with_rate = config;
  if (sequence.frame_rate_hz > 0.0) with_rate.frame_rate_hz = sequence.frame_rate_hz;
  return std::make_unique<BotSortTracker>(with_rate);
}

Tlwh BotSortTracker::Track::Box() const {
  const double w = state.mean[2];
  const double h = state.mean[3];
  return {state.mean[0] - w / 2.0, state.mean[1] - h / 2.0, w, h};
}

BotSortTracker::BotSortTracker(const BotSortConfig& config) : config_(config) { config_.ValidateOrThrow(); }

KalmanFilter::Gaussian BotSortTracker::Warp(const KalmanFilter::Gaussian& state, const Eigen::Matrix<double, 2, 3>& warp) {
  // R8x8 = kron(I4, R): every (x, y)-like pair of the state turned by R; the centre also moved
  StateCov R8 = StateCov::Zero();
  for (Eigen::Index k = 0; k < 8; k += 2) R8.block<2, 2>(k, k) = warp.leftCols<2>();
  KalmanFilter::Gaussian out;
  out.mean = R8 * state.mean;
  out.mean.head<2>() += warp.col(2);
  out.covariance = R8 * state.covariance * R8.transpose();
  return out;
}

std::vector<double> BotSortTracker::FusedCost(const std::vector<Track*>& tracks,
                                              const std::vector<const Candidate*>& dets) const {
  std::vector<double> cost(tracks.size() * dets.size());
  for (size_t i = 0; i < tracks.size(); ++i) {
    const Tlwh box = tracks[i]->Box();
    for (size_t j = 0; j < dets.size(); ++j) {
      const double iou_distance = 1.0 - ByteIou(box, dets[j]->box);
      double c = 1.0 - (1.0 - iou_distance) * dets[j]->score;  // fuse_score
      if (config_.with_reid) {
        double embedding = CosineDistance(tracks[i]->feature, dets[j]->feature) / 2.0;
        if (embedding > config_.appearance_thresh || iou_distance > config_.proximity_thresh) embedding = 1.0;
        c = std::min(c, embedding);
      }
      cost[i * dets.size() + j] = c;
    }
  }
  return cost;
}

void BotSortTracker::UpdateTrack(Track& track, const Candidate& det) {
  track.state = filter_.Update(track.state, ToXywh(det.box));
  if (det.feature.size() > 0) {
    if (track.feature.size() == 0) {
      track.feature = det.feature;
    } else {
      track.feature = config_.feature_momentum * track.feature + (1.0 - config_.feature_momentum) * det.feature;
    }
    const double norm = track.feature.norm();
    if (norm > 0.0) track.feature /= norm;
  }
  track.status = State::kTracked;
  track.activated = true;
  track.score = det.score;
  track.frame = frame_;
}

std::vector<TrackBox> BotSortTracker::Step(const TrackerFrame& frame) {
  const Eigen::Matrix<double, 2, 3> warp = config_.camera_motion == CameraMotionMethod::kNone || frame.bgr.empty()
                                               ? Eigen::Matrix<double, 2, 3>::Identity()
                                               : camera_motion_.Apply(frame.bgr);
  return Update(frame.detections, warp);
}

std::vector<TrackBox> BotSortTracker::Update(const std::vector<Detection>& detections, const Eigen::Matrix<double, 2, 3>& warp) {
  ++frame_;
  const int max_time_lost = static_cast<int>(config_.frame_rate_hz / 30.0 * config_.track_buffer);
  std::vector<Candidate> high;
  std::vector<Candidate> low;
  for (const Detection& d : detections) {
    if (!(d.confidence > config_.track_low_thresh)) continue;
    if (d.confidence > config_.track_high_thresh) {
      high.push_back({d.box, d.confidence, config_.with_reid ? UnitVector(d.feature) : Eigen::VectorXd()});
    } else if (d.confidence < config_.track_high_thresh) {
      low.push_back({d.box, d.confidence, {}});
    }
  }
  std::vector<const Candidate*> high_ptrs;
  high_ptrs.reserve(high.size());
  for (const Candidate& c : high) high_ptrs.push_back(&c);

  // unconfirmed (not yet activated) tracks apart; the pool: activated tracks, then lost ones
  std::vector<Track*> unconfirmed;
  std::vector<Track*> pool;
  for (Track& t : tracked_) (t.activated ? pool : unconfirmed).push_back(&t);
  for (Track& t : lost_) pool.push_back(&t);
  for (Track* t : pool) {
    if (t->status != State::kTracked) {
      t->state.mean[6] = 0.0;
      t->state.mean[7] = 0.0;
    }
    t->state = filter_.Predict(t->state);
  }
  // camera-motion compensation of the predicted pool and of the unconfirmed tracks
  for (Track* t : pool) t->state = Warp(t->state, warp);
  for (Track* t : unconfirmed) t->state = Warp(t->state, warp);

  // first association: high-score boxes, IoU fused with score and appearance
  std::vector<char> pool_matched(pool.size(), 0);
  std::vector<char> high_matched(high.size(), 0);
  for (const auto& [i, j] : LapjvPairs(solver_, FusedCost(pool, high_ptrs), static_cast<int>(pool.size()),
                                       static_cast<int>(high.size()), config_.match_thresh)) {
    UpdateTrack(*pool[static_cast<size_t>(i)], high[static_cast<size_t>(j)]);
    pool_matched[static_cast<size_t>(i)] = 1;
    high_matched[static_cast<size_t>(j)] = 1;
  }
  // second association: low-score boxes (IoU only) against the tracked tracks still unmatched
  std::vector<Track*> remaining;
  for (size_t i = 0; i < pool.size(); ++i) {
    if (!pool_matched[i] && pool[i]->status == State::kTracked) remaining.push_back(pool[i]);
  }
  std::vector<double> iou_cost(remaining.size() * low.size());
  for (size_t i = 0; i < remaining.size(); ++i) {
    for (size_t j = 0; j < low.size(); ++j) iou_cost[i * low.size() + j] = 1.0 - ByteIou(remaining[i]->Box(), low[j].box);
  }
  std::vector<char> remaining_matched(remaining.size(), 0);
  for (const auto& [i, j] : LapjvPairs(solver_, iou_cost, static_cast<int>(remaining.size()), static_cast<int>(low.size()),
                                       config_.second_match_thresh)) {
    UpdateTrack(*remaining[static_cast<size_t>(i)], low[static_cast<size_t>(j)]);
    remaining_matched[static_cast<size_t>(i)] = 1;
  }
  for (size_t i = 0; i < remaining.size(); ++i) {
    if (!remaining_matched[i]) remaining[i]->status = State::kLost;
  }
  // unconfirmed tracks against the high boxes left
  std::vector<const Candidate*> left;
  for (size_t j = 0; j < high.size(); ++j) {
    if (!high_matched[j]) left.push_back(&high[j]);
  }
  std::vector<char> unconfirmed_matched(unconfirmed.size(), 0);
  std::vector<char> left_matched(left.size(), 0);
  for (const auto& [i, j] : LapjvPairs(solver_, FusedCost(unconfirmed, left), static_cast<int>(unconfirmed.size()),
                                       static_cast<int>(left.size()), config_.unconfirmed_thresh)) {
    UpdateTrack(*unconfirmed[static_cast<size_t>(i)], *left[static_cast<size_t>(j)]);
    unconfirmed_matched[static_cast<size_t>(i)] = 1;
    left_matched[static_cast<size_t>(j)] = 1;
  }
  for (size_t i = 0; i < unconfirmed.size(); ++i) {
    if (!unconfirmed_matched[i]) unconfirmed[i]->status = State::kRemoved;
  }
  // lost too long: removed (such a track stays in the lost list for one more frame, as in the
  // authors' code, where it is only subtracted once it is among the tracks removed before)
  std::vector<int> removed_now;
  for (Track& t : lost_) {
    if (frame_ - t.frame > max_time_lost) {
      t.status = State::kRemoved;
      removed_now.push_back(t.id);
    }
  }

  // new lists: tracked (old order, then new tracks, then re-found ones), lost (old, then newly lost)
  std::vector<Track> tracked;
  std::vector<Track> lost;
  for (Track& t : tracked_) {
    if (t.status == State::kTracked) tracked.push_back(t);
  }
  for (size_t j = 0; j < left.size(); ++j) {
    if (left_matched[j] || left[j]->score < config_.new_track_thresh) continue;
    Track t;
    t.id = next_id_++;
    t.state = filter_.Initiate(ToXywh(left[j]->box));
    t.status = State::kTracked;
    t.activated = frame_ == 1;
    t.score = left[j]->score;
    t.frame = frame_;
    t.start_frame = frame_;
    t.feature = left[j]->feature;
    tracked.push_back(std::move(t));
  }
  for (Track& t : lost_) {
    if (t.status == State::kTracked) tracked.push_back(t);  // re-found
  }
  auto removed_before = [&](int id) { return removed_ids_.count(id) > 0; };
  for (Track& t : lost_) {
    if (t.status != State::kTracked && !removed_before(t.id)) lost.push_back(t);
  }
  for (Track& t : tracked_) {
    if (t.status == State::kLost && !removed_before(t.id)) lost.push_back(t);
  }
  removed_ids_.insert(removed_now.begin(), removed_now.end());
  for (const Track* t : unconfirmed) {
    if (t->status == State::kRemoved) removed_ids_.insert(t->id);
  }
  RemoveDuplicateTracks(tracked, lost, config_.duplicate_iou_distance);
  tracked_ = std::move(tracked);
  lost_ = std::move(lost);

  // every tracked track is reported (tools/track.py), unless tiny or wider than tall by the threshold
  std::vector<TrackBox> out;
  for (const Track& t : tracked_) {
    const Tlwh box = t.Box();
    if (box.width * box.height > config_.min_box_area && !(box.width / box.height > config_.aspect_ratio_thresh)) {
      out.push_back({t.id, box});
    }
  }
  return out;
}

}  // namespace tgrsim::tracker
