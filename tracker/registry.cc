#include "tracker/registry.h"

#include "common/input_error.h"
#include "tracker/bot_sort_tracker.h"
#include "tracker/byte_tracker.h"
#include "tracker/deep_sort_tracker.h"
#include "tracker/file_detections.h"
#include "tracker/hog_detector.h"
#include "tracker/learned_detector.h"
#include "tracker/oc_sort_tracker.h"
#include "tracker/simulated_detector.h"

namespace tgrsim::tracker {

const std::vector<TrackerEntry>& RegisteredTrackers() {
  static const std::vector<TrackerEntry> kTrackers = {
      {"tgrmpt", "TGRMPT: DeepSORT with wb + hs appearance, mean gallery distance (the paper's)",
       [] { return ConfigOf(DeepSortConfig::Tgrmpt()); }},
      {"deepsort", "DeepSORT (nwojke's deep_sort_app)", [] { return ConfigOf(DeepSortConfig::DeepSort()); }},
      {"sort", "SORT: IoU only", [] { return ConfigOf(DeepSortConfig::Sort()); }},
      {"bytetrack", "ByteTrack (Zhang et al. 2022)", [] { return ConfigOf(ByteTrackConfig{}); }},
      {"ocsort", "OC-SORT (Cao et al. 2023)", [] { return ConfigOf(OcSortConfig{}); }},
      {"botsort", "BoT-SORT (Aharon et al. 2022) with the harness's embedders", [] { return ConfigOf(BotSortConfig{}); }},
  };
  return kTrackers;
}

const std::vector<DetectionSourceEntry>& RegisteredDetectionSources() {
  static const std::vector<DetectionSourceEntry> kSources = {
      {"sim", "simulated from the ground truth (gt/gt.txt, gt/gt_hs.txt)",
       [] { return SourceConfigOf(SimulatedDetectorConfig{}); }},
      {"files", "MOTChallenge detection files det/det_wb.txt, det/det_hs.txt",
       [] { return SourceConfigOf(FileDetectionsConfig{}); }},
      {"hog", "OpenCV's HOG people detector on the frames (whole-body boxes only)",
       [] { return SourceConfigOf(HogDetectorConfig{}); }},
      {"features", "deep_sort files with features (.npy or text)", [] { return SourceConfigOf(FeatureFilesConfig{}); }},
      {"learned", "the learned wb + hs detector on the frames (models/detector.onnx, detector/train.py)",
       [] { return SourceConfigOf(LearnedDetectorConfig{}); }},
  };
  return kSources;
}

namespace {

template <class Entry>
std::vector<std::string> NamesIn(const std::vector<Entry>& entries) {
  std::vector<std::string> names;
  for (const Entry& entry : entries) names.emplace_back(entry.name);
  return names;
}

template <class Entry>
const Entry& FindOrThrow(const std::vector<Entry>& entries, std::string_view name, const char* what) {
  for (const Entry& entry : entries) {
    if (name == entry.name) return entry;
  }
  throw InputError(std::string(what) + " must be " + JoinChoices(NamesIn(entries)) + ", got '" + std::string(name) + "'");
}

}  // namespace

std::vector<std::string> TrackerNames() { return NamesIn(RegisteredTrackers()); }
std::vector<std::string> DetectionSourceNames() { return NamesIn(RegisteredDetectionSources()); }

TrackerSpec MakeTrackerSpec(std::string_view name) {
  const TrackerEntry& entry = FindOrThrow(RegisteredTrackers(), name, "tracker.type");
  return {entry.name, Cloned<TrackerConfig>(entry.make_config())};
}

DetectionSourceSpec MakeDetectionSourceSpec(std::string_view name) {
  const DetectionSourceEntry& entry = FindOrThrow(RegisteredDetectionSources(), name, "detector.source");
  return {entry.name, Cloned<DetectionSourceConfig>(entry.make_config())};
}

}  // namespace tgrsim::tracker
