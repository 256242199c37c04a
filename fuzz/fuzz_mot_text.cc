// MOTChallenge ground-truth, tracker and detection files (dataset/mot_file.h). The first byte picks
// the kind; the rest is the file.
#include "dataset/mot_file.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  using tgrsim::dataset::MotFileKind;
  const MotFileKind kinds[] = {MotFileKind::kGroundTruth, MotFileKind::kTracker, MotFileKind::kDetection};
  const MotFileKind kind = kinds[data[0] % 3];
  const std::string_view text = tgrsim::fuzz::AsText(data + 1, size - 1);
  tgrsim::fuzz::ExpectParsedOrInputError([&] {
    for (const tgrsim::dataset::MotRow& row : tgrsim::dataset::ParseMotText(text, tgrsim::fuzz::kLabel, kind, 100000)) {
      if (!(row.width >= 0.0 && row.height >= 0.0) || row.frame_index < 1 || row.frame_index > 100000) __builtin_trap();
    }
  });
  return 0;
}
