#pragma once

#include <cstdint>
#include <string>

namespace tgrsim {

// Bounds on a command run by RunBoundedCommand.
struct ChildLimits {
  double timeout_s{0.0};            // > 0: the process group is ended after this long
  int64_t max_file_bytes{0};        // > 0: RLIMIT_FSIZE of the command (a larger write fails, EFBIG / SIGXFSZ)
  size_t max_output_bytes{1 << 16};  // of the command's stdout + stderr, the last this many bytes are kept
  double grace_s{2.0};              // after SIGTERM, the group gets this long before SIGKILL
};

// How a command ended.
struct ChildResult {
  enum class End { kExited, kSignaled, kTimedOut, kNotStarted };
  End end{End::kNotStarted};
  int exit_status{0};              // kExited: its exit status
  int signal{0};                   // kSignaled: the signal that ended it
  std::string output_tail;         // the last max_output_bytes of stdout + stderr, as written
  uint64_t output_bytes{0};        // everything it wrote to stdout + stderr
  double seconds{0.0};             // wall time
  std::string error;               // kNotStarted: why
};

// Runs `command_line` through /bin/sh -c in a process group of its own, stdin from /dev/null and
// stdout + stderr into a pipe this process drains (so a command that prints without end neither
// blocks nor fills memory). When the shell ends, whatever is left of its group is killed (and waited
// for, up to a second, until it is gone); when the timeout passes first, the group gets SIGTERM,
// then SIGKILL after grace_s. The shell also dies with this process (PR_SET_PDEATHSIG). Never
// throws for the command's behaviour.
ChildResult RunBoundedCommand(const std::string& command_line, const ChildLimits& limits);

// Returns text with every byte that is not printable ASCII, a tab or a newline shown as '?', cut
// to its last max_lines lines (the tail of a command's output, fit for a message).
std::string PrintableTail(const std::string& text, int max_lines);

}  // namespace tgrsim
