// The tgrsim front and its programs: commands that do not simulate must not load the simulator, the
// renderer or OpenCV's video stack (checked with ldd, the dynamic loader's own listing), and the
// front answers for every subcommand of the table.
#include <cstdio>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "apps/commands.h"

namespace tgrsim::apps {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::string kFolder = [] {
  const std::string binary = TGRSIM_BINARY;
  return binary.substr(0, binary.rfind('/'));
}();

// Runs a shell command; returns its stdout and sets *status to its exit code.
std::string Capture(const std::string& command, int* status) {
  std::string out;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) out.append(buffer, n);
  const int raw = pclose(pipe);
  *status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

TEST(LeanProgramsTest, EvalAndTrackLoadNoSimulatorRendererOrVideo) {
  for (const char* program : {"tgrsim", "tgrsim-eval", "tgrsim-track"}) {
    int status = -1;
    const std::string libraries = Capture("ldd " + kFolder + "/" + program, &status);
    ASSERT_EQ(status, 0) << libraries;
    for (const char* heavy : {"libmujoco", "libOSMesa", "libLLVM", "libopencv_videoio", "libavcodec", "libgst"}) {
      EXPECT_THAT(libraries, Not(HasSubstr(heavy))) << program;
    }
  }
  int status = -1;
  EXPECT_THAT(Capture("ldd " + kFolder + "/tgrsim-eval", &status), Not(HasSubstr("libopencv")));
  // the simulator's program does load them (the check above can fail)
  EXPECT_THAT(Capture("ldd " + kFolder + "/tgrsim-sim", &status), HasSubstr("libmujoco"));
}

TEST(LeanProgramsTest, FrontStartsTheProgramOfEverySubcommand) {
  for (const CommandInfo& c : kCommands) {
    int status = -1;
    const std::string help = Capture(std::string(TGRSIM_BINARY) + " " + std::string(c.name) + " --help", &status);
    EXPECT_EQ(status, 0) << c.name << ": " << help;
    EXPECT_THAT(help, HasSubstr("tgrsim " + std::string(c.name))) << help;
    EXPECT_THAT(help, HasSubstr(std::string(c.summary).substr(0, 30)));
  }
}

TEST(LeanProgramsTest, FrontHelpVersionAndBadSubcommands) {
  int status = -1;
  const std::string help = Capture(std::string(TGRSIM_BINARY) + " --help", &status);
  EXPECT_EQ(status, 0);
  for (const CommandInfo& c : kCommands) EXPECT_THAT(help, HasSubstr("  " + std::string(c.name) + " "));
  EXPECT_EQ(Capture(std::string(TGRSIM_BINARY) + " --version", &status), "tgrsim " TGRSIM_VERSION "\n");
  EXPECT_EQ(status, 0);
  EXPECT_THAT(Capture(std::string(TGRSIM_BINARY) + " bogus", &status), HasSubstr("unknown subcommand 'bogus'"));
  EXPECT_EQ(status, 2);
  EXPECT_THAT(Capture(std::string(TGRSIM_BINARY), &status), HasSubstr("a subcommand is required"));
  EXPECT_EQ(status, 2);
}

}  // namespace
}  // namespace tgrsim::apps
