#pragma once

// What the command-line tests share: reading a file whole, running the built tgrsim binary.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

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

// A sequence `tgrsim generate` writes for the given scenario text and arguments, generated once per
// build for every test process that asks for the same key (a lock serialises them; ctest runs each
// case in a process of its own) into TGRSIM_FIXTURE_DIR/KEY, and again when the scenario, the
// arguments or a tgrsim program changed. The folder is named by KEY's last part (a sequence is named
// by its folder). Copy it before writing into it. Returns an empty path when generating failed.
inline std::filesystem::path CachedSequence(const std::string& key, const std::string& scenario_yaml, const std::string& args) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(TGRSIM_FIXTURE_DIR) / key;
  fs::create_directories(dir.parent_path());
  // what the sequence depends on: the scenario, the arguments and the programs (their change times)
  std::string stamp = scenario_yaml + "\n" + args + "\n";
  for (const auto& entry : fs::directory_iterator(fs::path(TGRSIM_BINARY).parent_path())) {
    if (entry.path().filename().string().rfind("tgrsim", 0) == 0 && entry.is_regular_file()) {
      stamp += entry.path().filename().string() + " " +
               std::to_string(entry.last_write_time().time_since_epoch().count()) + "\n";
    }
  }
  const fs::path stamp_path = dir.string() + ".stamp";
  const int lock = ::open((dir.string() + ".lock").c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (lock < 0 || ::flock(lock, LOCK_EX) != 0) return {};
  if (!fs::is_directory(dir) || Slurp(stamp_path) != stamp) {
    fs::remove_all(dir);
    const fs::path scenario = dir.string() + ".yaml";
    std::ofstream(scenario) << scenario_yaml;
    const std::string command = "timeout 600 " + std::string(TGRSIM_BINARY) + " generate " + scenario.string() + " --out " +
                                dir.string() + " " + args + " >/dev/null 2>&1 </dev/null";
    if (std::system(command.c_str()) != 0) {
      ::close(lock);
      return {};
    }
    std::ofstream(stamp_path) << stamp;
  }
  ::close(lock);
  return dir;
}

}  // namespace tgrsim::testing
