#include "apps/render_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "apps/commands.h"
#include "camera_model/camera_intrinsics.h"
#include "camera_model/cube_map.h"
#include "common/input_error.h"
#include "common/staged_folder.h"
#include "sim/fisheye_renderer.h"
#include "sim/frames.h"
#include "sim/mujoco_model.h"
#include "sim/render_images.h"

namespace tgrsim::apps {
namespace {

namespace fs = std::filesystem;

// Everything `tgrsim render` reads from its command line.
struct RenderArguments {
  std::string model;
  std::string camera;  // camera.yaml; empty: the default 180-degree 1024 x 1024 fisheye
  std::vector<double> position_m{0.0, 0.0, 1.3};
  double yaw_deg{0.0};
  double pitch_deg{0.0};
  int face_size_px{512};
  bool pinhole{false};
  std::string out;
};

// Optical camera pose: at position, looking along world +x turned by yaw (about +z) and pitched up.
Eigen::Isometry3d CameraPose(const RenderArguments& args) {
  const Eigen::Matrix3d R_WC0 = sim::ForwardLookingOpticalRotation();  // looking along +Wx
  constexpr double kDeg = std::numbers::pi / 180.0;
  const Eigen::Matrix3d R_yaw = Eigen::AngleAxisd(args.yaw_deg * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // pitch up about the camera's own +Cx axis (turning +Cz toward -Cy, which is up)
  const Eigen::Matrix3d R_pitch = Eigen::AngleAxisd(args.pitch_deg * kDeg, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = R_yaw * R_WC0 * R_pitch;
  X_WC.translation() = Eigen::Vector3d(args.position_m[0], args.position_m[1], args.position_m[2]);
  return X_WC;
}

// Files a render folder holds; an existing --out folder is replaced only if it holds nothing else.
constexpr const char* kOutputFiles[] = {"camera.yaml",          "fisheye_rgb.png",      "fisheye_range.png",
                                        "fisheye_range_mm.png", "fisheye_instance.png", "pinhole_rgb.png"};

// Returns the normalised output folder; refuses one that exists with other content, or that holds
// the working directory.
fs::path OutputFolder(const std::string& argument) {
  fs::path out = fs::absolute(argument).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();  // "dir/" names dir
  std::error_code error;
  const fs::path cwd = fs::current_path(error).lexically_normal();
  const auto [mismatch, unused] = std::mismatch(out.begin(), out.end(), cwd.begin(), cwd.end());
  if (mismatch == out.end()) {
    throw InputError("render: --out " + argument + " is the working directory or holds it; pick a new folder");
  }
  if (fs::exists(out, error)) {
    if (!fs::is_directory(out, error)) throw InputError(out.string() + ": exists and is not a folder");
    for (const auto& entry : fs::directory_iterator(out, error)) {
      const std::string name = entry.path().filename().string();
      if (std::find(std::begin(kOutputFiles), std::end(kOutputFiles), name) == std::end(kOutputFiles)) {
        throw InputError(out.string() + ": exists and holds " + name +
                         ", which is not a tgrsim render output; remove it or pick another --out");
      }
    }
  }
  return out;
}

void RunRender(const RenderArguments& args) {
  if (args.position_m.size() != 3) {
    throw InputError("render: --position needs 3 values x,y,z (m), got " + std::to_string(args.position_m.size()));
  }
  for (const double value : args.position_m) {
    if (!std::isfinite(value)) throw InputError("render: --position values must be finite");
  }
  if (!std::isfinite(args.yaw_deg)) throw InputError("render: --yaw-deg must be finite, got " + ShortestText(args.yaw_deg));
  if (!std::isfinite(args.pitch_deg)) {
    throw InputError("render: --pitch-deg must be finite, got " + ShortestText(args.pitch_deg));
  }
  sim::RendererConfig config;
  config.face_size_px = args.face_size_px;
  config.ValidateOrThrow();
  const fs::path out = OutputFolder(args.out);
  const camera_model::CameraIntrinsics intrinsics =
      args.camera.empty() ? camera_model::DefaultFisheye() : camera_model::ReadCameraYaml(args.camera);
  if (intrinsics.fov_deg > camera_model::kMaxCubeMapFovDeg) {
    throw InputError((args.camera.empty() ? std::string("render") : args.camera) + ": camera: fov_deg " +
                     ShortestText(intrinsics.fov_deg) + " is beyond what the cube-map renderer covers (" +
                     ShortestText(camera_model::kMaxCubeMapFovDeg) + ")");
  }
  sim::ModelPtr model = sim::LoadModelFromFile(args.model);
  sim::DataPtr data = sim::MakeData(*model);
  sim::FisheyeRenderer renderer(*model, intrinsics, config);

  const auto start = std::chrono::steady_clock::now();
  const Eigen::Isometry3d X_WC = CameraPose(args);
  const sim::FisheyeImages images = renderer.Render(*data, X_WC);
  const double render_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  // write everything into a staging folder beside the target, then move it into place
  StagedFolder folder(out);
  sim::WriteFisheyeImages(images, folder.path());
  WriteFileAtomically(folder.path() / "camera.yaml", camera_model::FormatCameraYaml(intrinsics));
  if (args.pinhole) {
    const cv::Mat pinhole = renderer.RenderPinhole(*data, X_WC, 90.0, intrinsics.width_px, intrinsics.height_px);
    cv::Mat bgr;
    cv::cvtColor(pinhole, bgr, cv::COLOR_RGB2BGR);
    if (!cv::imwrite((folder.path() / "pinhole_rgb.png").string(), bgr)) throw InputError("pinhole_rgb.png: cannot be written");
  }
  folder.Commit();
  char line[160];
  std::snprintf(line, sizeof(line), "Rendered %d x %d fisheye (%s, %.0f deg) in %.1f ms; wrote %s\n", intrinsics.width_px,
                intrinsics.height_px, std::string(camera_model::ModelName(intrinsics.model)).c_str(), intrinsics.fov_deg,
                render_ms, out.string().c_str());
  std::cout << line;
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* render = app.add_subcommand("render", std::string(CommandSummary("render")));
  render->add_option("--model", args->model, "MJCF scene file")->required();
  render->add_option("--camera", args->camera, "camera.yaml (default: 180-degree equidistant, 1024 x 1024)");
  render->add_option("--position", args->position_m, "camera position x,y,z (m)")->delimiter(',')->capture_default_str();
  render->add_option("--yaw-deg", args->yaw_deg, "turn left from world +x (deg)")->capture_default_str();
  render->add_option("--pitch-deg", args->pitch_deg, "tilt up (deg)")->capture_default_str();
  render->add_option("--face-size", args->face_size_px, "cube face size W (px)")->capture_default_str();
  render->add_flag("--pinhole", args->pinhole, "also write a 90-degree pinhole image of the same size");
  render->add_option("--out", args->out, "output folder (replaced when complete)")->required();
  render->callback([args] { RunRender(*args); });
}

}  // namespace tgrsim::apps
