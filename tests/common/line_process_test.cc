// LineProcess against commands whose answers the shell defines: cat, a counting loop, exits with
// known statuses and stderr, a command that never answers or never ends its line. Single commands
// run with `exec`: /bin/sh (dash) forks them otherwise, and the destructor then waits until the
// orphaned child, killed with the shell, has been reaped by init (up to a second here).
#include "common/line_process.h"

#include <chrono>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The InputError's message of an Exchange, or "no error: <answer>".
std::string LpFailureOf(LineProcess& process, const std::string& line, double timeout_s = 5.0, size_t max_bytes = 1024) {
  try {
    return "no error: " + process.Exchange(line, timeout_s, max_bytes);
  } catch (const InputError& error) {
    return error.what();
  }
}

TEST(LineProcessTest, CatEchoesEachLine) {
  LineProcess cat("exec cat", "test command 'cat'");
  EXPECT_EQ(cat.Exchange("hello", 5.0, 1024), "hello");
  EXPECT_EQ(cat.Exchange("", 5.0, 1024), "");
  EXPECT_EQ(cat.Exchange("{\"pan_deg\": 1, \"tilt_deg\": 2}", 5.0, 1024), "{\"pan_deg\": 1, \"tilt_deg\": 2}");
}

// A line longer than a pipe's buffer (64 KiB) goes through whole while its echo comes back: the
// writing must not wait for the command to read everything (cat writes back as it reads). The
// command ends itself after 2 s, so that a deadlock of the two fails here instead of hanging.
TEST(LineProcessTest, ALineLongerThanThePipeBufferGoesThroughWhole) {
  LineProcess cat("exec timeout 2 cat", "test command 'cat'");
  const std::string long_line(200000, 'x');
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(LpFailureOf(cat, long_line, 2.0, 300000), "no error: " + long_line);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(LineProcessTest, SeveralLinesComeBackInOrder) {
  LineProcess counter("n=0; while read line; do n=$((n + 1)); echo \"$n:$line\"; done", "counter");
  for (int k = 1; k <= 50; ++k) {
    EXPECT_EQ(counter.Exchange("line " + std::to_string(k), 5.0, 1024), std::to_string(k) + ":line " + std::to_string(k));
  }
}

// Lines that come back together in one read are handed out one per Exchange.
TEST(LineProcessTest, LinesArrivingTogetherAreHandedOutOnePerExchange) {
  LineProcess twice("while read line; do echo \"a $line\"; echo \"b $line\"; done", "twice");
  EXPECT_EQ(twice.Exchange("1", 5.0, 1024), "a 1");
  // "b 1" came with "a 1": it is the answer to the next line (LineProcess cannot tell), or, when
  // it arrived before that line was sent, refused as an answer before the question
  const std::string next = LpFailureOf(twice, "2");
  EXPECT_TRUE(next == "no error: b 1" || next.find("answered before it was asked") != std::string::npos) << next;
}

TEST(LineProcessTest, AnExitIsNamedWithItsStatusAndTheTailOfStderr) {
  LineProcess failing("echo 'loading model' >&2; echo 'no model file here' >&2; exit 4", "head controller command 'x'");
  const std::string message = LpFailureOf(failing, "frame 1");
  EXPECT_THAT(message, HasSubstr("head controller command 'x' exited with status 4"));
  EXPECT_THAT(message, HasSubstr("its stderr ends:"));
  EXPECT_THAT(message, HasSubstr("no model file here"));
}

TEST(LineProcessTest, OnlyTheTailOfALongStderrIsQuoted) {
  LineProcess noisy("i=0; while [ $i -lt 200 ]; do echo \"warning $i\" >&2; i=$((i + 1)); done; exit 1", "noisy");
  const std::string message = LpFailureOf(noisy, "frame 1");
  EXPECT_THAT(message, HasSubstr("exited with status 1"));
  EXPECT_THAT(message, HasSubstr("warning 199"));
  EXPECT_THAT(message, Not(HasSubstr("warning 10\n")));
  EXPECT_LT(message.size(), 400u) << message;
}

TEST(LineProcessTest, ACommandThatIsNotFoundExitsWith127) {
  LineProcess missing("tgrsim-no-such-command-anywhere", "missing");
  const std::string message = LpFailureOf(missing, "frame 1");
  EXPECT_THAT(message, HasSubstr("exited with status 127 (command not found?)"));
  EXPECT_THAT(message, HasSubstr("tgrsim-no-such-command-anywhere"));  // the shell's own complaint, from stderr
}

TEST(LineProcessTest, ASignalIsNamed) {
  LineProcess killed("read line; kill -TERM $$", "killed");
  EXPECT_THAT(LpFailureOf(killed, "frame 1"), HasSubstr("was killed by signal 15"));
}

TEST(LineProcessTest, NoAnswerWithinTheTimeout) {
  LineProcess silent("exec sleep 30", "silent");  // exec: no child left for the destructor to wait for
  const auto start = std::chrono::steady_clock::now();
  const std::string message = LpFailureOf(silent, "frame 1", 0.3);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_THAT(message, HasSubstr("silent did not answer within 0.3 s"));
  EXPECT_GE(seconds, 0.25);
  EXPECT_LT(seconds, 2.0);
}

// The timeout holds while the line is being written too: a command that reads nothing, sent a line
// longer than the pipe's buffer, is given up after timeout_s (not when it ends by itself, 3 s).
TEST(LineProcessTest, TheTimeoutHoldsForALongLineTheCommandDoesNotRead) {
  LineProcess sleeper("exec sleep 3", "sleeper");
  const auto start = std::chrono::steady_clock::now();
  const std::string message = LpFailureOf(sleeper, std::string(200000, 'x'), 0.3, 1024);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_THAT(message, HasSubstr("sleeper did not answer within 0.3 s (it did not read its input)"));
  EXPECT_LT(seconds, 1.5);
}

TEST(LineProcessTest, AnAnswerLongerThanTheLimitIsRefused) {
  LineProcess wordy("while read line; do echo 0123456789abcdef; done", "wordy");
  EXPECT_THAT(LpFailureOf(wordy, "frame 1", 5.0, 10), HasSubstr("wordy answered with a line longer than 10 bytes"));
  LineProcess endless("printf '%0100000d' 0; exec sleep 30", "endless");  // 100000 digits, no newline
  EXPECT_THAT(LpFailureOf(endless, "frame 1", 5.0, 4096), HasSubstr("longer than 4096 bytes"));
}

}  // namespace
}  // namespace tgrsim
