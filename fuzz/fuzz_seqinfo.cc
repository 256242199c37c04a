// seqinfo.ini (dataset/seqinfo.h).
#include "dataset/seqinfo.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  tgrsim::fuzz::ExpectParsedOrInputError([&] {
    const tgrsim::dataset::SeqInfo info = tgrsim::dataset::ParseSeqInfo(tgrsim::fuzz::AsText(data, size), tgrsim::fuzz::kLabel);
    if (info.seq_length < 1) __builtin_trap();
  });
  return 0;
}
