#include "harness/scenario.h"

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/input_error.h"
#include "common/yaml_fields.h"
#include "harness/tracking_config.h"
#include "harness/tracking_fields.h"
#include "sim/person.h"
#include "tracker/learned_detector.h"

namespace tgrsim::harness {

const NameTable<ImageFormat>& NamesOf(ImageFormat) {
  static const NameTable<ImageFormat> kNames = {{ImageFormat::kJpeg, "jpg"}, {ImageFormat::kPng, "png"}};
  return kNames;
}

namespace {

const std::vector<std::string>& OutfitNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const sim::Outfit& outfit : sim::SharedOutfits()) out.push_back(outfit.name);
    return out;
  }();
  return names;
}

// The scenario's fields, once, for both reading and writing: `v` is a Reader or a Writer.
template <class V>
void VisitScenario(V& v, Scenario& s) {
  sim::WorldConfig& w = s.world;
  v.Value("name", s.name);
  v.Value("seed", w.seed);
  v.Value("duration_s", s.duration_s);
  v.Value("long", s.long_run);
  v.Value("weakened", s.weakened);
  v.Value("timeout_s", s.timeout_s);
  v.Value("tracker_timeout_s", s.tracker_timeout_s);
  v.Value("tracker_max_output_mb", s.tracker_max_output_mb);
  v.Value("frame_rate_hz", w.frame_rate_hz);
  v.Value("crowd_substeps", w.crowd_substeps);
  v.Section("group", [&] {
    v.Value("seed", w.group_seed);
    v.Value("size", w.group_size);
    v.Value("same_cloth", w.same_cloth);
    v.Choice("outfit", w.shared_outfit, OutfitNames());
  });
  v.Section("camera", [&] {
    camera_model::CameraIntrinsics& c = s.camera;
    v.Choice("model", c.model);
    v.Value("width_px", c.width_px);
    v.Value("height_px", c.height_px);
    v.Value("fov_deg", c.fov_deg);
    // focal length and centre of the default fisheye for that size, unless given below
    v.OnRead([&] { camera_model::UseDefaultFocalAndCentre(c); });
    v.Value("fx_px", c.fx_px);
    v.Value("fy_px", c.fy_px);
    v.Value("cx_px", c.cx_px);
    v.Value("cy_px", c.cy_px);
    v.Value("kb", c.kb);
    v.Value("xi", c.xi);
    v.Value("alpha", c.alpha);
  });
  v.Section("renderer", [&] {
    v.Value("face_size_px", s.renderer.face_size_px);
    v.Value("shadows", s.renderer.shadows);
    v.Value("headlight_ambient", s.renderer.headlight_ambient);
    v.Value("znear_m", s.renderer.znear_m);
  });
  v.Section("ground_truth", [&] {
    v.Value("visibility_stride_px", s.ground_truth.visibility_stride_px);
    v.Value("samples_per_circle", s.ground_truth.samples_per_circle);
  });
  v.Section("output", [&] {
    v.Choice("image_format", s.output.image_format);
    v.Value("jpeg_quality", s.output.jpeg_quality);
    v.Value("min_visibility", s.output.min_visibility);
    v.Value("video", s.output.video);
    v.Value("overlay", s.output.overlay);
  });
  v.Section("hall", [&] {
    sim::HallConfig& h = w.hall;
    v.Value("length_m", h.length_m);
    v.Value("width_m", h.width_m);
    v.Value("wall_height_m", h.wall_height_m);
    v.Value("wall_thickness_m", h.wall_thickness_m);
    v.Value("start", h.start_W, "hall.start_W");
    v.List("exhibits", h.exhibits, [&](sim::Exhibit& e, size_t k) {
      if (e.name.empty()) e.name = "E" + std::to_string(k + 1);
      v.Value("name", e.name);
      v.Value("position", e.p_W, "exhibit " + e.name);
      v.Value("stand_size_m", e.stand_size_m);
      v.Value("rgb", e.rgb);
      return "exhibit " + e.name;
    });
    v.List("pillars", h.pillars, [&](sim::Pillar& p, size_t k) {
      v.Value("position", p.p_W);
      v.Value("radius_m", p.radius_m);
      return "pillar " + std::to_string(k + 1);
    });
    v.List("cases", h.cases, [&](sim::DisplayCase& c, size_t k) {
      v.Value("position", c.p_W);
      v.Value("size_m", c.size_m);
      return "display case " + std::to_string(k + 1);
    });
  });
  v.Section("robot", [&] {
    sim::RobotConfig& r = w.robot;
    v.Value("base_radius_m", r.base_radius_m);
    v.Value("base_height_m", r.base_height_m);
    v.Value("column_radius_m", r.column_radius_m);
    v.Value("pan_height_m", r.pan_height_m);
    v.Value("tilt_offset_m", r.tilt_offset_m);
    v.Value("camera_forward_m", r.camera_forward_m);
    v.Value("camera_up_m", r.camera_up_m);
    v.Value("pan_limit_deg", r.pan_limit_deg);
    v.Value("tilt_limit_deg", r.tilt_limit_deg);
  });
  v.Section("tour", [&] {
    sim::TourConfig& t = w.tour;
    v.Value("greeting_s", t.greeting_s);
    v.Value("dwell_s", t.dwell_s);
    v.Value("dwell_jitter_s", t.dwell_jitter_s);
    v.Value("speed_mps", t.speed_mps);
    v.Value("turn_rate_dps", t.turn_rate_dps);
    v.Value("stop_distance_m", t.stop_distance_m);
    v.Value("robot_radius_m", t.robot_radius_m);
    v.Value("head_rate_dps", t.head_rate_dps);
    v.Value("head_hold_min_s", t.head_hold_min_s);
    v.Value("head_hold_max_s", t.head_hold_max_s);
    v.Value("head_random_share", t.head_random_share);
    v.Value("pan_limit_deg", t.pan_limit_deg);
    v.Value("max_tilt_deg", t.max_tilt_deg);
    v.Value("leave_timeout_s", t.leave_timeout_s);
  });
  v.Section("crowd", [&] {
    sim::VisitorConfig& c = w.visitors;
    v.Value("walk_speed_mps", c.walk_speed_mps);
    v.Value("follow_distance_m", c.follow_distance_m);
    v.Value("follow_spacing_m", c.follow_spacing_m);
    v.Value("greet_distance_m", c.greet_distance_m);
    v.Value("wander_min_m", c.wander_min_m);
    v.Value("wander_max_m", c.wander_max_m);
    v.Value("pause_min_s", c.pause_min_s);
    v.Value("pause_max_s", c.pause_max_s);
    v.Value("stray_share", c.stray_share);
    v.Value("stray_distance_m", c.stray_distance_m);
    sim::SocialForceConfig& f = w.crowd;
    v.Value("mass_kg", f.mass_kg);
    v.Value("relaxation_time_s", f.relaxation_time_s);
    v.Value("repulsion_n", f.repulsion_n);
    v.Value("repulsion_range_m", f.repulsion_range_m);
    v.Value("body_stiffness", f.body_stiffness);
    v.Value("friction", f.friction);
    v.Value("wall_repulsion_n", f.wall_repulsion_n);
    v.Value("group_attraction", f.group_attraction);
    v.Value("group_repulsion", f.group_repulsion);
    v.Value("group_threshold_m", f.group_threshold_m);
    v.Value("max_speed_mps", f.max_speed_mps);
    v.Value("contact_margin_m", f.contact_margin_m);
  });
  v.Section("gait", [&] {
    sim::GaitConfig& g = w.gait;
    v.Value("step_length_ratio", g.step_length_ratio);
    v.Value("normal_speed_mps", g.normal_speed_mps);
    v.Value("hip_amplitude_rad", g.hip_amplitude_rad);
    v.Value("knee_amplitude_rad", g.knee_amplitude_rad);
    v.Value("arm_ratio", g.arm_ratio);
    v.Value("standing_speed_mps", g.standing_speed_mps);
  });
  VisitTracking(v, s.tracking);
  v.TextList(
      "pass", s.pass, [](const std::string& text) { return ParseCriterion(text); }, [](const Criterion& c) { return c.Text(); },
      "a criterion such as 'TGR_HOTA >= 0.6'");
  v.Section("script", [&] {
    sim::ScriptConfig& script = w.script;
    v.List("strangers", script.strangers, [&](sim::Stranger& stranger, size_t k) {
      v.Value("start", stranger.start_W);
      v.Value("outfit", stranger.outfit);
      return "stranger " + std::to_string(sim::kStrangerIdBase + static_cast<int>(k) + 1);
    });
    v.List("actions", script.actions, [&](sim::ScriptedAction& a, size_t k) {
      if constexpr (std::is_same_v<V, YamlReader>) a.line = v.Line();
      v.Choice("do", a.kind);
      v.Value("person", a.person);
      v.Value("start_s", a.start_s);
      v.Value("after_phase", a.after_phase);
      v.Value("after_person", a.after_person);
      v.Choice("view", a.view);
      v.Value("offset_s", a.offset_s);
      v.Value("place", a.place);
      if (std::is_same_v<V, YamlReader> || a.HasPoint()) v.Value("point", a.point_W);
      v.Value("for_s", a.for_s);
      v.Choice("facing", a.facing);
      v.Value("with", a.with);
      v.Value("distance_m", a.distance_m);
      v.Value("speed_mps", a.speed_mps);
      v.Choice("side", a.side);
      v.Choice("reenter_side", a.reenter_side);
      v.Value("amplitude_deg", a.amplitude_deg);
      v.Value("rate_dps", a.rate_dps);
      v.Value("event", a.event);
      if constexpr (std::is_same_v<V, YamlReader>) {
        // a message about a key the action left out points at the action's line
        for (const void* field : {static_cast<const void*>(&a.start_s), static_cast<const void*>(&a.for_s),
                                  static_cast<const void*>(&a.place), static_cast<const void*>(&a.with)}) {
          v.DefaultLine(field, a.line);
        }
      }
      return "script.actions[" + std::to_string(k) + "]";
    });
  });
  if (std::is_same_v<V, YamlReader> || s.head.given) {
    v.Section("head", [&] {
      v.OnRead([&] { s.head.given = true; });
      std::string controller = s.head.controller.name;
      v.Choice("controller", controller, head_control::HeadControllerNames());
      v.OnRead([&] {
        if (controller != s.head.controller.name) s.head.controller = head_control::MakeHeadControllerSpec(controller);
      });
      v.Value("accel_dps2", s.head.accel_dps2);
      VisitorOf<V> fields(v);
      s.head.controller.config->Visit(fields);
    });
  }
  if (std::is_same_v<V, YamlReader> || s.replay.Given()) {
    v.Section("replay", [&] {
      v.Value("ground_truth_hash", s.replay.ground_truth_hash);
      v.Value("tracks_hash", s.replay.tracks_hash);
    });
  }
  v.Section("events", [&] {
    v.Value("iou_threshold", s.events.iou_threshold);
    v.Value("min_absence_s", s.events.min_absence_s);
    v.Value("grace_s", s.events.grace_s);
    v.Value("settle_s", s.events.settle_s);
    v.Value("entry_exit_s", s.events.entry_exit_s);
  });
}

}  // namespace

