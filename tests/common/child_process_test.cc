// RunBoundedCommand against what the shell and the kernel report independently: exit codes, a
// process that no longer exists, file sizes on disk, byte counts of known output.
#include "common/child_process.h"

#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace tgrsim {
namespace {

namespace fs = std::filesystem;

class ChildProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tgrsim_child_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Whether the process is gone (or a zombie nobody has reaped yet: it runs no more).
  static bool Gone(pid_t pid) {
    if (kill(pid, 0) != 0) return true;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string pid_field, name, state;
    stat >> pid_field >> name >> state;
    return state == "Z" || state == "X";
  }

  fs::path dir_;
};

TEST_F(ChildProcessTest, ExitStatusAndOutputPassThrough) {
  const ChildResult result = RunBoundedCommand("printf 'hello\\n'; printf 'err\\n' >&2; exit 3", {});
  EXPECT_EQ(result.end, ChildResult::End::kExited);
  EXPECT_EQ(result.exit_status, 3);
  EXPECT_EQ(result.output_tail, "hello\nerr\n");
  EXPECT_EQ(result.output_bytes, 10u);
}

TEST_F(ChildProcessTest, StdinIsEmpty) {
  const ChildResult result = RunBoundedCommand("wc -c", {});
  EXPECT_EQ(result.output_tail.substr(0, 1), "0");
}

TEST_F(ChildProcessTest, ASignalIsReported) {
  const ChildResult result = RunBoundedCommand("kill -USR1 $$", {});
  EXPECT_EQ(result.end, ChildResult::End::kSignaled);
  EXPECT_EQ(result.signal, SIGUSR1);
}

// The shell and a process it started in the background are both gone when the timeout passes.
TEST_F(ChildProcessTest, TimeoutEndsTheWholeProcessGroup) {
  const fs::path pid_file = dir_ / "pid";
  ChildLimits limits;
  limits.timeout_s = 0.5;
  const ChildResult result = RunBoundedCommand("sleep 60 & echo $! > '" + pid_file.string() + "'; wait", limits);
  EXPECT_EQ(result.end, ChildResult::End::kTimedOut);
  EXPECT_LT(result.seconds, 30.0);
  pid_t background = 0;
  std::ifstream(pid_file) >> background;
  ASSERT_GT(background, 0);
  EXPECT_TRUE(Gone(background));
}

TEST_F(ChildProcessTest, ACommandIgnoringSigtermGetsSigkill) {
  ChildLimits limits;
  limits.timeout_s = 0.3;
  limits.grace_s = 0.3;
  const ChildResult result = RunBoundedCommand("trap '' TERM; while :; do sleep 1; done", limits);
  EXPECT_EQ(result.end, ChildResult::End::kTimedOut);
  EXPECT_LT(result.seconds, 30.0);
}

// What the shell leaves running when it exits is killed with it.
TEST_F(ChildProcessTest, LeftoversOfTheGroupAreKilledWhenTheShellExits) {
  const fs::path pid_file = dir_ / "pid";
  const ChildResult result = RunBoundedCommand("sleep 60 > /dev/null 2>&1 & echo $! > '" + pid_file.string() + "'", {});
  EXPECT_EQ(result.end, ChildResult::End::kExited);
  pid_t background = 0;
  std::ifstream(pid_file) >> background;
  ASSERT_GT(background, 0);
  usleep(100000);
  EXPECT_TRUE(Gone(background));
}

// 50 MB of binary output: every byte counted, only the tail kept.
TEST_F(ChildProcessTest, EndlessOutputIsDrainedAndBounded) {
  ChildLimits limits;
  limits.max_output_bytes = 4096;
  const ChildResult result = RunBoundedCommand("head -c 50000000 /dev/urandom", limits);
  EXPECT_EQ(result.end, ChildResult::End::kExited);
  EXPECT_EQ(result.output_bytes, 50000000u);
  EXPECT_EQ(result.output_tail.size(), 4096u);
}

// RLIMIT_FSIZE: a write past 1 MiB fails; the file on disk stops at the limit.
TEST_F(ChildProcessTest, FilesStopAtTheSizeLimit) {
  const fs::path big = dir_ / "big";
  ChildLimits limits;
  limits.max_file_bytes = 1 << 20;
  const ChildResult result = RunBoundedCommand("head -c 3000000 /dev/zero > '" + big.string() + "'", limits);
  const bool xfsz = (result.end == ChildResult::End::kSignaled && result.signal == SIGXFSZ) ||
                    (result.end == ChildResult::End::kExited && result.exit_status == 128 + SIGXFSZ);
  EXPECT_TRUE(xfsz) << static_cast<int>(result.end) << " " << result.exit_status << " " << result.signal;
  EXPECT_EQ(fs::file_size(big), 1u << 20);
}

TEST_F(ChildProcessTest, PrintableTailShowsTheLastLinesWithBinaryMasked) {
  EXPECT_EQ(PrintableTail("a\nb\nc\nd\n", 2), "c\nd");
  EXPECT_EQ(PrintableTail(std::string("x\x01\xff\ty\n", 6), 3), "x??\ty");
  EXPECT_EQ(PrintableTail("", 3), "");
}

}  // namespace
}  // namespace tgrsim
