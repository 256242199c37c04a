#include "head_control/command_controller.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include <nlohmann/json.hpp>

#include "common/child_process.h"
#include "common/input_error.h"
#include "common/line_process.h"
#include "head_control/head_geometry.h"

namespace tgrsim::head_control {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr size_t kMaxAnswerBytes = 1 << 16;

class CommandController final : public HeadController {
 public:
  CommandController(const CommandControllerConfig& config, const HeadContext& context)
      : config_(config),
        context_(context),
        camera_(context.camera),
        process_(config.command, "head controller command '" + config.command + "'") {}

  std::optional<HeadTarget> Step(const HeadInput& input) override {
    const std::string answer =
        process_.Exchange(FormatHeadInputLine(input, context_, camera_), config_.timeout_s, kMaxAnswerBytes);
    try {
      return ParseHeadAnswer(answer);
    } catch (const InputError& error) {
      throw InputError("head controller command '" + config_.command + "' at frame " + std::to_string(input.frame) + ": " +
                       error.what());
    }
  }

 private:
  CommandControllerConfig config_;
  HeadContext context_;
  camera_model::CameraModel camera_;
  LineProcess process_;
};

}  // namespace

void CommandControllerConfig::Visit(FieldVisitor& v) {
  v.Value("command", command);
  v.Value("timeout_s", timeout_s);
}

void CommandControllerConfig::ValidateOrThrow(int) const {
  if (command.empty()) throw FieldError(command, "head.command must name the controller's command line");
  if (!(timeout_s > 0.0 && timeout_s <= 3600.0)) {
    throw FieldError(timeout_s, "head.timeout_s must lie in (0, 3600], got " + ShortestText(timeout_s));
  }
}

std::unique_ptr<HeadController> MakeHeadController(const CommandControllerConfig& config, const HeadContext& context) {
  return std::make_unique<CommandController>(config, context);
}

std::string FormatHeadInputLine(const HeadInput& input, const HeadContext& context, const camera_model::CameraModel& camera) {
  nlohmann::json tracks = nlohmann::json::array();
  for (const HeadTrack& t : input.tracks) {
    nlohmann::json track = {{"id", t.id}, {"box", {t.left_px, t.top_px, t.width_px, t.height_px}}, {"confidence", t.confidence}};
    const std::optional<Direction> d = TrackDirection(camera, t, input.pan_rad, input.tilt_rad);
    track["azimuth_deg"] = d ? nlohmann::json(d->azimuth_rad * kDeg) : nlohmann::json(nullptr);
    track["elevation_deg"] = d ? nlohmann::json(d->elevation_rad * kDeg) : nlohmann::json(nullptr);
    tracks.push_back(track);
  }
  const nlohmann::json line = {{"frame", input.frame},
                               {"time_s", input.time_s},
                               {"phase", input.phase},
                               {"at_stop", input.at_stop},
                               {"pan_deg", input.pan_rad * kDeg},
                               {"tilt_deg", input.tilt_rad * kDeg},
                               {"pan_limit_deg", context.pan_limit_rad * kDeg},
                               {"tilt_limit_deg", context.tilt_limit_rad * kDeg},
                               {"image_size_px", {context.camera.width_px, context.camera.height_px}},
                               {"vip_track_id", input.vip_track_id},
                               {"tracks", tracks}};
  return line.dump();
}

HeadTarget ParseHeadAnswer(const std::string& line) {
  const std::string quoted = "'" + PrintableTail(line.size() > 80 ? line.substr(0, 80) + "..." : line, 1) + "'";
  nlohmann::json answer;
  try {
    answer = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception&) {
    throw InputError("the answer " + quoted + " is not JSON (want {\"pan_deg\": P, \"tilt_deg\": T})");
  }
  if (!answer.is_object()) throw InputError("the answer " + quoted + " is not a JSON object");
  HeadTarget target;
  for (const auto& [key, member] : {std::pair{"pan_deg", &target.pan_rad}, std::pair{"tilt_deg", &target.tilt_rad}}) {
    const auto it = answer.find(key);
    if (it == answer.end() || !it->is_number() || !std::isfinite(it->get<double>())) {
      throw InputError("the answer " + quoted + " has no finite number " + key);
    }
    *member = it->get<double>() / kDeg;
  }
  if (const auto it = answer.find("follow"); it != answer.end()) {
    if (!it->is_number_integer() || it->get<int64_t>() < 0 || it->get<int64_t>() > std::numeric_limits<int>::max()) {
      throw InputError("the answer " + quoted + ": follow must be a tracker id (an integer from 0), got " + it->dump());
    }
    target.followed_id = static_cast<int>(it->get<int64_t>());
  }
  for (const auto& [key, value] : answer.items()) {
    if (key != "pan_deg" && key != "tilt_deg" && key != "follow") {
      throw InputError("the answer " + quoted + " has an unknown key '" + key + "' (pan_deg, tilt_deg, follow)");
    }
  }
  return target;
}

}  // namespace tgrsim::head_control
