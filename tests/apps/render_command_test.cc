// Runs `tgrsim render` as users do: images written on success; bad intrinsics give exit code 2,
// one message, and no output folder.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using ::testing::MatchesRegex;

std::string Slurp(const fs::path& path) {
  std::ifstream stream(path);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

class RenderCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("tgrsim_render_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Runs tgrsim render with a camera file holding `camera_yaml`; returns the exit code, fills err.
  int Render(const std::string& camera_yaml, std::string* err) const {
    std::ofstream(root_ / "camera.yaml") << camera_yaml;
    const std::string command = std::string(TGRSIM_BINARY) + " render --model " TGRSIM_SCENES_DIR "/test_room.xml" +
                                " --camera " + (root_ / "camera.yaml").string() + " --out " + Out().string() + " >" +
                                (root_ / "out.txt").string() + " 2>" + (root_ / "err.txt").string();
    const int status = std::system(command.c_str());
    *err = Slurp(root_ / "err.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  fs::path Out() const { return root_ / "images"; }

  static std::string Camera(const std::string& model, const std::string& fx, const std::string& fov,
                            const std::string& width) {
    return "model: " + model + "\nwidth_px: " + width + "\nheight_px: 512\nfx_px: " + fx + "\nfy_px: 163\n" +
           "cx_px: 255.5\ncy_px: 255.5\nfov_deg: " + fov + "\n";
  }

  void ExpectBadInput(const std::string& yaml, const std::string& regex) const {
    std::string err;
    EXPECT_EQ(Render(yaml, &err), 2) << err;
    EXPECT_THAT(err, MatchesRegex("tgrsim: .*camera\\.yaml" + regex + "\n"));
    EXPECT_FALSE(fs::exists(Out()));
  }

  fs::path root_;
};

TEST_F(RenderCommandTest, WritesTheImagesAndTheCamera) {
  std::string err;
  ASSERT_EQ(Render(Camera("equidistant", "163", "180", "512"), &err), 0) << err;
  for (const char* name : {"fisheye_rgb.png", "fisheye_range.png", "fisheye_range_mm.png", "fisheye_instance.png",
                           "camera.yaml"}) {
    EXPECT_TRUE(fs::exists(Out() / name)) << name;
  }
}

TEST_F(RenderCommandTest, NegativeFocalLength) {
  ExpectBadInput(Camera("equidistant", "-163", "180", "512"), ": camera: fx_px must be positive, got -163");
}

TEST_F(RenderCommandTest, UnknownModel) {
  ExpectBadInput(Camera("fisheye62", "163", "180", "512"), ":1: model 'fisheye62' is unknown.*");
}

TEST_F(RenderCommandTest, FieldOfViewBeyondTheModel) {
  ExpectBadInput(Camera("pinhole", "163", "200", "512"), ": camera: fov_deg 200 is too wide for the pinhole model.*");
  ExpectBadInput(Camera("equidistant", "163", "300", "512"), ": camera: fov_deg 300 is beyond what the cube-map renderer covers.*");
}

TEST_F(RenderCommandTest, ZeroImageSize) {
  ExpectBadInput(Camera("equidistant", "163", "180", "0"), ": camera: width_px must be at least 1, got 0");
}

}  // namespace
