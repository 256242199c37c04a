// The YAML files (common/yaml_fields.h): scenarios, tracking configs, camera.yaml, experiments,
// and pass criteria. The first byte picks the reader.
#include "camera_model/camera_intrinsics.h"
#include "experiment/experiment.h"
#include "fuzz/fuzz_check.h"
#include "harness/criteria.h"
#include "harness/scenario.h"
#include "harness/tracking_config.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string_view text = tgrsim::fuzz::AsText(data + 1, size - 1);
  using tgrsim::fuzz::kLabel;
  switch (data[0] % 5) {
    case 0: tgrsim::fuzz::ExpectParsedOrInputError([&] { tgrsim::harness::ParseScenarioYaml(text, kLabel); }); break;
    case 1: tgrsim::fuzz::ExpectParsedOrInputError([&] { tgrsim::harness::ParseTrackingConfigYaml(text, kLabel); }); break;
    case 2: tgrsim::fuzz::ExpectParsedOrInputError([&] { tgrsim::camera_model::ParseCameraYaml(text, kLabel); }); break;
    case 3: tgrsim::fuzz::ExpectParsedOrInputError([&] { tgrsim::experiment::ParseExperimentYaml(text, kLabel, "."); }); break;
    default: tgrsim::fuzz::ExpectParsedOrInputError([&] { tgrsim::harness::ParseCriterion(text); }, false); break;
  }
  return 0;
}
