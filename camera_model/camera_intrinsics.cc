#include "camera_model/camera_intrinsics.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/input_error.h"
#include "common/yaml_fields.h"

namespace tgrsim::camera_model {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr int kMonotonicSamples = 4096;  // samples of r'(theta) checked for Kannala-Brandt
constexpr int kMaxImageSidePx = 8192;    // the renderer's off-screen buffer limit on llvmpipe
constexpr double kMinFocalPx = 1.0;
constexpr double kMinFovDeg = 1.0;

std::string Number(double value) { return ShortestText(value); }

bool Finite(double value) { return std::isfinite(value); }

// dr/dtheta of the Kannala-Brandt radius theta (1 + k1 theta^2 + ... + k4 theta^8), over f.
double KbRadiusDerivative(const std::array<double, 4>& k, double theta) {
  const double t2 = theta * theta;
  return 1.0 + t2 * (3.0 * k[0] + t2 * (5.0 * k[1] + t2 * (7.0 * k[2] + t2 * 9.0 * k[3])));
}

// Largest angle off the axis the double sphere model can project (Usenko et al. 2018, eq. 43).
double DoubleSphereMaxTheta(double xi, double alpha) {
  const double w1 = alpha <= 0.5 ? alpha / (1.0 - alpha) : (1.0 - alpha) / alpha;
  const double w2 = (w1 + xi) / std::sqrt(2.0 * w1 * xi + xi * xi + 1.0);
  return std::acos(std::clamp(-w2, -1.0, 1.0));
}

}  // namespace

const NameTable<ModelType>& NamesOf(ModelType) {
  static const NameTable<ModelType> kNames = {{ModelType::kPinhole, "pinhole"},
                                              {ModelType::kEquidistant, "equidistant"},
                                              {ModelType::kKannalaBrandt, "kannala_brandt"},
                                              {ModelType::kDoubleSphere, "double_sphere"}};
  return kNames;
}

std::string_view ModelName(ModelType type) { return NamesOf(type).Name(type); }

double CameraIntrinsics::MaxTheta() const { return 0.5 * fov_deg * kDegToRad; }

