#include "camera_model/camera_intrinsics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::camera_model {
namespace {

using ::testing::MatchesRegex;

std::string ValidationError(const CameraIntrinsics& in) {
  try {
    in.ValidateOrThrow();
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

std::string YamlError(const std::string& text) {
  try {
    ParseCameraYaml(text, "seq/camera.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(CameraIntrinsicsTest, DefaultIsValid) { EXPECT_EQ(ValidationError(DefaultFisheye()), ""); }

TEST(CameraIntrinsicsTest, BadValuesAreNamed) {
  CameraIntrinsics in = DefaultFisheye();
  in.fx_px = -325.9;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: fx_px must be positive, got -325.9"));
  in = DefaultFisheye();
  in.width_px = 0;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: width_px must be at least 1, got 0"));
  in = DefaultFisheye();
  in.cx_px = 2000;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: cx_px must lie in the image .*, got 2000"));
  in = DefaultFisheye();
  in.model = ModelType::kPinhole;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: fov_deg 180 is too wide for the pinhole model.*"));
  in = DefaultFisheye();
  in.fov_deg = 360;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: fov_deg 360 is too wide for the equidistant model.*"));
  in = DefaultFisheye();
  in.fy_px = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: fy_px must be positive, got nan"));
}

TEST(CameraIntrinsicsTest, SizesAndTinyValuesAreBounded) {
  CameraIntrinsics in = DefaultFisheye();
  in.width_px = 100000;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: width_px must be at most 8192, got 100000"));
  in = DefaultFisheye();
  in.fov_deg = 1e-300;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: fov_deg must be at least 1, got 1e-300"));
  in = DefaultFisheye();
  in.fx_px = 1e-300;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: fx_px must be at least 1 px, got 1e-300"));
  in = DefaultFisheye();
  in.model = ModelType::kKannalaBrandt;
  in.fov_deg = 360;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: fov_deg 360 is too wide for the kannala_brandt model.*"));
}

TEST(CameraIntrinsicsTest, KannalaBrandtMustGrowOverTheFieldOfView) {
  CameraIntrinsics in = DefaultFisheye();
  in.model = ModelType::kKannalaBrandt;
  in.kb = {-0.2, 0.0, 0.0, 0.0};  // r' = 1 - 0.6 theta^2 reaches 0 at sqrt(1/0.6) rad = 73.97 degrees
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: kannala_brandt radius stops growing at theta 73\\.9[78].*"));
  in.fov_deg = 140.0;
  EXPECT_EQ(ValidationError(in), "");
}

TEST(CameraIntrinsicsTest, DoubleSphereFieldOfViewIsLimitedByItsParameters) {
  CameraIntrinsics in = DefaultFisheye();
  in.model = ModelType::kDoubleSphere;
  in.xi = -0.2;
  in.alpha = 0.6;
  in.fov_deg = 260;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: fov_deg 260 is too wide for double_sphere.*"));
  in.alpha = 1.5;
  EXPECT_THAT(ValidationError(in), MatchesRegex("camera: alpha must lie in \\[0, 1\\), got 1.5"));
}

TEST(CameraYamlTest, RoundTripsEveryModel) {
  CameraIntrinsics kb = DefaultFisheye(800, 600, 200.0);
  kb.model = ModelType::kKannalaBrandt;
  kb.kb = {0.01, -0.002, 0.0003, -0.00001};
  CameraIntrinsics ds = DefaultFisheye(640, 640, 180.0);
  ds.model = ModelType::kDoubleSphere;
  ds.xi = -0.25;
  ds.alpha = 0.57;
  for (const CameraIntrinsics& in : {DefaultFisheye(), kb, ds}) {
    const CameraIntrinsics back = ParseCameraYaml(FormatCameraYaml(in), "x");
    EXPECT_EQ(back.model, in.model);
    EXPECT_EQ(back.width_px, in.width_px);
    EXPECT_EQ(back.fx_px, in.fx_px);
    EXPECT_EQ(back.cy_px, in.cy_px);
    EXPECT_EQ(back.fov_deg, in.fov_deg);
    EXPECT_EQ(back.kb, in.kb);
    EXPECT_EQ(back.xi, in.xi);
    EXPECT_EQ(back.alpha, in.alpha);
  }
}

TEST(CameraYamlTest, BadFilesNameFileLineAndValue) {
  const std::string good = FormatCameraYaml(DefaultFisheye());
  EXPECT_EQ(YamlError(good), "");
  std::string text = good;
  text.replace(text.find("equidistant"), 11, "fisheye_xyz");
  EXPECT_THAT(YamlError(text), MatchesRegex("seq/camera\\.yaml:1: model must be one of pinhole, equidistant, .*, got 'fisheye_xyz'"));
  text = good;
  text.replace(text.find("fx_px: "), 7, "fx_px: -");
  EXPECT_THAT(YamlError(text), MatchesRegex("seq/camera\\.yaml:4: camera: fx_px must be positive, got -.*"));
  text = good;
  text.replace(text.find("width_px: 1024"), 14, "width_px: wide");
  EXPECT_THAT(YamlError(text), MatchesRegex("seq/camera\\.yaml:2: width_px must be a whole number, got 'wide'"));
  text = good;
  text.replace(text.find("height_px: 1024"), 15, "height_px: 0");
  EXPECT_THAT(YamlError(text), MatchesRegex("seq/camera\\.yaml:3: camera: height_px must be at least 1, got 0"));
  EXPECT_THAT(YamlError("model: equidistant\n"), MatchesRegex("seq/camera\\.yaml:1: missing key 'width_px'"));
  // a model's own keys are required with it, and a bad one is located at its line
  EXPECT_THAT(YamlError(good.substr(0, good.find("\nfov_deg")) + "\nfov_deg: 185\nmodel_extra: 1\n"),
              MatchesRegex("seq/camera\\.yaml:9: unknown key 'model_extra'"));
  text = good;
  text.replace(text.find("equidistant"), 11, "double_sphere");
  EXPECT_THAT(YamlError(text), MatchesRegex("seq/camera\\.yaml:1: missing key 'xi'"));
  EXPECT_THAT(YamlError(text + "xi: 2\nalpha: 0.5\n"), MatchesRegex("seq/camera\\.yaml:9: camera: xi must lie in \\(-1, 1\\], got 2"));
  EXPECT_THAT(YamlError("model: [unclosed\n"), MatchesRegex("seq/camera\\.yaml:[0-9]+: YAML syntax: .*"));
  EXPECT_THAT(YamlError(good + "fx_px: 1e9\n"), MatchesRegex("seq/camera\\.yaml:9: key 'fx_px' is given twice"));
  EXPECT_THAT(YamlError(good + "focal: 3\n"), MatchesRegex("seq/camera\\.yaml:9: unknown key 'focal'"));
  EXPECT_THAT(YamlError(good + "---\n" + good), MatchesRegex("seq/camera\\.yaml: expected one YAML document, found 2"));
}

}  // namespace
}  // namespace tgrsim::camera_model
