#include "tracker/byte_tracker.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/input_error.h"

namespace tgrsim::tracker {

void ByteTrackConfig::ValidateOrThrow() const {
  CheckUnitInterval({{"tracker.track_thresh", track_thresh},
                     {"tracker.low_thresh", low_thresh},
                     {"tracker.match_thresh", match_thresh},
                     {"tracker.second_match_thresh", second_match_thresh},
                     {"tracker.unconfirmed_thresh", unconfirmed_thresh},
                     {"tracker.duplicate_iou_distance", duplicate_iou_distance}});
  if (track_buffer < 0) throw FieldError(track_buffer, "tracker.track_buffer must be >= 0, got " + std::to_string(track_buffer));
  if (!(frame_rate_hz > 0.0)) throw FieldError(frame_rate_hz, "tracker.frame_rate_hz must be positive, got " + ShortestText(frame_rate_hz));
}

void ByteTrackConfig::Visit(FieldVisitor& v) {
  v.Value("track_thresh", track_thresh);
  v.Value("low_thresh", low_thresh);
  v.Value("new_track_margin", new_track_margin);
  v.Value("match_thresh", match_thresh);
  v.Value("second_match_thresh", second_match_thresh);
  v.Value("unconfirmed_thresh", unconfirmed_thresh);
  v.Value("track_buffer", track_buffer);
  v.Value("duplicate_iou_distance", duplicate_iou_distance);
}

std::unique_ptr<Tracker> MakeTracker(const ByteTrackConfig& config, const SequenceContext& sequence) {
  ByteTrackConfig with_rate = config;
  if (sequence.frame_rate_hz > 0.0) with_rate.frame_rate_hz = sequence.frame_rate_hz;
  return std::make_unique<ByteTracker>(with_rate);
}

ByteTracker::ByteTracker(const ByteTrackConfig& config) : config_(config) { config_.ValidateOrThrow(); }

std::vector<std::pair<int, int>> ByteTracker::Assign(const std::vector<double>& cost, int rows, int cols, double limit) {
  return LapjvPairs(solver_, cost, rows, cols, limit);
}

std::vector<TrackBox> ByteTracker::Update(const std::vector<Detection>& detections) {
  ++frame_;
  std::vector<const Detection*> high;
  std::vector<const Detection*> low;
  for (const Detection& d : detections) {
    if (d.confidence > config_.track_thresh) {
      high.push_back(&d);
    } else if (d.confidence > config_.low_thresh) {
      low.push_back(&d);
    }
  }

  // the pool: activated tracked tracks, then lost tracks; unconfirmed tracks stay aside
  std::vector<Track*> pool;
  std::vector<Track*> unconfirmed;
  for (Track& t : tracked_) (t.activated ? pool : unconfirmed).push_back(&t);
  for (Track& t : lost_) pool.push_back(&t);
  for (Track* t : pool) {
    if (t->status != State::kTracked) t->state.mean[7] = 0.0;
    t->state = filter_.Predict(t->state);
  }

  const std::vector<const Detection*> left = Associate(pool, unconfirmed, high, low);
  RebuildLists(left);
  std::vector<TrackBox> out;
  for (const Track& t : tracked_) {
    if (t.activated) out.push_back({t.id, t.Box()});
  }
  return out;
}

void ByteTracker::UpdateTrack(Track& t, const Detection& d) {
  t.state = filter_.Update(t.state, d.box.ToXyah());
  t.status = State::kTracked;
  t.activated = true;
  t.score = d.confidence;
  t.frame = frame_;
}

std::vector<double> ByteTracker::IouCost(const std::vector<Track*>& tracks, const std::vector<const Detection*>& dets,
                                         bool fuse) const {
  std::vector<double> cost(tracks.size() * dets.size());
  for (size_t i = 0; i < tracks.size(); ++i) {
    const Tlwh box = tracks[i]->Box();
    for (size_t j = 0; j < dets.size(); ++j) {
      const double iou = ByteIou(box, dets[j]->box);
      cost[i * dets.size() + j] = fuse ? 1.0 - iou * dets[j]->confidence : 1.0 - iou;
    }
  }
  return cost;
}

std::vector<const Detection*> ByteTracker::Associate(const std::vector<Track*>& pool, const std::vector<Track*>& unconfirmed,
                                                     const std::vector<const Detection*>& high,
                                                     const std::vector<const Detection*>& low) {
  // first association: high-score boxes, IoU fused with the score
  std::vector<char> pool_matched(pool.size(), 0);
  std::vector<char> high_matched(high.size(), 0);
  for (const auto& [i, j] :
       Assign(IouCost(pool, high, true), static_cast<int>(pool.size()), static_cast<int>(high.size()), config_.match_thresh)) {
    Track& t = *pool[static_cast<size_t>(i)];
    UpdateTrack(t, *high[static_cast<size_t>(j)]);
    pool_matched[static_cast<size_t>(i)] = 1;
    high_matched[static_cast<size_t>(j)] = 1;
  }
  // second association: low-score boxes against the tracked tracks still unmatched
  std::vector<Track*> remaining;
  for (size_t i = 0; i < pool.size(); ++i) {
    if (!pool_matched[i] && pool[i]->status == State::kTracked) remaining.push_back(pool[i]);
  }
  std::vector<char> remaining_matched(remaining.size(), 0);
  for (const auto& [i, j] : Assign(IouCost(remaining, low, false), static_cast<int>(remaining.size()),
                                   static_cast<int>(low.size()), config_.second_match_thresh)) {
    UpdateTrack(*remaining[static_cast<size_t>(i)], *low[static_cast<size_t>(j)]);
    remaining_matched[static_cast<size_t>(i)] = 1;
  }
  for (size_t i = 0; i < remaining.size(); ++i) {
    if (!remaining_matched[i]) remaining[i]->status = State::kLost;
  }
  // unconfirmed tracks (born last frame) against the high boxes left
  std::vector<const Detection*> left;
  for (size_t j = 0; j < high.size(); ++j) {
    if (!high_matched[j]) left.push_back(high[j]);
  }
  std::vector<char> unconfirmed_matched(unconfirmed.size(), 0);
  std::vector<char> left_matched(left.size(), 0);
  for (const auto& [i, j] : Assign(IouCost(unconfirmed, left, true), static_cast<int>(unconfirmed.size()),
                                   static_cast<int>(left.size()), config_.unconfirmed_thresh)) {
    UpdateTrack(*unconfirmed[static_cast<size_t>(i)], *left[static_cast<size_t>(j)]);
    unconfirmed_matched[static_cast<size_t>(i)] = 1;
    left_matched[static_cast<size_t>(j)] = 1;
  }
  for (size_t i = 0; i < unconfirmed.size(); ++i) {
    if (!unconfirmed_matched[i]) unconfirmed[i]->status = State::kRemoved;
  }
  std::vector<const Detection*> unmatched;
  for (size_t j = 0; j < left.size(); ++j) {
    if (!left_matched[j]) unmatched.push_back(left[j]);
  }
  return unmatched;
}

void ByteTracker::RebuildLists(const std::vector<const Detection*>& left) {
  const int max_time_lost = static_cast<int>(config_.frame_rate_hz / 30.0 * config_.track_buffer);
  // lost too long: removed
  for (Track& t : lost_) {
    if (t.status == State::kLost && frame_ - t.frame > max_time_lost) t.status = State::kRemoved;
  }

  // new lists: tracked (old order, then new tracks, then re-found ones), lost (old, then newly lost)
  std::vector<Track> tracked;
  std::vector<Track> lost;
  for (Track& t : tracked_) {
    if (t.status == State::kTracked) tracked.push_back(t);
  }
  for (size_t j = 0; j < left.size(); ++j) {
    if (left[j]->confidence < config_.track_thresh + config_.new_track_margin) continue;
    Track t;
    t.id = next_id_++;
    t.state = filter_.Initiate(left[j]->box.ToXyah());
    t.status = State::kTracked;
    t.activated = frame_ == 1;
    t.score = left[j]->confidence;
    t.frame = frame_;
    t.start_frame = frame_;
    tracked.push_back(t);
  }
  for (Track& t : lost_) {
    if (t.status == State::kTracked) tracked.push_back(t);  // re-found
  }
  for (Track& t : lost_) {
    if (t.status == State::kLost) lost.push_back(t);
  }
  for (Track& t : tracked_) {
    if (t.status == State::kLost) lost.push_back(t);
  }
  // duplicates between tracked and lost: the one followed for longer stays
  RemoveDuplicateTracks(tracked, lost, config_.duplicate_iou_distance);
  tracked_ = std::move(tracked);
  lost_ = std::move(lost);
}

}  // namespace tgrsim::tracker
