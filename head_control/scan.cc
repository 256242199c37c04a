#include "head_control/scan.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/input_error.h"

namespace tgrsim::head_control {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;
constexpr double kAtEnd_rad = 0.5 * kRad;

class Scan final : public HeadController {
 public:
  Scan(const ScanConfig& config, const HeadContext& context)
      : config_(config), end_rad_(std::min(config.sweep_deg * kRad, context.pan_limit_rad)), group_(config.group, context) {}

  std::optional<HeadTarget> Step(const HeadInput& input) override {
    group_.Step(input);
    if (group_.Sees()) {
      last_seen_s_ = input.time_s;
      sweeping_ = false;
      return HeadTarget{group_.target_pan_rad(), 0.0, 0};
    }
    if (!sweeping_ && input.time_s - last_seen_s_ >= config_.lost_s) {
      sweeping_ = true;
      sweep_end_rad_ = input.pan_rad >= 0.0 ? end_rad_ : -end_rad_;
    }
    if (sweeping_) {
      if (std::fabs(input.pan_rad - sweep_end_rad_) < kAtEnd_rad) sweep_end_rad_ = -sweep_end_rad_;
      group_.set_target_pan_rad(sweep_end_rad_);  // a group found mid-sweep is judged from here
    }
    return HeadTarget{group_.target_pan_rad(), 0.0, 0};
  }

 private:
  ScanConfig config_;
  double end_rad_;
  GroupFollower group_;
  bool sweeping_{false};
  double sweep_end_rad_{0.0};
  double last_seen_s_{0.0};
};

}  // namespace

void ScanConfig::Visit(FieldVisitor& v) {
  v.Value("sweep_deg", sweep_deg);
  v.Value("lost_s", lost_s);
  v.Section("follow", [&] { group.Visit(v); });
}

void ScanConfig::ValidateOrThrow(int group_size) const {
  if (!(sweep_deg > 0.0 && sweep_deg <= 180.0)) {
    throw FieldError(sweep_deg, "head.sweep_deg must lie in (0, 180], got " + ShortestText(sweep_deg));
  }
  if (!(lost_s >= 0.0 && lost_s <= 3600.0)) {
    throw FieldError(lost_s, "head.lost_s must lie in [0, 3600], got " + ShortestText(lost_s));
  }
  group.ValidateOrThrow(group_size);
}

std::unique_ptr<HeadController> MakeHeadController(const ScanConfig& config, const HeadContext& context) {
  return std::make_unique<Scan>(config, context);
}

}  // namespace tgrsim::head_control
