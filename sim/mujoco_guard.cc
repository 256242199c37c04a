#include "sim/mujoco_guard.h"

#include <cstdio>
#include <cstdlib>
#include <mutex>

#include <mujoco/mujoco.h>

namespace tgrsim::sim::internal {

void OnError(const char* message) {
  GuardState& state = ThreadGuardState();
  state.error = message;
  if (state.jump != nullptr) std::longjmp(*state.jump, 1);
  // an error outside any guarded call: nothing can recover, but never wait on stdin
  std::fprintf(stderr, "tgrsim: MuJoCo error outside a guarded call: %s\n", message);
  std::abort();
}

void OnWarning(const char* message) {
  GuardState& state = ThreadGuardState();
  if (state.warning.empty()) state.warning = message;
  if (state.jump == nullptr) std::fprintf(stderr, "tgrsim: MuJoCo warning: %s\n", message);
}

GuardState& ThreadGuardState() {
  thread_local GuardState state;
  return state;
}

}  // namespace tgrsim::sim::internal

namespace tgrsim::sim {

void InstallMujocoHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = internal::OnError;
    mju_user_warning = internal::OnWarning;
  });
}

}  // namespace tgrsim::sim
