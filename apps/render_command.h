#pragma once

#include <CLI/CLI.hpp>

namespace tgrsim::apps {

// Registers `tgrsim render` on the application: fisheye (and pinhole) images of a MuJoCo scene.
void AddRenderCommand(CLI::App& app);

}  // namespace tgrsim::apps