void OutputConfig::ValidateOrThrow() const {
  if (jpeg_quality < 1 || jpeg_quality > 100) {
    throw FieldError(jpeg_quality, "output.jpeg_quality must lie in 1..100, got " + std::to_string(jpeg_quality));
  }
  if (!(min_visibility >= 0.0 && min_visibility <= 1.0)) {
    throw FieldError(min_visibility, "output.min_visibility must lie in [0, 1], got " + ShortestText(min_visibility));
  }
}

void HeadSection::ValidateOrThrow(int group_size) const {
  if (!(accel_dps2 > 0.0 && accel_dps2 <= 1e5)) {
    throw FieldError(accel_dps2, "head.accel_dps2 must lie in (0, 100000], got " + ShortestText(accel_dps2));
  }
  controller.config->ValidateOrThrow(group_size);
}

void ReplaySection::ValidateOrThrow() const {
  for (const std::string* hash : {&ground_truth_hash, &tracks_hash}) {
    const char* key = hash == &tracks_hash ? "replay.tracks_hash" : "replay.ground_truth_hash";
    if (!Given()) break;
    if (hash->empty()) throw FieldError(*hash, std::string(key) + " is missing: a replay names both fingerprints");
    if (hash->size() != 16 || hash->find_first_not_of("0123456789abcdef") != std::string::npos) {
      throw FieldError(*hash, std::string(key) + " must be 16 lower-case hex digits, got '" + *hash + "'");
    }
  }
}

