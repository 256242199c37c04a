#include "apps/command_main.h"

#include <signal.h>

#include <exception>
#include <iostream>

#include "common/input_error.h"

namespace tgrsim::apps {
namespace {
constexpr int kExitFailed = 1;         // a scenario ran and a pass criterion failed
constexpr int kExitBadInput = 2;       // bad input: a file, a flag
constexpr int kExitInternal = 3;       // a bug: an invariant broke
constexpr int kExitNotRealised = 4;    // a scenario's scripted event did not happen: it tested nothing
constexpr int kExitReplayDiffers = 5;  // a replayed scenario's ground truth or tracks differ from its record
}  // namespace

int RunCommandLine(int argc, char** argv, const std::function<void(CLI::App&)>& add) {
  // past `ulimit -f` a write must fail with EFBIG (and be reported as an input error with the
  // file's name), not kill the process with SIGXFSZ midway through a file
  signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"tgrsim: synthetic tour-guide-robot tracking scenarios, tracker and evaluator", "tgrsim"};
  app.require_subcommand(1);
  try {
    add(app);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return app.exit(help);
  } catch (const CLI::CallForAllHelp& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& error) {
    std::cerr << "tgrsim: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const ScenarioFailed& failed) {
    std::cerr << "tgrsim: " << failed.what() << "\n";
    return kExitFailed;
  } catch (const PremiseFailed& unrealised) {
    std::cerr << "tgrsim: " << unrealised.what() << "\n";
    return kExitNotRealised;
  } catch (const ReplayDiffers& differs) {
    std::cerr << "tgrsim: " << differs.what() << "\n";
    return kExitReplayDiffers;
  } catch (const InputError& error) {
    std::cerr << "tgrsim: " << error.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& error) {
    std::cerr << "tgrsim: internal error: " << error.what() << "\n";
    return kExitInternal;
  }
  return 0;
}

}  // namespace tgrsim::apps
