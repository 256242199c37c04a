// .npy matrices and deep_sort feature files, binary and text (dataset/npy_file.h,
// dataset/feature_detections.h). The first byte picks the parser.
#include "dataset/feature_detections.h"
#include "dataset/npy_file.h"
#include "fuzz/fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string_view bytes = tgrsim::fuzz::AsText(data + 1, size - 1);
  tgrsim::fuzz::ExpectParsedOrInputError([&] {
    switch (data[0] % 3) {
      case 0: tgrsim::dataset::ParseNpy(bytes, tgrsim::fuzz::kLabel); break;
      case 1: tgrsim::dataset::ParseFeatureNpy(bytes, tgrsim::fuzz::kLabel, 100000); break;
      default: tgrsim::dataset::ParseFeatureText(bytes, tgrsim::fuzz::kLabel, 100000); break;
    }
  });
  return 0;
}
