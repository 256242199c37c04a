#pragma once

// Head controllers: what steers the robot's pan-tilt head in closed loop. Each frame a controller
// gets the tracker's output for that frame and the head's pose, and returns pan and tilt targets,
// which the head follows within its rate, acceleration and joint limits (sim::TourScript). The
// registered kinds are in head_control/registry.h; docs/architecture.md says how to add one.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "camera_model/camera_intrinsics.h"
#include "common/field_visitor.h"

namespace tgrsim::head_control {

// One track of the tracker's output in a frame (its MOTChallenge row).
struct HeadTrack {
  int id{0};
  double left_px{0.0};
  double top_px{0.0};
  double width_px{0.0};
  double height_px{0.0};
  double confidence{1.0};
};

// What a controller sees in one frame.
struct HeadInput {
  int frame{0};  // 1-based
  double time_s{0.0};
  std::string phase;    // sim::PhaseLabel: "greeting", "dwell_E2", "transit_E3", ...
  bool at_stop{false};  // greeting or a stop: the tour lets the controller steer (not while driving)
  double pan_rad{0.0};  // the head's pose (+pan: left of the base's facing; +tilt: down)
  double tilt_rad{0.0};
  std::vector<HeadTrack> tracks;
  // The tracker id the VIP (a ground-truth person named in the scenario) had in the first frame
  // a track covered it (IoU >= 0.5), 0 before that: what an operator pointing at the VIP once would
  // tell the robot. Only controllers that follow a person use it.
  int vip_track_id{0};
};

// What a controller asks for.
struct HeadTarget {
  double pan_rad{0.0};
  double tilt_rad{0.0};
  int followed_id{0};  // the tracker id the head follows (0: none, or a group)
};

// Where the camera sits and how far the head turns.
struct HeadContext {
  camera_model::CameraIntrinsics camera;
  double pan_limit_rad{0.0};  // joint range +-this
  double tilt_limit_rad{0.0};
  double frame_rate_hz{25.0};
};

// One controller for one run. Step is called once per frame, in order.
class HeadController {
 public:
  virtual ~HeadController() = default;
  // Returns the targets for the next frame; nothing leaves the tour's own (scripted) head.
  virtual std::optional<HeadTarget> Step(const HeadInput& input) = 0;
};

// A controller's config (the keys of section `head` beside `controller`).
class HeadControllerConfig {
 public:
  virtual ~HeadControllerConfig() = default;
  virtual std::unique_ptr<HeadControllerConfig> Clone() const = 0;
  virtual void Visit(FieldVisitor& v) = 0;
  // Throws InputError naming a bad value; group_size bounds a VIP's id.
  virtual void ValidateOrThrow(int group_size) const = 0;
  // Whether the controller steers the head (false: today's scripted head).
  virtual bool ClosedLoop() const = 0;
  // The ground-truth id of the person it follows (0: none).
  virtual int Vip() const = 0;
  // Builds the controller for one run (a command controller starts its process here).
  virtual std::unique_ptr<HeadController> Make(const HeadContext& context) const = 0;
};

// The HeadControllerConfig of a config aggregate with Visit(FieldVisitor&) and
// ValidateOrThrow(int group_size), optionally Vip() and `static constexpr bool kClosedLoop`
// (true if absent); a free function MakeHeadController(const Config&, const HeadContext&) builds it.
template <class Config>
class HeadControllerConfigOf final : public HeadControllerConfig {
 public:
  explicit HeadControllerConfigOf(Config c) : config(std::move(c)) {}
  std::unique_ptr<HeadControllerConfig> Clone() const override { return std::make_unique<HeadControllerConfigOf>(*this); }
  void Visit(FieldVisitor& v) override { config.Visit(v); }
  void ValidateOrThrow(int group_size) const override { config.ValidateOrThrow(group_size); }
  bool ClosedLoop() const override {
    if constexpr (requires { Config::kClosedLoop; }) return Config::kClosedLoop;
    return true;
  }
  int Vip() const override {
    if constexpr (requires { config.Vip(); }) return config.Vip();
    return 0;
  }
  std::unique_ptr<HeadController> Make(const HeadContext& context) const override { return MakeHeadController(config, context); }

  Config config;
};

template <class Config>
std::unique_ptr<HeadControllerConfig> HeadConfigOf(Config config) {
  return std::make_unique<HeadControllerConfigOf<Config>>(std::move(config));
}

}  // namespace tgrsim::head_control
