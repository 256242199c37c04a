#include "scenarios/tracking_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::scenarios {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  try {
    ParseTrackingConfigYaml(text, "cfg.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(TrackingConfigTest, EmptyFileIsTgrmptOnSimulatedDetections) {
  const tracker::TrackingOptions options = ParseTrackingConfigYaml("{}", "cfg.yaml");
  EXPECT_EQ(options.type, tracker::TrackerType::kTgrmpt);
  EXPECT_EQ(options.source, tracker::DetectionSource::kSimulated);
  EXPECT_EQ(options.tracker.gallery_budget, 50);
  EXPECT_EQ(options.tracker.max_cosine_distance, 0.7);
  EXPECT_EQ(options.embedder, tracker::EmbedderKind::kLearned);
  EXPECT_EQ(options.tracker.max_age, 0);
  EXPECT_EQ(options.parts, tracker::FeatureParts::kBoth);
  EXPECT_EQ(FormatTrackingConfigYaml(ParseTrackingConfigYaml("", "empty.yaml")), FormatTrackingConfigYaml(options));
}

TEST(TrackingConfigTest, TheTypeSetsThePresetWhateverTheKeyOrder) {
  // keys of the preset's section change it even when written before `type`
  const tracker::TrackingOptions options =
      ParseTrackingConfigYaml("tracker:\n  gallery_budget: 7\n  type: deepsort\n", "cfg.yaml");
  EXPECT_EQ(options.type, tracker::TrackerType::kDeepSort);
  EXPECT_EQ(options.tracker.gallery_budget, 7);
  EXPECT_TRUE(options.tracker.matching_cascade);
  EXPECT_EQ(options.tracker.max_age, 30);
  EXPECT_EQ(options.tracker.distance, tracker::GalleryDistance::kMin);
}

TEST(TrackingConfigTest, WrittenConfigReadsBackTheSame) {
  tracker::TrackingOptions options;
  options.SetTracker(tracker::TrackerType::kSort);
  options.tracker.n_init = 5;
  options.source = tracker::DetectionSource::kFeatures;
  options.features_wb = "feats/wb.npy";
  options.detector.jitter = 0.125;
  options.detector.seed = 99;
  options.hog.upscale = 2.0;
  options.embedder = tracker::EmbedderKind::kOnnx;
  options.onnx.model = "models/reid.onnx";
  options.onnx.output_dim = 128;
  options.onnx.std_rgb = {0.5, 0.25, 0.125};
  options.parts = tracker::FeatureParts::kHeadShoulder;
  options.byte_track.track_thresh = 0.6;
  const std::string text = FormatTrackingConfigYaml(options);
  const tracker::TrackingOptions back = ParseTrackingConfigYaml(text, "written");
  EXPECT_EQ(FormatTrackingConfigYaml(back), text);
  EXPECT_EQ(back.type, tracker::TrackerType::kSort);
  EXPECT_EQ(back.tracker.n_init, 5);
  EXPECT_FALSE(back.tracker.use_appearance);
  EXPECT_EQ(back.features_wb, "feats/wb.npy");
  EXPECT_EQ(back.detector.jitter, 0.125);
  EXPECT_EQ(back.detector.seed, 99u);
  EXPECT_EQ(back.hog.upscale, 2.0);
  EXPECT_EQ(back.onnx.model, "models/reid.onnx");
  EXPECT_EQ(back.onnx.std_rgb[2], 0.125);
  EXPECT_EQ(back.parts, tracker::FeatureParts::kHeadShoulder);
  EXPECT_EQ(back.byte_track.track_thresh, 0.6);
}

TEST(TrackingConfigTest, BadValuesNameLineAndKey) {
  EXPECT_EQ(ErrorOf("tracker:\n  type: magic\n"), "cfg.yaml:2: tracker.type must be one of tgrmpt, deepsort, sort, bytetrack, got 'magic'");
  EXPECT_EQ(ErrorOf("tracker:\n  n_init: 0\n"), "cfg.yaml:2: tracker.n_init must be at least 1, got 0");
  EXPECT_EQ(ErrorOf("detector:\n  source: sim\n  recall: 1.5\n"), "cfg.yaml:3: detector.recall must lie in [0, 1], got 1.5");
  EXPECT_THAT(ErrorOf("detector:\n  hog:\n    scale_step: 1\n"), HasSubstr("cfg.yaml:3: detector.hog.scale_step must lie in (1, 2]"));
  EXPECT_EQ(ErrorOf("embedder:\n  type: onnx\n  output_dim: 0\n  model: m.onnx\n"),
            "cfg.yaml:3: embedder.output_dim must lie in 1..65536, got 0");
  EXPECT_EQ(ErrorOf("embedder:\n  type: onnx\n"), "cfg.yaml:2: embedder.model must name an .onnx file");
  EXPECT_EQ(ErrorOf("tracker:\n  gallery: 5\n"), "cfg.yaml:2: unknown key 'tracker.gallery'");
  EXPECT_EQ(ErrorOf("embedder:\n  std_rgb: [1, 2]\n"), "cfg.yaml:2: embedder.std_rgb must be a list of 3 numbers");
}

}  // namespace
}  // namespace tgrsim::scenarios
