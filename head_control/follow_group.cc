#include "head_control/follow_group.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/input_error.h"
#include "head_control/head_geometry.h"

namespace tgrsim::head_control {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

class FollowGroup final : public HeadController {
 public:
  FollowGroup(const FollowGroupConfig& config, const HeadContext& context) : follower_(config, context) {}
  std::optional<HeadTarget> Step(const HeadInput& input) override {
    follower_.Step(input);
    return HeadTarget{follower_.target_pan_rad(), 0.0, 0};
  }

 private:
  GroupFollower follower_;
};

}  // namespace

void FollowGroupConfig::Visit(FieldVisitor& v) {
  v.Value("dead_band_deg", dead_band_deg);
  v.Value("confirm_frames", confirm_frames);
  v.Value("max_age_s", max_age_s);
}

void FollowGroupConfig::ValidateOrThrow(int) const {
  if (!(dead_band_deg >= 0.0 && dead_band_deg <= 90.0)) {
    throw FieldError(dead_band_deg, "head.dead_band_deg must lie in [0, 90], got " + ShortestText(dead_band_deg));
  }
  if (confirm_frames < 1 || confirm_frames > 1000) {
    throw FieldError(confirm_frames, "head.confirm_frames must lie in [1, 1000], got " + std::to_string(confirm_frames));
  }
  if (!(max_age_s > 0.0 && max_age_s <= 3600.0)) {
    throw FieldError(max_age_s, "head.max_age_s must lie in (0, 3600], got " + ShortestText(max_age_s));
  }
}

GroupFollower::GroupFollower(const FollowGroupConfig& config, const HeadContext& context)
    : config_(config), context_(context), camera_(context.camera) {}

std::optional<double> GroupFollower::Step(const HeadInput& input) {
  // directions of the confirmed tracks, relative to where the head looks now
  double low = 0.0;
  double high = 0.0;
  sees_ = false;
  for (const HeadTrack& track : input.tracks) {
    Seen& seen = seen_[track.id];
    if (seen.frames > 0 && input.time_s - seen.last_s > config_.max_age_s) seen.frames = 0;
    ++seen.frames;
    seen.last_s = input.time_s;
    if (seen.frames < config_.confirm_frames) continue;
    const std::optional<Direction> d = TrackDirection(camera_, track, input.pan_rad, input.tilt_rad);
    if (!d) continue;
    const double relative = WrapAngle(d->azimuth_rad - input.pan_rad);
    low = sees_ ? std::min(low, relative) : relative;
    high = sees_ ? std::max(high, relative) : relative;
    sees_ = true;
  }
  if (!sees_) return std::nullopt;
  const double middle = std::clamp(input.pan_rad + 0.5 * (low + high), -context_.pan_limit_rad, context_.pan_limit_rad);
  if (std::fabs(middle - target_pan_rad_) > config_.dead_band_deg * kRad) target_pan_rad_ = middle;
  return target_pan_rad_;
}

std::unique_ptr<HeadController> MakeHeadController(const FollowGroupConfig& config, const HeadContext& context) {
  return std::make_unique<FollowGroup>(config, context);
}

}  // namespace tgrsim::head_control