void CameraIntrinsics::ValidateOrThrow() const {
  if (width_px < 1) throw FieldError(width_px, "camera: width_px must be at least 1, got " + std::to_string(width_px));
  if (height_px < 1) throw FieldError(height_px, "camera: height_px must be at least 1, got " + std::to_string(height_px));
  if (width_px > kMaxImageSidePx) {
    throw FieldError(width_px,
                     "camera: width_px must be at most " + std::to_string(kMaxImageSidePx) + ", got " + std::to_string(width_px));
  }
  if (height_px > kMaxImageSidePx) {
    throw FieldError(
        height_px, "camera: height_px must be at most " + std::to_string(kMaxImageSidePx) + ", got " + std::to_string(height_px));
  }
  if (!Finite(fx_px) || fx_px <= 0.0) throw FieldError(fx_px, "camera: fx_px must be positive, got " + Number(fx_px));
  if (!Finite(fy_px) || fy_px <= 0.0) throw FieldError(fy_px, "camera: fy_px must be positive, got " + Number(fy_px));
  if (fx_px < kMinFocalPx) throw FieldError(fx_px, "camera: fx_px must be at least 1 px, got " + Number(fx_px));
  if (fy_px < kMinFocalPx) throw FieldError(fy_px, "camera: fy_px must be at least 1 px, got " + Number(fy_px));
  if (!Finite(cx_px) || cx_px < -0.5 || cx_px > width_px - 0.5) {
    throw FieldError(cx_px, "camera: cx_px must lie in the image (-0.5.." + Number(width_px - 0.5) + "), got " + Number(cx_px));
  }
  if (!Finite(cy_px) || cy_px < -0.5 || cy_px > height_px - 0.5) {
    throw FieldError(cy_px, "camera: cy_px must lie in the image (-0.5.." + Number(height_px - 0.5) + "), got " + Number(cy_px));
  }
  if (!Finite(fov_deg) || fov_deg < kMinFovDeg) {
    throw FieldError(fov_deg, "camera: fov_deg must be at least 1, got " + Number(fov_deg));
  }
  switch (model) {
    case ModelType::kPinhole:
      if (fov_deg >= 180.0) {
        throw FieldError(fov_deg, "camera: fov_deg " + Number(fov_deg) + " is too wide for the pinhole model (must be < 180)");
      }
      break;
    case ModelType::kEquidistant:
      if (fov_deg >= 360.0) {
        throw FieldError(fov_deg,
                         "camera: fov_deg " + Number(fov_deg) + " is too wide for the equidistant model (must be < 360)");
      }
      break;
    case ModelType::kKannalaBrandt: {
      for (size_t k = 0; k < kb.size(); ++k) {
        if (!Finite(kb[k])) throw FieldError(kb, "camera: kb[" + std::to_string(k) + "] is not finite");
      }
      if (fov_deg >= 360.0) {
        throw FieldError(fov_deg,
                         "camera: fov_deg " + Number(fov_deg) + " is too wide for the kannala_brandt model (must be < 360)");
      }
      // the radius must grow with theta over the whole field of view, or unprojection is ambiguous
      const double max_theta = MaxTheta();
      for (int i = 0; i <= kMonotonicSamples; ++i) {
        const double theta = max_theta * i / kMonotonicSamples;
        if (!(KbRadiusDerivative(kb, theta) > 0.0)) {
          throw FieldError(fov_deg, "camera: kannala_brandt radius stops growing at theta " + Number(theta / kDegToRad) +
                                        " deg, inside fov_deg " + Number(fov_deg) + "; reduce fov_deg or fix kb");
        }
      }
      break;
    }
    case ModelType::kDoubleSphere: {
      if (!Finite(xi) || xi <= -1.0 || xi > 1.0) throw FieldError(xi, "camera: xi must lie in (-1, 1], got " + Number(xi));
      if (!Finite(alpha) || alpha < 0.0 || alpha >= 1.0) {
        throw FieldError(alpha, "camera: alpha must lie in [0, 1), got " + Number(alpha));
      }
      const double limit_deg = 2.0 * DoubleSphereMaxTheta(xi, alpha) / kDegToRad;
      if (fov_deg >= limit_deg) {
        throw FieldError(fov_deg, "camera: fov_deg " + Number(fov_deg) + " is too wide for double_sphere with xi " + Number(xi) +
                                      ", alpha " + Number(alpha) + " (must be < " + Number(limit_deg) + ")");
      }
      break;
    }
  }
}

CameraIntrinsics WidestFieldOfView(const CameraIntrinsics& intrinsics) {
  intrinsics.ValidateOrThrow();
  CameraIntrinsics wide = intrinsics;
  switch (intrinsics.model) {
    case ModelType::kPinhole: wide.fov_deg = 178.0; break;
    case ModelType::kEquidistant: wide.fov_deg = 350.0; break;
    case ModelType::kKannalaBrandt: {
      // the first theta (up to 175 degrees) where r'(theta) stops being positive, less a margin
      constexpr double kLimitDeg = 175.0;
      double last_good_deg = 0.0;
      for (int i = 0; i <= kMonotonicSamples; ++i) {
        const double theta_deg = kLimitDeg * i / kMonotonicSamples;
        if (!(KbRadiusDerivative(intrinsics.kb, theta_deg * kDegToRad) > 0.0)) break;
        last_good_deg = theta_deg;
      }
      wide.fov_deg = 2.0 * (last_good_deg - kLimitDeg / kMonotonicSamples);
      break;
    }
    case ModelType::kDoubleSphere:
      wide.fov_deg = 2.0 * DoubleSphereMaxTheta(intrinsics.xi, intrinsics.alpha) / kDegToRad - 2.0;
      break;
  }
  wide.fov_deg = std::max(wide.fov_deg, intrinsics.fov_deg);
  wide.ValidateOrThrow();
  return wide;
}

