#include "apps/tracking_flags.h"

#include <vector>

#include "common/input_error.h"
#include "scenarios/tracking_config.h"

namespace tgrsim::apps {
namespace {

// Returns the index of `value` among `names`, or throws naming the option and the choices.
int ChoiceIndex(const std::string& option, const std::string& value, const std::vector<std::string>& names) {
  for (size_t k = 0; k < names.size(); ++k) {
    if (names[k] == value) return static_cast<int>(k);
  }
  std::string allowed;
  for (size_t k = 0; k < names.size(); ++k) allowed += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  throw InputError(option + " must be " + allowed + ", got '" + value + "'");
}

}  // namespace

void TrackingFlags::AddTo(CLI::App* cmd, const std::string& config_help) {
  cmd->add_option("--config", config, config_help);
  cmd->add_option("--tracker", tracker_name, "tgrmpt, deepsort, sort or bytetrack (sets that preset)");
  cmd->add_option("--features", features, "appearance parts: both ([f_wb, f_hs]), wb or hs");
  cmd->add_option("--detections", detections,
                  "sim (simulated from the ground truth), files (det/det_wb.txt, det/det_hs.txt), hog (OpenCV's "
                  "HOG on the frames) or features:WB,HS (deep_sort files with features, .npy or text; relative "
                  "to the sequence folder)");
  cmd->add_option("--embedder", embedder_spec, "learned (the default: the shipped wb and hs models), builtin (colour descriptor) or onnx:PATH (a re-id model; input size and output_dim via --config)");
  cmd->add_option("--detector", detector_model, "simulated detector: default or perfect");
  cmd->add_option("--detector-seed", detector_seed, "seed of the simulated detector");
  cmd->add_option("--tau", tau, "appearance threshold (max cosine distance)");
  cmd->add_option("--gallery", gallery, "gallery budget (features per track)");
  cmd->add_option("--distance", distance, "gallery distance: mean or min");
  cmd->add_option("--max-age", max_age, "frames a lost track survives (0: forever)");
  cmd->add_option("--false-positives", false_positives, "simulated detector: false boxes per frame");
  cmd->add_option("--hs-miss", hs_miss, "simulated detector: extra share of missed head-shoulder boxes");
  cmd->add_option("--jitter", jitter, "simulated detector: box noise as a share of the box size");
}

tracker::TrackingOptions TrackingFlags::Apply(const tracker::TrackingOptions& base) const {
  tracker::TrackingOptions options = config.empty() ? base : scenarios::ReadTrackingConfigFile(config);
  if (tracker_name) {
    options.SetTracker(static_cast<tracker::TrackerType>(
        ChoiceIndex("--tracker", *tracker_name, {"tgrmpt", "deepsort", "sort", "bytetrack"})));
  }
  if (features) {
    options.parts = static_cast<tracker::FeatureParts>(ChoiceIndex("--features", *features, {"wb", "hs", "both"}));
  }
  if (detector_model) {
    const uint64_t seed = options.detector.seed;
    if (ChoiceIndex("--detector", *detector_model, {"default", "perfect"}) == 1) {
      options.detector = tracker::SimulatedDetectorConfig::Perfect();
    } else {
      options.detector = tracker::SimulatedDetectorConfig{};
    }
    options.detector.seed = seed;
  }
  if (detections) {
    const std::string& d = *detections;
    if (d.rfind("features:", 0) == 0) {
      const std::string files = d.substr(9);
      const size_t comma = files.find(',');
      if (comma == std::string::npos || comma == 0 || comma + 1 == files.size()) {
        throw InputError("--detections features needs two files, features:WB,HS, got '" + d + "'");
      }
      options.source = tracker::DetectionSource::kFeatures;
      options.features_wb = files.substr(0, comma);
      options.features_hs = files.substr(comma + 1);
    } else {
      options.source = static_cast<tracker::DetectionSource>(
          ChoiceIndex("--detections", d, {"sim", "files", "hog", "features:WB,HS"}));
    }
  }
  if (embedder_spec) {
    if (*embedder_spec == "builtin") {
      options.embedder = tracker::EmbedderKind::kBuiltin;
    } else if (*embedder_spec == "learned") {
      options.embedder = tracker::EmbedderKind::kLearned;
    } else if (embedder_spec->rfind("onnx:", 0) == 0 && embedder_spec->size() > 5) {
      options.embedder = tracker::EmbedderKind::kOnnx;
      options.onnx.model = embedder_spec->substr(5);
    } else {
      throw InputError("--embedder must be builtin, learned or onnx:PATH, got '" + *embedder_spec + "'");
    }
  }
  if (detector_seed) options.detector.seed = *detector_seed;
  if (false_positives) options.detector.false_positives = *false_positives;
  if (hs_miss) options.detector.hs_miss = *hs_miss;
  if (jitter) options.detector.jitter = *jitter;
  if (tau) options.tracker.max_cosine_distance = *tau;
  if (gallery) options.tracker.gallery_budget = *gallery;
  if (max_age) options.tracker.max_age = *max_age;
  if (distance) {
    options.tracker.distance = static_cast<tracker::GalleryDistance>(ChoiceIndex("--distance", *distance, {"min", "mean"}));
  }
  options.ValidateOrThrow();
  return options;
}


}  // namespace tgrsim::apps
