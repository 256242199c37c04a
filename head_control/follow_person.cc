#include "head_control/follow_person.h"

#include <cmath>
#include <numbers>

#include "common/input_error.h"
#include "head_control/head_geometry.h"

namespace tgrsim::head_control {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

class FollowPerson final : public HeadController {
 public:
  FollowPerson(const FollowPersonConfig& config, const HeadContext& context)
      : config_(config), context_(context), camera_(context.camera), group_(config.group, context) {}

  std::optional<HeadTarget> Step(const HeadInput& input) override {
    if (followed_ == 0 && input.vip_track_id > 0) followed_ = input.vip_track_id;
    if (followed_ == 0) {
      group_.Step(input);
      target_pan_rad_ = group_.target_pan_rad();
      return HeadTarget{target_pan_rad_, 0.0, 0};
    }
    for (const HeadTrack& track : input.tracks) {
      if (track.id != followed_) continue;
      const std::optional<Direction> d = TrackDirection(camera_, track, input.pan_rad, input.tilt_rad);
      if (!d) break;
      const double pan =
          std::clamp(input.pan_rad + WrapAngle(d->azimuth_rad - input.pan_rad), -context_.pan_limit_rad, context_.pan_limit_rad);
      if (std::fabs(pan - target_pan_rad_) > config_.dead_band_deg * kRad) target_pan_rad_ = pan;
      break;
    }
    return HeadTarget{target_pan_rad_, 0.0, followed_};
  }

 private:
  FollowPersonConfig config_;
  HeadContext context_;
  camera_model::CameraModel camera_;
  GroupFollower group_;
  int followed_{0};
  double target_pan_rad_{0.0};
};

}  // namespace

void FollowPersonConfig::Visit(FieldVisitor& v) {
  v.Value("vip", vip);
  v.Value("dead_band_deg", dead_band_deg);
  v.Section("until_tracked", [&] { group.Visit(v); });
}

void FollowPersonConfig::ValidateOrThrow(int group_size) const {
  if (vip < 1 || vip > group_size) {
    throw FieldError(
        vip, "head.vip must be a person of the group (1.." + std::to_string(group_size) + "), got " + std::to_string(vip));
  }
  if (!(dead_band_deg >= 0.0 && dead_band_deg <= 90.0)) {
    throw FieldError(dead_band_deg, "head.dead_band_deg must lie in [0, 90], got " + ShortestText(dead_band_deg));
  }
  group.ValidateOrThrow(group_size);
}

std::unique_ptr<HeadController> MakeHeadController(const FollowPersonConfig& config, const HeadContext& context) {
  return std::make_unique<FollowPerson>(config, context);
}

}  // namespace tgrsim::head_control
