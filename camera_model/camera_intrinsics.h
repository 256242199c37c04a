#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "common/name_table.h"

namespace tgrsim::camera_model {

// Projection models.
enum class ModelType {
  kPinhole,        // u = fx x/z + cx; field of view below 180 degrees
  kEquidistant,    // r = f theta (the default 180-degree fisheye)
  kKannalaBrandt,  // r = f (theta + k1 theta^3 + k2 theta^5 + k3 theta^7 + k4 theta^9), any theta
  kDoubleSphere,   // Usenko, Demmel, Cremers 2018, parameters xi and alpha
};

// "pinhole", "equidistant", "kannala_brandt", "double_sphere".
const NameTable<ModelType>& NamesOf(ModelType);

// Returns the model's name in that table.
std::string_view ModelName(ModelType type);

// Intrinsics of one camera. Pixel coordinates follow OpenCV: the centre of pixel (i, j) is at
// u = i, v = j, so the centre of a W x H image is ((W - 1) / 2, (H - 1) / 2). The optical frame C
// looks along +Cz with +Cx right and +Cy down.
struct CameraIntrinsics {
  ModelType model{ModelType::kEquidistant};
  int width_px{1024};
  int height_px{1024};
  double fx_px{0.0};  // focal length along u (px)
  double fy_px{0.0};  // focal length along v (px)
  double cx_px{0.0};  // principal point (px)
  double cy_px{0.0};
  double fov_deg{180.0};       // full field of view: rays up to fov_deg / 2 off the optical axis are valid
  std::array<double, 4> kb{};  // Kannala-Brandt k1..k4 (unused by other models)
  double xi{0.0};              // double sphere xi
  double alpha{0.0};           // double sphere alpha in [0, 1]

  // Throws InputError naming the first bad value: sizes outside 1..8192, focal lengths below 1 px
  // or not finite, a principal point outside the image, a field of view below 1 degree or above
  // what the model supports (pinhole < 180, equidistant < 360, Kannala-Brandt < 360 with r(theta)
  // increasing over it, double sphere within its projection's valid cone), NaN anywhere.
  void ValidateOrThrow() const;

  // Returns the largest valid angle off the optical axis (rad): fov_deg / 2.
  double MaxTheta() const;
};

// The default camera: 180-degree equidistant fisheye, width x height image with the image circle
// inscribed (f = min(width, height) / 2 / (pi / 2)), principal point at the image centre.
CameraIntrinsics DefaultFisheye(int width_px = 1024, int height_px = 1024, double fov_deg = 180.0);

// Sets fx, fy, cx, cy to DefaultFisheye's for the intrinsics' own size and field of view (a
// scenario's camera, or one resized, before any focal length of its own is applied).
void UseDefaultFocalAndCentre(CameraIntrinsics& intrinsics);

// Returns the same camera with its field of view opened as wide as its model stays one-to-one
// (pinhole 178 degrees, equidistant 350, Kannala-Brandt up to where r(theta) stops growing, at most
// 350, double sphere 1 degree inside its valid cone), never narrower than the camera's own. This is
// the "extended image plane" on which the ground truth measures the part of a person that the
// field of view or the image cuts off (sim/ground_truth.h): the model's own projection, continued.
CameraIntrinsics WidestFieldOfView(const CameraIntrinsics& intrinsics);

// Reads intrinsics from YAML (keys as FormatCameraYaml writes them); throws InputError naming the
// file, line and value for a missing, unknown or repeated key, a wrong type, an unknown model, more
// than one document, or invalid intrinsics.
CameraIntrinsics ReadCameraYaml(const std::filesystem::path& path);

// Parses YAML text (see ReadCameraYaml); file_label names it in messages.
CameraIntrinsics ParseCameraYaml(std::string_view text, std::string_view file_label);

// Returns the YAML text of the intrinsics (camera.yaml beside every generated sequence).
std::string FormatCameraYaml(const CameraIntrinsics& intrinsics);

}  // namespace tgrsim::camera_model
