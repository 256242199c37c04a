#pragma once

// What the command-line tests share: reading a file whole, running the built tgrsim binary.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

namespace tgrsim::testing {

// A small, fast scenario: 256 x 256 fisheye, cube faces of 128.
constexpr const char* kSmall = R"(name: small
seed: 3
group: {seed: 2, size: 5}
camera: {width_px: 256, height_px: 256}
renderer: {face_size_px: 128}
)";

// Returns a file's text ("" when it cannot be read).
inline std::string Slurp(const std::filesystem::path& path) {
  std::ifstream stream(path, std::ios::binary);
  std::stringstream buffer;
  buffer << stream.rdbuf();
  return buffer.str();
}

// Runs `tgrsim ARGS` with stdin closed and a time limit, stdout and stderr into folder/out.txt and
// folder/err.txt; returns the exit code (-1 when it did not exit) and fills err.
inline int RunTgrsim(const std::string& args, const std::filesystem::path& folder, std::string* err) {
  const std::string command = "timeout 300 " + std::string(TGRSIM_BINARY) + " " + args + " </dev/null >" +
                              (folder / "out.txt").string() + " 2>" + (folder / "err.txt").string();
  const int status = std::system(command.c_str());
  *err = Slurp(folder / "err.txt");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace tgrsim::testing
