#include "harness/tracking_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"
#include "tracker/byte_tracker.h"
#include "tracker/deep_sort_tracker.h"
#include "tracker/file_detections.h"
#include "tracker/hog_detector.h"
#include "tracker/simulated_detector.h"

namespace tgrsim::harness {
namespace {

using ::testing::HasSubstr;

std::string TrackingConfigErrorOf(const std::string& text) {
  try {
    ParseTrackingConfigYaml(text, "cfg.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

tracker::DeepSortConfig& DeepSort(tracker::TrackingOptions& options) {
  tracker::DeepSortConfig* config = tracker::ConfigAs<tracker::DeepSortConfig>(*options.tracker.config);
  if (config == nullptr) throw std::logic_error("not a DeepSORT-family tracker");
  return *config;
}

template <class Config>
Config& Source(tracker::TrackingOptions& options) {
  Config* config = tracker::ConfigAs<Config>(*options.detector.config);
  if (config == nullptr) throw std::logic_error("another detection source");
  return *config;
}

TEST(TrackingConfigTest, EmptyFileIsTgrmptOnSimulatedDetections) {
  tracker::TrackingOptions options = ParseTrackingConfigYaml("{}", "cfg.yaml");
  EXPECT_EQ(options.tracker.name, "tgrmpt");
  EXPECT_EQ(options.detector.name, "sim");
  EXPECT_EQ(DeepSort(options).gallery_budget, 50);
  EXPECT_EQ(DeepSort(options).max_cosine_distance, 0.7);
  EXPECT_EQ(options.embedder, tracker::EmbedderKind::kLearned);
  EXPECT_EQ(DeepSort(options).max_age, 0);
  EXPECT_EQ(options.parts, tracker::FeatureParts::kBoth);
  EXPECT_EQ(FormatTrackingConfigYaml(ParseTrackingConfigYaml("", "empty.yaml")), FormatTrackingConfigYaml(options));
}

TEST(TrackingConfigTest, TheTypeSetsThePresetWhateverTheKeyOrder) {
  // keys of the preset's section change it even when written before `type`
  tracker::TrackingOptions options = ParseTrackingConfigYaml("tracker:\n  gallery_budget: 7\n  type: deepsort\n", "cfg.yaml");
  EXPECT_EQ(options.tracker.name, "deepsort");
  EXPECT_EQ(DeepSort(options).gallery_budget, 7);
  EXPECT_TRUE(DeepSort(options).matching_cascade);
  EXPECT_EQ(DeepSort(options).max_age, 30);
  EXPECT_EQ(DeepSort(options).distance, tracker::GalleryDistance::kMin);
}

TEST(TrackingConfigTest, WrittenConfigReadsBackTheSame) {
  tracker::TrackingOptions options;
  options.tracker = tracker::MakeTrackerSpec("sort");
  DeepSort(options).n_init = 5;
  options.detector = tracker::MakeDetectionSourceSpec("features");
  Source<tracker::FeatureFilesConfig>(options).features_wb = "feats/wb.npy";
  options.embedder = tracker::EmbedderKind::kOnnx;
  options.onnx.model = "models/reid.onnx";
  options.onnx.output_dim = 128;
  options.onnx.std_rgb = {0.5, 0.25, 0.125};
  options.parts = tracker::FeatureParts::kHeadShoulder;
  const std::string text = FormatTrackingConfigYaml(options);
  tracker::TrackingOptions back = ParseTrackingConfigYaml(text, "written");
  EXPECT_EQ(FormatTrackingConfigYaml(back), text);
  EXPECT_EQ(back.tracker.name, "sort");
  EXPECT_EQ(DeepSort(back).n_init, 5);
  EXPECT_FALSE(DeepSort(back).use_appearance);
  EXPECT_EQ(Source<tracker::FeatureFilesConfig>(back).features_wb, "feats/wb.npy");
  EXPECT_EQ(back.onnx.model, "models/reid.onnx");
  EXPECT_EQ(back.onnx.std_rgb[2], 0.125);
  EXPECT_EQ(back.parts, tracker::FeatureParts::kHeadShoulder);
}

TEST(TrackingConfigTest, EachRegisteredKindWritesAndReadsItsOwnKeys) {
  // every tracker and source of the registry: the written file reads back to the same text, and
  // a key changed in the file reaches that kind's config
  for (const std::string& name : tracker::TrackerNames()) {
    tracker::TrackingOptions options;
    options.tracker = tracker::MakeTrackerSpec(name);
    const std::string text = FormatTrackingConfigYaml(options);
    EXPECT_EQ(FormatTrackingConfigYaml(ParseTrackingConfigYaml(text, name)), text) << name;
    EXPECT_NE(text.find("type: " + name), std::string::npos) << text;
  }
  for (const std::string& name : tracker::DetectionSourceNames()) {
    tracker::TrackingOptions options;
    options.detector = tracker::MakeDetectionSourceSpec(name);
    const std::string text = FormatTrackingConfigYaml(options);
    EXPECT_EQ(FormatTrackingConfigYaml(ParseTrackingConfigYaml(text, name)), text) << name;
  }
  tracker::TrackingOptions sim = ParseTrackingConfigYaml("detector:\n  jitter: 0.125\n  seed: 99\n", "sim.yaml");
  EXPECT_EQ(Source<tracker::SimulatedDetectorConfig>(sim).jitter, 0.125);
  EXPECT_EQ(Source<tracker::SimulatedDetectorConfig>(sim).seed, 99u);
  tracker::TrackingOptions hog = ParseTrackingConfigYaml("detector:\n  source: hog\n  hog:\n    upscale: 2\n", "hog.yaml");
  EXPECT_EQ(Source<tracker::HogDetectorConfig>(hog).upscale, 2.0);
  tracker::TrackingOptions byte = ParseTrackingConfigYaml("tracker:\n  type: bytetrack\n  track_thresh: 0.6\n", "b.yaml");
  EXPECT_EQ(tracker::ConfigAs<tracker::ByteTrackConfig>(*byte.tracker.config)->track_thresh, 0.6);
}

TEST(TrackingConfigTest, KeysOfAnotherKindAreUnknown) {
  EXPECT_EQ(TrackingConfigErrorOf("tracker:\n  type: bytetrack\n  gallery_budget: 5\n"), "cfg.yaml:3: unknown key 'tracker.gallery_budget'");
  EXPECT_EQ(TrackingConfigErrorOf("detector:\n  source: hog\n  recall: 0.5\n"), "cfg.yaml:3: unknown key 'detector.recall'");
}

TEST(TrackingConfigTest, BadValuesNameLineAndKey) {
  EXPECT_EQ(
      TrackingConfigErrorOf("tracker:\n  type: magic\n"), "cfg.yaml:2: tracker.type must be one of " + [] {
        std::string names;
        for (const std::string& n : tracker::TrackerNames()) names += (names.empty() ? "" : ", ") + n;
        return names;
      }() + ", got 'magic'");
  EXPECT_EQ(TrackingConfigErrorOf("tracker:\n  n_init: 0\n"), "cfg.yaml:2: tracker.n_init must be at least 1, got 0");
  EXPECT_EQ(TrackingConfigErrorOf("detector:\n  source: sim\n  recall: 1.5\n"), "cfg.yaml:3: detector.recall must lie in [0, 1], got 1.5");
  EXPECT_THAT(TrackingConfigErrorOf("detector:\n  source: hog\n  hog:\n    scale_step: 1\n"),
              HasSubstr("cfg.yaml:4: detector.hog.scale_step must lie in (1, 2]"));
  EXPECT_EQ(TrackingConfigErrorOf("embedder:\n  type: onnx\n  output_dim: 0\n  model: m.onnx\n"),
            "cfg.yaml:3: embedder.output_dim must lie in 1..65536, got 0");
  EXPECT_EQ(TrackingConfigErrorOf("embedder:\n  type: onnx\n"), "cfg.yaml:2: embedder.model must name an .onnx file");
  EXPECT_EQ(TrackingConfigErrorOf("tracker:\n  gallery: 5\n"), "cfg.yaml:2: unknown key 'tracker.gallery'");
  EXPECT_EQ(TrackingConfigErrorOf("embedder:\n  std_rgb: [1, 2]\n"), "cfg.yaml:2: embedder.std_rgb must be a list of 3 numbers");
}

}  // namespace
}  // namespace tgrsim::harness