void Scenario::ValidateOrThrow() const {
  if (name.empty() || name.find_first_of("/\\\n") != std::string::npos) {
    throw FieldError(name, "name must be a non-empty word without slashes, got '" + name + "'");
  }
  if (!(duration_s >= 0.0) || !std::isfinite(duration_s)) {
    throw FieldError(duration_s, "duration_s must be >= 0 (0: the whole tour), got " + ShortestText(duration_s));
  }
  world.ValidateOrThrow();
  camera.ValidateOrThrow();
  if (camera.fov_deg > camera_model::kMaxCubeMapFovDeg) {
    throw FieldError(camera.fov_deg, "camera.fov_deg must be at most " + ShortestText(camera_model::kMaxCubeMapFovDeg) +
                                         " for the renderer, got " + ShortestText(camera.fov_deg));
  }
  renderer.ValidateOrThrow();
  ground_truth.ValidateOrThrow();
  output.ValidateOrThrow();
  tracking.ValidateOrThrow();
  events.ValidateOrThrow();
  head.ValidateOrThrow(world.group_size);
  replay.ValidateOrThrow();
  for (size_t k = 0; k < pass.size(); ++k) {
    const Criterion& c = pass[k];
    if (!c.OnEvent()) {
      const bool head_figure = c.metric.find("GROUP_") == 0 || c.metric == "REACQUIRE_S";
      const bool vip_figure = c.metric.find("VIP_") == 0;
      if ((head_figure || vip_figure) && !head.given) {
        throw InputError("pass[" + std::to_string(k) + "]: criterion '" + c.Text() +
                         "' is a head figure: it needs a head section (head: {controller: scripted} for the tour's own head)");
      }
      if (vip_figure && head.Vip() == 0) {
        throw InputError("pass[" + std::to_string(k) + "]: criterion '" + c.Text() + "' needs a VIP (head.controller " +
                         head.controller.name + " follows no person; follow_person does)");
      }
      continue;
    }
    std::vector<std::string> names;
    const sim::ScriptedAction* action = nullptr;
    for (const sim::ScriptedAction& a : world.script.actions) {
      if (a.event.empty()) continue;
      names.push_back(a.event);
      if (a.event == c.event) action = &a;
    }
    const std::string where = "pass[" + std::to_string(k) + "]: criterion '" + c.Text() + "'";
    if (action == nullptr) {
      throw InputError(where + " names an unknown event '" + c.event + "' (" +
                       (names.empty() ? std::string("the script names no events") : "events: " + JoinChoices(names)) + ")");
    }
    if (c.check == Criterion::EventCheck::kNoGroupId && action->person <= sim::kStrangerIdBase) {
      throw InputError(where + ": no_group_id judges a stranger, but event '" + c.event + "' moves person " +
                       std::to_string(action->person));
    }
    if (sim::IsRobotAction(action->kind) && c.check != Criterion::EventCheck::kIdsKept) {
      throw InputError(where + ": a robot event ('" + c.event + "') is judged by ids_kept only");
    }
  }
  if (timeout_s < 1) throw FieldError(timeout_s, "timeout_s must be at least 1, got " + std::to_string(timeout_s));
  if (!(tracker_timeout_s > 0.0 && tracker_timeout_s <= 7 * 86400.0)) {
    throw FieldError(tracker_timeout_s,
                     "tracker_timeout_s must lie in (0, 604800] (a week), got " + ShortestText(tracker_timeout_s));
  }
  if (tracker_max_output_mb < 1 || tracker_max_output_mb > 65536) {
    throw FieldError(tracker_max_output_mb,
                     "tracker_max_output_mb must lie in [1, 65536], got " + std::to_string(tracker_max_output_mb));
  }
}