CameraIntrinsics DefaultFisheye(int width_px, int height_px, double fov_deg) {
  CameraIntrinsics intrinsics;
  intrinsics.model = ModelType::kEquidistant;
  intrinsics.width_px = width_px;
  intrinsics.height_px = height_px;
  intrinsics.fov_deg = fov_deg;
  const double radius_px = 0.5 * std::min(width_px, height_px);
  intrinsics.fx_px = radius_px / intrinsics.MaxTheta();
  intrinsics.fy_px = intrinsics.fx_px;
  intrinsics.cx_px = 0.5 * (width_px - 1);
  intrinsics.cy_px = 0.5 * (height_px - 1);
  return intrinsics;
}

void UseDefaultFocalAndCentre(CameraIntrinsics& intrinsics) {
  const CameraIntrinsics d = DefaultFisheye(intrinsics.width_px, intrinsics.height_px, intrinsics.fov_deg);
  intrinsics.fx_px = d.fx_px;
  intrinsics.fy_px = d.fy_px;
  intrinsics.cx_px = d.cx_px;
  intrinsics.cy_px = d.cy_px;
}

CameraIntrinsics ParseCameraYaml(std::string_view text, std::string_view file_label) {
  const std::string label(file_label);
  const YAML::Node root = LoadOneYamlDocument(text, label);
  YamlReader reader(root, label, "a map of camera intrinsics");
  CameraIntrinsics in;
  // camera.yaml spells every value out: nothing here falls back to a default
  reader.Require({"model", "width_px", "height_px", "fx_px", "fy_px", "cx_px", "cy_px", "fov_deg"});
  reader.Choice("model", in.model);
  reader.Value("width_px", in.width_px);
  reader.Value("height_px", in.height_px);
  reader.Value("fx_px", in.fx_px);
  reader.Value("fy_px", in.fy_px);
  reader.Value("cx_px", in.cx_px);
  reader.Value("cy_px", in.cy_px);
  reader.Value("fov_deg", in.fov_deg);
  if (in.model == ModelType::kKannalaBrandt) reader.Require({"kb"});
  if (in.model == ModelType::kDoubleSphere) reader.Require({"xi", "alpha"});
  reader.Value("kb", in.kb);
  reader.Value("xi", in.xi);
  reader.Value("alpha", in.alpha);
  reader.Finish();
  ValidateAtKeyLine(reader, [&] { in.ValidateOrThrow(); });
  return in;
}

CameraIntrinsics ReadCameraYaml(const std::filesystem::path& path) { return ParseCameraYaml(ReadTextFile(path), path.string()); }

std::string FormatCameraYaml(const CameraIntrinsics& in) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  out << YAML::Key << "model" << YAML::Value << std::string(ModelName(in.model));
  out << YAML::Key << "width_px" << YAML::Value << in.width_px;
  out << YAML::Key << "height_px" << YAML::Value << in.height_px;
  out << YAML::Key << "fx_px" << YAML::Value << in.fx_px;
  out << YAML::Key << "fy_px" << YAML::Value << in.fy_px;
  out << YAML::Key << "cx_px" << YAML::Value << in.cx_px;
  out << YAML::Key << "cy_px" << YAML::Value << in.cy_px;
  out << YAML::Key << "fov_deg" << YAML::Value << in.fov_deg;
  if (in.model == ModelType::kKannalaBrandt) {
    out << YAML::Key << "kb" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double k : in.kb) out << k;
    out << YAML::EndSeq;
  }
  if (in.model == ModelType::kDoubleSphere) {
    out << YAML::Key << "xi" << YAML::Value << in.xi;
    out << YAML::Key << "alpha" << YAML::Value << in.alpha;
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace tgrsim::camera_model
