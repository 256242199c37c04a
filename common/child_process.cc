#include "common/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace tgrsim {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// In the child between fork and exec: only async-signal-safe calls (argv is built before the fork).
[[noreturn]] void ExecShell(char* const argv[], int output_fd, int64_t max_file_bytes, pid_t parent) {
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) _exit(127);  // the parent died before the line above
  // dispositions this process set (SIGXFSZ, SIGPIPE ignored) must not reach the command
  signal(SIGXFSZ, SIG_DFL);
  signal(SIGPIPE, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  const int null_fd = open("/dev/null", O_RDONLY);
  if (null_fd >= 0) dup2(null_fd, STDIN_FILENO);
  dup2(output_fd, STDOUT_FILENO);
  dup2(output_fd, STDERR_FILENO);
  if (max_file_bytes > 0) {
    const rlimit limit{static_cast<rlim_t>(max_file_bytes), static_cast<rlim_t>(max_file_bytes)};
    setrlimit(RLIMIT_FSIZE, &limit);
  }
  execv("/bin/sh", argv);
  _exit(127);
}

}  // namespace

ChildResult RunBoundedCommand(const std::string& command_line, const ChildLimits& limits) {
  ChildResult result;
  const Clock::time_point start = Clock::now();
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    result.error = std::string("no pipe: ") + std::strerror(errno);
    return result;
  }
  std::string sh = "sh", dash_c = "-c", line = command_line;
  char* const argv[] = {sh.data(), dash_c.data(), line.data(), nullptr};
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    result.error = std::string("fork failed: ") + std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return result;
  }
  if (pid == 0) {
    // the write end must survive exec: dup2 onto 1 and 2 clears O_CLOEXEC on the copies
    ExecShell(argv, fds[1], limits.max_file_bytes, parent);
  }
  setpgid(pid, pid);  // also here, so the group exists before any kill below
  close(fds[1]);
  const int read_fd = fds[0];
  fcntl(read_fd, F_SETFL, fcntl(read_fd, F_GETFL) | O_NONBLOCK);

  bool reaped = false, eof = false, term_sent = false;
  int status = 0;
  Clock::time_point kill_at{}, reaped_at{};
  std::string& tail = result.output_tail;
  char chunk[1 << 16];
  while (!(reaped && eof)) {
    if (!reaped && waitpid(pid, &status, WNOHANG) == pid) {
      reaped = true;
      reaped_at = Clock::now();
      kill(-pid, SIGKILL);  // whatever the shell left running in its group
    }
    // a process that left the group may hold the pipe; stop reading a second after the shell ended
    if (reaped && SecondsSince(reaped_at) > 1.0) break;
    if (!reaped && limits.timeout_s > 0.0) {
      const double elapsed = SecondsSince(start);
      if (!term_sent && elapsed >= limits.timeout_s) {
        kill(-pid, SIGTERM);
        term_sent = true;
        kill_at = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limits.grace_s));
      } else if (term_sent && Clock::now() >= kill_at) {
        kill(-pid, SIGKILL);
      }
    }
    pollfd p{read_fd, POLLIN, 0};
    if (!eof && poll(&p, 1, 50) > 0) {
      const ssize_t n = read(read_fd, chunk, sizeof(chunk));
      if (n > 0) {
        result.output_bytes += static_cast<uint64_t>(n);
        tail.append(chunk, static_cast<size_t>(n));
        if (tail.size() > 2 * limits.max_output_bytes) tail.erase(0, tail.size() - limits.max_output_bytes);
      } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
        eof = true;
      }
    } else if (eof && !reaped) {
      usleep(20000);
    }
  }
  close(read_fd);
  // signals are delivered asynchronously: wait (up to a second) until no process of the group is
  // left, so that nothing of the command still runs when this returns
  for (int k = 0; k < 100 && kill(-pid, 0) == 0; ++k) {
    kill(-pid, SIGKILL);
    usleep(10000);
  }
  if (tail.size() > limits.max_output_bytes) tail.erase(0, tail.size() - limits.max_output_bytes);
  result.seconds = SecondsSince(start);
  if (term_sent) {
    result.end = ChildResult::End::kTimedOut;
  } else if (WIFSIGNALED(status)) {
    result.end = ChildResult::End::kSignaled;
    result.signal = WTERMSIG(status);
  } else {
    result.end = ChildResult::End::kExited;
    result.exit_status = WEXITSTATUS(status);
  }
  return result;
}

std::string PrintableTail(const std::string& text, int max_lines) {
  // trailing newlines dropped; a last line without its newline counts as one
  size_t end = text.size();
  while (end > 0 && text[end - 1] == '\n') --end;
  size_t begin = end;
  int lines = 0;
  while (begin > 0) {
    if (text[begin - 1] == '\n' && ++lines >= max_lines) break;
    --begin;
  }
  std::string out = text.substr(begin, end - begin);
  for (char& c : out) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (!(u == '\n' || u == '\t' || (u >= 0x20 && u < 0x7f))) c = '?';
  }
  return out;
}

}  // namespace tgrsim
