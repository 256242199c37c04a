#include "apps/tracking_flags.h"

#include <vector>

#include "common/input_error.h"
#include "harness/tracking_config.h"

namespace tgrsim::apps {
namespace {

// Throws InputError naming the flag and the choices unless `value` is one of `names`.
void CheckChoice(const std::string& flag, const std::string& value, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (name == value) return;
  }
  throw InputError(flag + " must be " + JoinChoices(names) + ", got '" + value + "'");
}

// Sets one key of a tracker or detection-source config from a flag; throws InputError naming the
// flag when that config has no such key.
template <class T, class Config>
void SetKey(Config& config, const std::string& owner, const std::string& flag, const std::string& key, T value) {
  FieldSetter<T> setter(key, std::move(value));
  try {
    config.Visit(setter);
  } catch (const InputError& error) {
    throw InputError(flag + ": " + error.what());
  }
  if (!setter.Found()) throw InputError(flag + ": " + owner + " has no key " + key);
}

}  // namespace

void TrackingFlags::AddTo(CLI::App* cmd, const std::string& config_help) {
  cmd->add_option("--config", config, config_help);
  cmd->add_option("--tracker", tracker_name, JoinChoices(tracker::TrackerNames()) + " (sets that preset)");
  cmd->add_option("--features", features, "appearance parts: both ([f_wb, f_hs]), wb or hs");
  cmd->add_option("--boxes", boxes,
                  "boxes tracked and reported: wb (whole bodies) or hs (head-shoulders; score against gt_hs.txt)");
  cmd->add_option("--detections", detections,
                  "sim (simulated from the ground truth), files (det/det_wb.txt, det/det_hs.txt), hog (OpenCV's "
                  "HOG on the frames), learned (models/detector.onnx on the frames) or features:WB,HS (deep_sort files with "
                  "features, .npy or text; relative "
                  "to the sequence folder)");
  cmd->add_option("--embedder", embedder_spec,
                  "learned (the default: the shipped wb and hs models), builtin (colour descriptor) or onnx:PATH (a re-id model; "
                  "input size and output_dim via --config)");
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
  tracker::TrackingOptions options = config.empty() ? base : harness::ReadTrackingConfigFile(config);
  if (tracker_name) {
    CheckChoice("--tracker", *tracker_name, tracker::TrackerNames());
    options.tracker = tracker::MakeTrackerSpec(*tracker_name);
  }
  if (features) {
    const auto& names = NamesOf(tracker::FeatureParts{});
    CheckChoice("--features", *features, names.Names());
    options.parts = *names.Find(*features);
  }
  if (boxes) {
    const auto& names = NamesOf(tracker::TrackedBoxes{});
    CheckChoice("--boxes", *boxes, names.Names());
    options.boxes = *names.Find(*boxes);
  }
  if (detections) {
    const std::string& d = *detections;
    if (d == "features" || d.rfind("features:", 0) == 0) {
      const std::string files = d.size() > 9 ? d.substr(9) : "";
      const size_t comma = files.find(',');
      if (comma == std::string::npos || comma == 0 || comma + 1 == files.size()) {
        throw InputError("--detections features needs two files, features:WB,HS, got '" + d + "'");
      }
      options.detector = tracker::MakeDetectionSourceSpec("features");
      SetKey(*options.detector.config, "detection source features", "--detections", "features_wb", files.substr(0, comma));
      SetKey(*options.detector.config, "detection source features", "--detections", "features_hs", files.substr(comma + 1));
    } else {
      std::vector<std::string> names;
      for (const std::string& name : tracker::DetectionSourceNames())
        names.push_back(name == "features" ? "features:WB,HS" : name);
      CheckChoice("--detections", d, names);
      options.detector = tracker::MakeDetectionSourceSpec(d);
    }
  }
  const std::string source = "detection source " + options.detector.name;
  if (detector_model) {
    const std::vector<std::string> presets = options.detector.config->PresetNames();
    if (presets.empty()) throw InputError("--detector: " + source + " has no presets");
    CheckChoice("--detector", *detector_model, presets);
    options.detector.config->ApplyPreset(*detector_model);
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
  tracker::DetectionSourceConfig& d = *options.detector.config;
  if (detector_seed) SetKey(d, source, "--detector-seed", "seed", *detector_seed);
  if (false_positives) SetKey(d, source, "--false-positives", "false_positives", *false_positives);
  if (hs_miss) SetKey(d, source, "--hs-miss", "hs_miss", *hs_miss);
  if (jitter) SetKey(d, source, "--jitter", "jitter", *jitter);
  tracker::TrackerConfig& t = *options.tracker.config;
  const std::string owner = "tracker " + options.tracker.name;
  if (tau) SetKey(t, owner, "--tau", "max_cosine_distance", *tau);
  if (gallery) SetKey(t, owner, "--gallery", "gallery_budget", *gallery);
  if (max_age) SetKey(t, owner, "--max-age", "max_age", *max_age);
  if (distance) SetKey(t, owner, "--distance", "distance", *distance);
  options.ValidateOrThrow();
  return options;
}

std::string TrackingFlags::Text() const {
  std::string text;
  auto add = [&](const char* flag, const std::string& value) {
    text += (text.empty() ? "" : " ") + std::string(flag) + " " + value;
  };
  if (!config.empty()) add("--config", config);
  if (tracker_name) add("--tracker", *tracker_name);
  if (features) add("--features", *features);
  if (boxes) add("--boxes", *boxes);
  if (detections) add("--detections", *detections);
  if (embedder_spec) add("--embedder", *embedder_spec);
  if (detector_model) add("--detector", *detector_model);
  if (detector_seed) add("--detector-seed", std::to_string(*detector_seed));
  if (tau) add("--tau", ShortestText(*tau));
  if (gallery) add("--gallery", std::to_string(*gallery));
  if (distance) add("--distance", *distance);
  if (max_age) add("--max-age", std::to_string(*max_age));
  if (false_positives) add("--false-positives", ShortestText(*false_positives));
  if (hs_miss) add("--hs-miss", ShortestText(*hs_miss));
  if (jitter) add("--jitter", ShortestText(*jitter));
  return text;
}

}  // namespace tgrsim::apps
