// tgrsim: simulation-driven test harness for multi-person trackers on a tour-guide robot.
//
// The front: `tgrsim SUBCOMMAND ...` starts the program that runs SUBCOMMAND (apps/commands.h),
// found beside this executable, so that a command that does not simulate never loads the simulator,
// the renderer or video I/O. The front itself links nothing but the C++ library: `tgrsim --help` and
// `tgrsim --version` answer at once.
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "apps/commands.h"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitInternal = 3;

void PrintHelp(std::ostream& out) {
  out << "tgrsim: synthetic tour-guide-robot tracking scenarios, tracker and evaluator\n"
         "Usage: tgrsim SUBCOMMAND [OPTIONS]   (tgrsim SUBCOMMAND --help: its options)\n\n"
         "Subcommands:\n";
  for (const tgrsim::apps::CommandInfo& c : tgrsim::apps::kCommands) {
    std::string name(c.name);
    name.resize(12, ' ');
    out << "  " << name << c.summary << "\n";
  }
  out << "\nOptions:\n  -h, --help    this help\n  --version     the version\n";
}

// The folder of this executable (where the subcommand programs are).
std::string OwnFolder() {
  std::vector<char> path(4096);
  const ssize_t n = readlink("/proc/self/exe", path.data(), path.size() - 1);
  if (n <= 0) return ".";
  const std::string self(path.data(), static_cast<size_t>(n));
  const size_t slash = self.rfind('/');
  return slash == std::string::npos ? "." : self.substr(0, slash);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    PrintHelp(std::cerr);
    std::cerr << "tgrsim: a subcommand is required\n";
    return kExitBadInput;
  }
  const std::string_view first = argv[1];
  if (first == "-h" || first == "--help" || first == "--help-all") {
    PrintHelp(std::cout);
    return 0;
  }
  if (first == "--version") {
    std::cout << "tgrsim " << TGRSIM_VERSION << "\n";
    return 0;
  }
  for (const tgrsim::apps::CommandInfo& c : tgrsim::apps::kCommands) {
    if (c.name != first) continue;
    const std::string program = OwnFolder() + "/" + std::string(c.program);
    std::vector<char*> args(argv, argv + argc);
    args.push_back(nullptr);
    execv(program.c_str(), args.data());
    std::cerr << "tgrsim: cannot start " << program << " for '" << first << "' (" << std::strerror(errno)
              << "); it is built beside tgrsim\n";
    return kExitInternal;
  }
  std::string names;
  for (const tgrsim::apps::CommandInfo& c : tgrsim::apps::kCommands) names += (names.empty() ? "" : ", ") + std::string(c.name);
  std::cerr << "tgrsim: unknown subcommand '" << first << "' (subcommands: " << names << "; tgrsim --help)\n";
  return kExitBadInput;
}
