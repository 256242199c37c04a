#pragma once

#include <csetjmp>
#include <string>

#include "common/input_error.h"

namespace tgrsim::sim {

// An error MuJoCo reported through mju_error or mju_warning (a bad model or scene: bad input).
class MujocoError : public InputError {
 public:
  using InputError::InputError;
};

namespace internal {
// Per-thread state of the guarded MuJoCo call in progress.
struct GuardState {
  std::jmp_buf* jump{nullptr};  // where mju_error returns to
  std::string error;            // last error text
  std::string warning;          // first warning text of the call
};
GuardState& ThreadGuardState();
}  // namespace internal

// Routes MuJoCo's error and warning handlers here (idempotent; GuardMujoco calls it too). An error
// outside any guarded call prints and aborts instead of waiting on stdin.
void InstallMujocoHandlers();

// Calls fn (a lambda calling MuJoCo C functions only: no C++ objects with destructors may live in
// it, since an error longjmps out of it) with MuJoCo's error and warning handlers routed here, and
// throws MujocoError after the call when MuJoCo reported an error or a warning. MuJoCo's default
// handler would write MUJOCO_LOG.TXT and wait for Enter on stdin; a C++ exception must not cross
// MuJoCo's C frames, so errors come back by longjmp and are thrown from here.
template <typename Fn>
void GuardMujoco(const char* what, Fn&& fn) {
  InstallMujocoHandlers();
  internal::GuardState& state = internal::ThreadGuardState();
  std::jmp_buf jump;
  std::jmp_buf* const outer = state.jump;
  state.jump = &jump;
  state.warning.clear();
  if (setjmp(jump) == 0) {
    fn();
    state.jump = outer;
  } else {
    state.jump = outer;
    throw MujocoError(std::string("MuJoCo error in ") + what + ": " + state.error);
  }
  if (!state.warning.empty()) {
    throw MujocoError(std::string("MuJoCo warning in ") + what + ": " + state.warning);
  }
}

}  // namespace tgrsim::sim
