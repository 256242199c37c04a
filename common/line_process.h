#pragma once

#include <string>

#include <sys/types.h>

namespace tgrsim {

// A command that answers each line it is sent with one line (an external head controller): run
// through /bin/sh -c in a process group of its own, with stdin and stdout as pipes; what it writes
// to stderr is drained and its tail kept for messages. The group is ended when this object goes
// (SIGTERM, then SIGKILL), and dies with this process (PR_SET_PDEATHSIG).
class LineProcess {
 public:
  // Starts the command; `name` ("head controller command 'x'") begins every message. Throws
  // InputError when it cannot be started.
  LineProcess(const std::string& command, std::string name);
  ~LineProcess();
  LineProcess(const LineProcess&) = delete;
  LineProcess& operator=(const LineProcess&) = delete;

  // Sends `line` and a newline and returns the one line that comes back (without its newline).
  // Throws InputError naming why when the command exits or dies first, does not answer within
  // timeout_s, or answers with more than max_line_bytes before a newline; the message quotes the
  // tail of its stderr.
  std::string Exchange(const std::string& line, double timeout_s, size_t max_line_bytes);

 private:
  [[noreturn]] void Fail(const std::string& why);
  void DrainStderr();
  std::string Ended();  // why the command is gone ("exited with status 3"), or empty while it runs

  std::string name_;
  pid_t pid_{-1};
  int to_fd_{-1};
  int from_fd_{-1};
  int err_fd_{-1};
  std::string pending_;  // bytes after the last answer's newline
  std::string stderr_tail_;
  bool reaped_{false};
  int status_{0};
};

}  // namespace tgrsim
