#pragma once

#include <map>
#include <memory>

#include "camera_model/camera_model.h"
#include "head_control/head_controller.h"

namespace tgrsim::head_control {

// Keeps the tracked group in view and centred: the head pans to the middle of the span of the
// confirmed tracks' directions, and only when that middle has left a dead band around the current
// target (no chasing single boxes); with nothing tracked it holds its last target, so it keeps
// looking where the group was last seen. Tilt stays level (the fisheye sees 180 degrees).
struct FollowGroupConfig {
  double dead_band_deg{15.0};  // the group's middle may move this far before the head turns
  int confirm_frames{5};       // a track counts once seen in this many frames
  double max_age_s{1.0};       // a track unseen this long starts its count again

  void Visit(FieldVisitor& v);
  void ValidateOrThrow(int group_size) const;
};

// The group-following part, shared by follow_group, follow_person (until the VIP is tracked) and
// scan (once someone is tracked).
class GroupFollower {
 public:
  GroupFollower(const FollowGroupConfig& config, const HeadContext& context);

  // Counts the frame's tracks; returns the target, or nothing when no confirmed track is in view
  // (the target stays where it was: target()).
  std::optional<double> Step(const HeadInput& input);
  // Whether a confirmed track was in the last frame.
  bool Sees() const { return sees_; }
  double target_pan_rad() const { return target_pan_rad_; }
  void set_target_pan_rad(double pan_rad) { target_pan_rad_ = pan_rad; }

 private:
  struct Seen {
    int frames{0};
    double last_s{0.0};
  };
  FollowGroupConfig config_;
  HeadContext context_;
  camera_model::CameraModel camera_;
  std::map<int, Seen> seen_;
  double target_pan_rad_{0.0};
  bool sees_{false};
};

std::unique_ptr<HeadController> MakeHeadController(const FollowGroupConfig& config, const HeadContext& context);

}  // namespace tgrsim::head_control
