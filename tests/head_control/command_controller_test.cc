// The external head controller: its answer parser and input line against JSON written and read
// here, and real /bin/sh commands that steer, exit, hang, print garbage or never end their line
// (the process checked gone with kill(2) afterwards).
#include "head_control/command_controller.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <set>
#include <string>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "camera_model/camera_intrinsics.h"
#include "common/input_error.h"
#include "head_control/head_geometry.h"

namespace tgrsim::head_control {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr double kCmdDeg = std::numbers::pi / 180.0;

// The InputError's message of what `run` throws, or "no error".
std::string CmdErrorOf(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

// ---- ParseHeadAnswer

TEST(ParseHeadAnswerTest, DegreesInRadiansOut) {
  const HeadTarget target = ParseHeadAnswer(R"({"pan_deg": 10, "tilt_deg": -5})");
  EXPECT_DOUBLE_EQ(target.pan_rad, 10.0 * kCmdDeg);
  EXPECT_DOUBLE_EQ(target.tilt_rad, -5.0 * kCmdDeg);
  EXPECT_EQ(target.followed_id, 0);
  const HeadTarget follow = ParseHeadAnswer(R"({"tilt_deg": 0.5, "follow": 3, "pan_deg": -120.25})");
  EXPECT_DOUBLE_EQ(follow.pan_rad, -120.25 * kCmdDeg);
  EXPECT_DOUBLE_EQ(follow.tilt_rad, 0.5 * kCmdDeg);
  EXPECT_EQ(follow.followed_id, 3);
  EXPECT_DOUBLE_EQ(ParseHeadAnswer("  {\"pan_deg\": 1e1, \"tilt_deg\": 0}  ").pan_rad, 10.0 * kCmdDeg);
}

TEST(ParseHeadAnswerTest, AnythingElseIsRefusedNamingWhatIsWrong) {
  const std::pair<const char*, const char*> cases[] = {
      {"hello", "is not JSON"},
      {"", "is not JSON"},
      {R"({"pan_deg": 10, "tilt_deg": 0)", "is not JSON"},      // cut short
      {R"({"pan_deg": NaN, "tilt_deg": 0})", "is not JSON"},    // JSON has no NaN
      {R"({"pan_deg": 1e999, "tilt_deg": 0})", "is not JSON"},  // nor infinities
      {"[10, 0]", "is not a JSON object"},
      {"12", "is not a JSON object"},
      {R"({"tilt_deg": 0})", "has no finite number pan_deg"},
      {R"({"pan_deg": "10", "tilt_deg": 0})", "has no finite number pan_deg"},
      {R"({"pan_deg": null, "tilt_deg": 0})", "has no finite number pan_deg"},
      {R"({"pan_deg": 10})", "has no finite number tilt_deg"},
      {R"({"pan_deg": 10, "tilt_deg": true})", "has no finite number tilt_deg"},
      {R"({"pan_deg": 10, "tilt_deg": 0, "speed": 2})", "has an unknown key 'speed'"},
      {R"({"pan_deg": 10, "tilt_deg": 0, "follow": 2.5})", "follow must be a tracker id"},
      {R"({"pan_deg": 10, "tilt_deg": 0, "follow": "3"})", "follow must be a tracker id"},
  };
  for (const auto& [answer, why] : cases) {
    const std::string message = CmdErrorOf([&] { ParseHeadAnswer(answer); });
    EXPECT_THAT(message, HasSubstr(why)) << answer;
    EXPECT_THAT(message, HasSubstr(std::string("the answer '") + answer)) << answer;  // quoted
  }
  // a long answer is quoted cut short
  const std::string long_answer = R"({"pan_deg": 10, "tilt_deg": 0, "comment": ")" + std::string(500, 'x') + "\"}";
  const std::string message = CmdErrorOf([&] { ParseHeadAnswer(long_answer); });
  EXPECT_THAT(message, HasSubstr("unknown key 'comment'"));
  EXPECT_LT(message.size(), 300u) << message;
}

// A tracker id too large for an int must not come out as another (small) id.
TEST(ParseHeadAnswerTest, AFollowIdBeyondTheIntRangeIsRefused) {
  const std::string answer = R"({"pan_deg": 0, "tilt_deg": 0, "follow": 4294967299})";  // 2^32 + 3
  const std::string message = CmdErrorOf([&] {
    const HeadTarget target = ParseHeadAnswer(answer);
    ADD_FAILURE() << "follow 4294967299 was read as the tracker id " << target.followed_id;
  });
  if (message != "no error") {
    EXPECT_THAT(message, HasSubstr("follow must be a tracker id"));
  }
}

// ---- FormatHeadInputLine

TEST(FormatHeadInputLineTest, OneJsonObjectWithTheDocumentedKeys) {
  const HeadContext context{camera_model::DefaultFisheye(), 170.0 * kCmdDeg, 35.0 * kCmdDeg, 25.0};
  const camera_model::CameraModel camera(context.camera);
  HeadInput input;
  input.frame = 12;
  input.time_s = 0.48;
  input.phase = "dwell_E2";
  input.at_stop = true;
  input.pan_rad = 20.0 * kCmdDeg;
  input.tilt_rad = -5.0 * kCmdDeg;
  input.vip_track_id = 4;
  // track 4 at azimuth 30 deg, elevation 10 deg; track 6 with its centre outside the image circle
  const Eigen::Vector3d ray(std::cos(10.0 * kCmdDeg) * std::cos(30.0 * kCmdDeg),
                            std::cos(10.0 * kCmdDeg) * std::sin(30.0 * kCmdDeg), std::sin(10.0 * kCmdDeg));
  const camera_model::Projection p = ProjectRay_R(camera, ray, input.pan_rad, input.tilt_rad);
  ASSERT_TRUE(p.valid);
  input.tracks = {{4, p.uv_px.x() - 20.0, p.uv_px.y() - 40.0, 40.0, 80.0, 0.75}, {6, 0.0, 0.0, 8.0, 8.0, 0.5}};
  const std::string line = FormatHeadInputLine(input, context, camera_model::CameraModel(context.camera));
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const nlohmann::json json = nlohmann::json::parse(line);
  ASSERT_TRUE(json.is_object());
  std::set<std::string> keys;
  for (const auto& [key, value] : json.items()) keys.insert(key);
  EXPECT_EQ(keys, (std::set<std::string>{"frame", "time_s", "phase", "at_stop", "pan_deg", "tilt_deg", "pan_limit_deg",
                                         "tilt_limit_deg", "image_size_px", "vip_track_id", "tracks"}));
  EXPECT_EQ(json["frame"], 12);
  EXPECT_DOUBLE_EQ(json["time_s"].get<double>(), 0.48);
  EXPECT_EQ(json["phase"], "dwell_E2");
  EXPECT_EQ(json["at_stop"], true);
  EXPECT_NEAR(json["pan_deg"].get<double>(), 20.0, 1e-12);
  EXPECT_NEAR(json["tilt_deg"].get<double>(), -5.0, 1e-12);
  EXPECT_NEAR(json["pan_limit_deg"].get<double>(), 170.0, 1e-12);
  EXPECT_NEAR(json["tilt_limit_deg"].get<double>(), 35.0, 1e-12);
  EXPECT_EQ(json["image_size_px"], nlohmann::json::array({1024, 1024}));
  EXPECT_EQ(json["vip_track_id"], 4);
  const nlohmann::json& tracks = json["tracks"];
  ASSERT_TRUE(tracks.is_array());
  ASSERT_EQ(tracks.size(), 2u);
  for (const nlohmann::json& track : tracks) {
    std::set<std::string> track_keys;
    for (const auto& [key, value] : track.items()) track_keys.insert(key);
    EXPECT_EQ(track_keys, (std::set<std::string>{"id", "box", "confidence", "azimuth_deg", "elevation_deg"}));
  }
  EXPECT_EQ(tracks[0]["id"], 4);
  ASSERT_EQ(tracks[0]["box"].size(), 4u);
  EXPECT_DOUBLE_EQ(tracks[0]["box"][0].get<double>(), p.uv_px.x() - 20.0);
  EXPECT_DOUBLE_EQ(tracks[0]["box"][1].get<double>(), p.uv_px.y() - 40.0);
  EXPECT_DOUBLE_EQ(tracks[0]["box"][2].get<double>(), 40.0);
  EXPECT_DOUBLE_EQ(tracks[0]["box"][3].get<double>(), 80.0);
  EXPECT_DOUBLE_EQ(tracks[0]["confidence"].get<double>(), 0.75);
  EXPECT_NEAR(tracks[0]["azimuth_deg"].get<double>(), 30.0, 1e-6);
  EXPECT_NEAR(tracks[0]["elevation_deg"].get<double>(), 10.0, 1e-6);
  EXPECT_EQ(tracks[1]["id"], 6);
  EXPECT_TRUE(tracks[1]["azimuth_deg"].is_null());
  EXPECT_TRUE(tracks[1]["elevation_deg"].is_null());
  // no tracks: an empty array
  input.tracks.clear();
  EXPECT_EQ(nlohmann::json::parse(FormatHeadInputLine(input, context, camera_model::CameraModel(context.camera)))["tracks"],
            nlohmann::json::array());
}

// ---- real commands

class CommandControllerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tgrsim_head_command_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static HeadContext Context() { return {camera_model::DefaultFisheye(), 170.0 * kCmdDeg, 35.0 * kCmdDeg, 25.0}; }

