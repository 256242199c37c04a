#pragma once

#include <CLI/CLI.hpp>

#include "apps/command_main.h"

namespace tgrsim::apps {

// `tgrsim search SPACE.yaml --out DIR [--budget N] [--sampler S] [--seed S] [--shard i/N | --merge]`:
// falsification, docs/search.md.
void AddSearchCommand(CLI::App& app);

}  // namespace tgrsim::apps
