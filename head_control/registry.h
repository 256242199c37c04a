#pragma once

// The head controllers the harness knows by name (section `head`, key `controller`; `tgrsim run
// --head`): one table (head_control/registry.cc). Registering a controller is one line there.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/cloned.h"
#include "head_control/head_controller.h"

namespace tgrsim::head_control {

struct HeadControllerEntry {
  const char* name;
  const char* summary;
  std::unique_ptr<HeadControllerConfig> (*make_config)();
};

const std::vector<HeadControllerEntry>& RegisteredHeadControllers();
std::vector<std::string> HeadControllerNames();

// A controller by its registered name with its config (starting as its defaults).
struct HeadControllerSpec {
  std::string name;
  Cloned<HeadControllerConfig> config;
};

// The registered controller of that name with its default config; throws InputError naming the
// value and the registered names.
HeadControllerSpec MakeHeadControllerSpec(std::string_view name);

}  // namespace tgrsim::head_control
