#include "common/line_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include <sys/prctl.h>
#include <sys/wait.h>

#include "common/child_process.h"
#include "common/input_error.h"

namespace tgrsim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr size_t kStderrTailBytes = 1 << 14;

// In the child between fork and exec: only async-signal-safe calls.
[[noreturn]] void ExecShell(char* const argv[], int in_fd, int out_fd, int err_fd, pid_t parent) {
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);
  signal(SIGPIPE, SIG_DFL);
  signal(SIGXFSZ, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  dup2(in_fd, STDIN_FILENO);
  dup2(out_fd, STDOUT_FILENO);
  dup2(err_fd, STDERR_FILENO);
  execv("/bin/sh", argv);
  _exit(127);
}

}  // namespace

LineProcess::LineProcess(const std::string& command, std::string name) : name_(std::move(name)) {
  // a write to a command that has gone must fail with EPIPE (reported), not kill this process
  signal(SIGPIPE, SIG_IGN);
  int to[2], from[2], err[2];
  if (pipe2(to, O_CLOEXEC) != 0) throw InputError(name_ + ": no pipe (" + std::strerror(errno) + ")");
  if (pipe2(from, O_CLOEXEC) != 0 || pipe2(err, O_CLOEXEC) != 0) {
    throw InputError(name_ + ": no pipe (" + std::strerror(errno) + ")");
  }
  std::string sh = "sh", dash_c = "-c", line = command;
  char* const argv[] = {sh.data(), dash_c.data(), line.data(), nullptr};
  const pid_t parent = getpid();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw InputError(name_ + ": cannot be started (fork: " + std::strerror(errno) + ")");
  if (pid == 0) ExecShell(argv, to[0], from[1], err[1], parent);
  setpgid(pid, pid);
  pid_ = pid;
  close(to[0]);
  close(from[1]);
  close(err[1]);
  to_fd_ = to[1];
  from_fd_ = from[0];
  err_fd_ = err[0];
  // all three non-blocking: a long line is written piecewise while the answer is read (a command
  // echoing a line longer than a pipe's buffer would otherwise block both sides)
  fcntl(to_fd_, F_SETFL, fcntl(to_fd_, F_GETFL) | O_NONBLOCK);
  fcntl(from_fd_, F_SETFL, fcntl(from_fd_, F_GETFL) | O_NONBLOCK);
  fcntl(err_fd_, F_SETFL, fcntl(err_fd_, F_GETFL) | O_NONBLOCK);
}

LineProcess::~LineProcess() {
  if (to_fd_ >= 0) close(to_fd_);
  if (from_fd_ >= 0) close(from_fd_);
  if (err_fd_ >= 0) close(err_fd_);
  if (pid_ <= 0) return;
  kill(-pid_, SIGTERM);
  for (int k = 0; k < 50 && !reaped_; ++k) {
    if (waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
    if (!reaped_) usleep(10000);
  }
  kill(-pid_, SIGKILL);
  if (!reaped_) waitpid(pid_, &status_, 0);
  for (int k = 0; k < 100 && kill(-pid_, 0) == 0; ++k) usleep(10000);
}

void LineProcess::DrainStderr() {
  char chunk[4096];
  while (true) {
    const ssize_t n = read(err_fd_, chunk, sizeof(chunk));
    if (n <= 0) return;
    stderr_tail_.append(chunk, static_cast<size_t>(n));
    if (stderr_tail_.size() > 2 * kStderrTailBytes) stderr_tail_.erase(0, stderr_tail_.size() - kStderrTailBytes);
  }
}

std::string LineProcess::Ended() {
  if (!reaped_ && waitpid(pid_, &status_, WNOHANG) == pid_) reaped_ = true;
  if (!reaped_) return {};
  if (WIFSIGNALED(status_)) return "was killed by signal " + std::to_string(WTERMSIG(status_));
  const int code = WEXITSTATUS(status_);
  return "exited with status " + std::to_string(code) + (code == 127 ? " (command not found?)" : "");
}

void LineProcess::Fail(const std::string& why) {
  DrainStderr();
  const std::string said = PrintableTail(stderr_tail_, 5);
  throw InputError(name_ + " " + why + (said.empty() ? std::string() : "; its stderr ends:\n" + said));
}

std::string LineProcess::Exchange(const std::string& line, double timeout_s, size_t max_line_bytes) {
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const std::string out = line + "\n";
  size_t written = 0;
  char chunk[1 << 16];
  while (true) {
    const size_t newline = pending_.find('\n');
    if (newline != std::string::npos) {
      if (newline > max_line_bytes) Fail("answered with a line longer than " + std::to_string(max_line_bytes) + " bytes");
      std::string answer = pending_.substr(0, newline);
      pending_.erase(0, newline + 1);
      if (written == out.size()) return answer;
      Fail("answered before it was asked (a line came back before the frame was sent)");
    }
    if (pending_.size() > max_line_bytes) Fail("answered with a line longer than " + std::to_string(max_line_bytes) + " bytes");
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      Fail(std::string("did not answer within ") + ShortestText(timeout_s) + " s" +
           (written < out.size() ? " (it did not read its input)" : ""));
    }
    pollfd fds[3] = {{from_fd_, POLLIN, 0}, {err_fd_, POLLIN, 0}, {to_fd_, POLLOUT, 0}};
    const nfds_t count = written < out.size() ? 3 : 2;
    const int ready = poll(fds, count, static_cast<int>(std::min<long long>(left, 50)));
    if (ready < 0 && errno != EINTR) Fail(std::string("cannot be polled (") + std::strerror(errno) + ")");
    if (fds[1].revents != 0) DrainStderr();
    if (count == 3 && (fds[2].revents & (POLLOUT | POLLERR | POLLHUP)) != 0) {
      const ssize_t n = write(to_fd_, out.data() + written, out.size() - written);
      if (n > 0) {
        written += static_cast<size_t>(n);
      } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
        const std::string ended = Ended();
        Fail(ended.empty() ? "closed its input" : ended);
      }
    }
    if ((fds[0].revents & (POLLIN | POLLHUP | POLLERR)) != 0) {
      const ssize_t n = read(from_fd_, chunk, sizeof(chunk));
      if (n > 0) {
        pending_.append(chunk, static_cast<size_t>(n));
      } else if (n == 0) {
        for (int k = 0; k < 100 && Ended().empty(); ++k) usleep(10000);
        const std::string ended = Ended();
        Fail(ended.empty() ? "closed its output without answering" : ended + " without answering");
      }
    }
  }
}

}  // namespace tgrsim