Scenario ParseScenarioYaml(std::string_view text, std::string_view file_label) {
  const std::string label(file_label);
  const YAML::Node root = LoadOneYamlDocument(text, label);
  Scenario scenario;
  YamlReader reader(root, label);
  VisitScenario(reader, scenario);
  reader.Finish();
  ValidateAtKeyLine(reader, [&] { scenario.ValidateOrThrow(); });
  scenario.world.script.file = label;  // for messages about actions during the run
  return scenario;
}

Scenario ParseScenarioYamlOfFile(std::string_view text, std::string_view file_label, const std::filesystem::path& path) {
  Scenario scenario = ParseScenarioYaml(text, file_label);
  // a model named relative to the scenario file
  tracker::OnnxEmbedderConfig& onnx = scenario.tracking.onnx;
  if (!onnx.model.empty() && onnx.model.is_relative()) onnx.model = path.parent_path() / onnx.model;
  if (auto* learned = tracker::ConfigAs<tracker::LearnedDetectorConfig>(*scenario.tracking.detector.config)) {
    if (learned->model.is_relative()) learned->model = path.parent_path() / learned->model;
  }
  return scenario;
}

Scenario ReadScenarioFile(const std::filesystem::path& path) {
  return ParseScenarioYamlOfFile(ReadTextFile(path), path.string(), path);
}

std::string FormatScenarioYaml(const Scenario& scenario) {
  Scenario copy = scenario;
  YamlWriter writer;
  VisitScenario(writer, copy);
  return writer.Finish();
}

std::string_view ImageExtension(ImageFormat format) { return NamesOf(format).Name(format); }

}  // namespace tgrsim::harness
