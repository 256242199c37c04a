// Runs `tgrsim render` as users do: images written on success; bad intrinsics give exit code 2,
// one message, and no output folder.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "tests/apps/cli_test_support.h"

namespace {

namespace fs = std::filesystem;
using ::testing::MatchesRegex;

using tgrsim::testing::Slurp;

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

  // Runs tgrsim render with free arguments, stdin closed and a time limit; returns the exit code.
  int RenderWith(const std::string& args, std::string* err) const {
    const std::string command = "timeout 60 " + std::string(TGRSIM_BINARY) + " render " + args + " </dev/null >" +
                                (root_ / "out.txt").string() + " 2>" + (root_ / "err.txt").string();
    const int status = std::system(command.c_str());
    *err = Slurp(root_ / "err.txt");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  static std::string Camera(const std::string& model, const std::string& fx, const std::string& fov, const std::string& width) {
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
  for (const char* name :
       {"fisheye_rgb.png", "fisheye_range.png", "fisheye_range_mm.png", "fisheye_instance.png", "camera.yaml"}) {
    EXPECT_TRUE(fs::exists(Out() / name)) << name;
  }
}

TEST_F(RenderCommandTest, NegativeFocalLength) {
  ExpectBadInput(Camera("equidistant", "-163", "180", "512"), ":4: camera: fx_px must be positive, got -163");
}

TEST_F(RenderCommandTest, UnknownModel) {
  ExpectBadInput(Camera("fisheye62", "163", "180", "512"), ":1: model must be one of .*, got 'fisheye62'");
}

TEST_F(RenderCommandTest, FieldOfViewBeyondTheModel) {
  ExpectBadInput(Camera("pinhole", "163", "200", "512"), ":8: camera: fov_deg 200 is too wide for the pinhole model.*");
  ExpectBadInput(Camera("equidistant", "163", "300", "512"),
                 ": camera: fov_deg 300 is beyond what the cube-map renderer covers.*");
}

TEST_F(RenderCommandTest, ZeroImageSize) {
  ExpectBadInput(Camera("equidistant", "163", "180", "0"), ":2: camera: width_px must be at least 1, got 0");
}

TEST_F(RenderCommandTest, EmptyModelIsBadInputAndNeverWaitsOnStdin) {
  std::ofstream(root_ / "empty.xml") << "";
  std::string err;
  EXPECT_EQ(RenderWith("--model " + (root_ / "empty.xml").string() + " --out " + Out().string(), &err), 2) << err;
  EXPECT_THAT(err, MatchesRegex("tgrsim: .*empty\\.xml: the MJCF model is empty\n"));
  EXPECT_FALSE(fs::exists(root_ / "MUJOCO_LOG.TXT"));
  std::ofstream(root_ / "broken.xml") << "<mujoco><worldbody><geom type='box'/></worldbody>";
  EXPECT_EQ(RenderWith("--model " + (root_ / "broken.xml").string() + " --out " + Out().string(), &err), 2) << err;
  EXPECT_THAT(err, MatchesRegex("tgrsim: .*broken\\.xml: MuJoCo cannot compile the model.*\n"));
}

TEST_F(RenderCommandTest, ForeignOutputFolderIsNeverReplaced) {
  fs::create_directories(Out());
  std::ofstream(Out() / "notes.txt") << "keep me";
  std::string err;
  EXPECT_EQ(RenderWith("--model " TGRSIM_SCENES_DIR "/test_room.xml --face-size 64 --out " + Out().string(), &err), 2);
  EXPECT_THAT(err, MatchesRegex("tgrsim: .*images: exists and holds notes\\.txt, which is not a tgrsim render output.*\n"));
  EXPECT_EQ(Slurp(Out() / "notes.txt"), "keep me");
  // the working directory is never a target
  const std::string command = "cd " + root_.string() + " && " + TGRSIM_BINARY +
                              " render --model " TGRSIM_SCENES_DIR "/test_room.xml --out . </dev/null 2>/dev/null";
  EXPECT_NE(std::system(command.c_str()), 0);
  EXPECT_TRUE(fs::exists(Out() / "notes.txt"));
}

TEST_F(RenderCommandTest, TrailingSlashAndRerunReplaceAnEarlierRender) {
  std::string err;
  const std::string args = "--model " TGRSIM_SCENES_DIR "/test_room.xml --face-size 64 --out " + Out().string() + "/";
  ASSERT_EQ(RenderWith(args, &err), 0) << err;
  ASSERT_EQ(RenderWith(args, &err), 0) << err;
  EXPECT_TRUE(fs::exists(Out() / "fisheye_rgb.png"));
  for (const auto& entry : fs::directory_iterator(root_)) {
    EXPECT_EQ(entry.path().filename().string().find("tgrsim-"), std::string::npos) << entry.path();
  }
}

TEST_F(RenderCommandTest, BadFlagsAreNamed) {
  std::string err;
  const std::string model = "--model " TGRSIM_SCENES_DIR "/test_room.xml --out " + Out().string();
  EXPECT_EQ(RenderWith(model + " --face-size 3", &err), 2);
  EXPECT_THAT(err, MatchesRegex("tgrsim: renderer\\.face_size_px must be even and within 16\\.\\.2048, got 3\n"));
  EXPECT_EQ(RenderWith(model + " --yaw-deg nan", &err), 2);
  EXPECT_THAT(err, MatchesRegex("tgrsim: render: --yaw-deg must be finite, got nan\n"));
  EXPECT_EQ(RenderWith(model + " --position 1,2", &err), 2);
  EXPECT_FALSE(fs::exists(Out()));
}

TEST_F(RenderCommandTest, HugeImageIsRejectedBeforeAnyWork) {
  ExpectBadInput(Camera("equidistant", "163", "180", "1000000"), ":2: camera: width_px must be at most 8192, got 1000000");
}

}  // namespace