  static std::unique_ptr<HeadController> Command(const std::string& command, double timeout_s = 5.0) {
    CommandControllerConfig config;
    config.command = command;
    config.timeout_s = timeout_s;
    config.ValidateOrThrow(3);
    return MakeHeadController(config, Context());
  }

  static HeadInput Frame(int frame) {
    HeadInput input;
    input.frame = frame;
    input.time_s = frame / 25.0;
    input.phase = "greeting";
    input.at_stop = true;
    return input;
  }

  // Whether kill(pid, 0) fails with ESRCH within about a second.
  static bool NoSuchProcess(pid_t pid) {
    for (int k = 0; k < 100; ++k) {
      if (kill(pid, 0) != 0 && errno == ESRCH) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  // Whether the process runs no more within about a second: gone, or a zombie its new parent has
  // not reaped yet.
  static bool RunsNoMore(pid_t pid) {
    for (int k = 0; k < 100; ++k) {
      if (kill(pid, 0) != 0) return true;
      std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
      std::string pid_field, name, state;
      stat >> pid_field >> name >> state;
      if (state == "Z" || state == "X") return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  fs::path dir_;
};

TEST_F(CommandControllerTest, ACommandSteersTheHead) {
  const auto head = Command(R"(while read line; do echo '{"pan_deg": 12, "tilt_deg": 0}'; done)");
  for (int frame = 1; frame <= 5; ++frame) {
    const std::optional<HeadTarget> target = head->Step(Frame(frame));
    ASSERT_TRUE(target.has_value());
    EXPECT_NEAR(target->pan_rad, 12.0 * kCmdDeg, 1e-12);
    EXPECT_EQ(target->tilt_rad, 0.0);
    EXPECT_EQ(target->followed_id, 0);
  }
}

// The command reads each frame's line: it answers with the frame number as pan and follow id.
TEST_F(CommandControllerTest, TheCommandGetsEachFramesLine) {
  const auto head = Command(R"(while read line; do f=$(echo "$line" | sed 's/.*"frame":\([0-9]*\).*/\1/'); )"
                            R"(echo "{\"pan_deg\": $f, \"tilt_deg\": -1, \"follow\": $f}"; done)");
  for (const int frame : {1, 2, 7}) {
    const std::optional<HeadTarget> target = head->Step(Frame(frame));
    ASSERT_TRUE(target.has_value());
    EXPECT_NEAR(target->pan_rad, frame * kCmdDeg, 1e-12);
    EXPECT_NEAR(target->tilt_rad, -kCmdDeg, 1e-12);
    EXPECT_EQ(target->followed_id, frame);
  }
}

TEST_F(CommandControllerTest, ACommandThatExitsIsNamedWithItsStatus) {
  const auto head = Command("exit 3");
  const std::string message = CmdErrorOf([&] { head->Step(Frame(1)); });
  EXPECT_THAT(message, HasSubstr("head controller command 'exit 3'"));
  EXPECT_THAT(message, HasSubstr("exited with status 3"));
}

// The same when the command is gone before the first frame is sent (the write fails, not the read).
TEST_F(CommandControllerTest, ACommandGoneBeforeTheFirstFrameIsNamedWithItsStatus) {
  for (int attempt = 0; attempt < 3; ++attempt) {
    const auto head = Command("exit 3");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const std::string message = CmdErrorOf([&] { head->Step(Frame(1)); });
    EXPECT_THAT(message, HasSubstr("exited with status 3")) << "attempt " << attempt;
  }
}

TEST_F(CommandControllerTest, ACommandThatHangsTimesOutAndIsEndedWithItsChildren) {
  const fs::path pid_file = dir_ / "pids";
  auto head = Command("sleep 30 & echo $$ $! > '" + pid_file.string() + "'; wait", 0.5);
  const auto start = std::chrono::steady_clock::now();
  const std::string message = CmdErrorOf([&] { head->Step(Frame(1)); });
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_THAT(message, HasSubstr("did not answer within 0.5 s"));
  EXPECT_GE(seconds, 0.45);
  EXPECT_LT(seconds, 3.0);
  pid_t shell = 0, sleeper = 0;
  std::ifstream(pid_file) >> shell >> sleeper;
  ASSERT_GT(shell, 0);
  ASSERT_GT(sleeper, 0);
  EXPECT_EQ(kill(shell, 0), 0);  // still there while the controller is
  head.reset();
  EXPECT_TRUE(NoSuchProcess(shell)) << "pid " << shell;
  EXPECT_TRUE(RunsNoMore(sleeper)) << "pid " << sleeper;
}

TEST_F(CommandControllerTest, GarbageIsNotJson) {
  const auto head = Command("while read line; do echo 'hello there'; done");
  const std::string message = CmdErrorOf([&] { head->Step(Frame(1)); });
  EXPECT_THAT(message, HasSubstr("at frame 1"));
  EXPECT_THAT(message, HasSubstr("'hello there' is not JSON"));
}

TEST_F(CommandControllerTest, AnEndlessLineIsCutOff) {
  // 200000 digits without a newline (like `head -c 200000 /dev/zero | tr '\\0' a`, without children
  // that outlive the shell for the destructor to wait for)
  const auto head = Command("printf '%0200000d' 0");
  const std::string message = CmdErrorOf([&] { head->Step(Frame(1)); });
  EXPECT_THAT(message, HasSubstr("longer than 65536 bytes"));
  EXPECT_LT(message.size(), 2000u);
}

}  // namespace
}  // namespace tgrsim::head_control
