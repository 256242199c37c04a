// TrackEval seqmaps (dataset/trackeval_layout.h): every name read must be a plain folder name,
// listed once.
#include <set>
#include <string>

#include "dataset/trackeval_layout.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  tgrsim::fuzz::ExpectParsedOrInputError([&] {
    const std::vector<std::string> names = tgrsim::dataset::ParseSeqmap(tgrsim::fuzz::AsText(data, size), tgrsim::fuzz::kLabel);
    if (names.empty()) __builtin_trap();
    std::set<std::string> seen;
    for (const std::string& name : names) {
      if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos ||
          name.find('\0') != std::string::npos || !seen.insert(name).second) {
        __builtin_trap();
      }
    }
  });
  return 0;
}
