#pragma once

// The trackers and detection sources the harness knows by name: one table each (tracker/registry.cc),
// read by configs, flags, reports and messages. Registering a tracker or a source is one line there.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/cloned.h"
#include "tracker/detection_source.h"
#include "tracker/tracker.h"

namespace tgrsim::tracker {

// One registered tracker: its name (tracker.type, --tracker), a line of help, its default config.
struct TrackerEntry {
  const char* name;
  const char* summary;
  std::unique_ptr<TrackerConfig> (*make_config)();
};

// One registered detection source: its name (detector.source, --detections), help, its default config.
struct DetectionSourceEntry {
  const char* name;
  const char* summary;
  std::unique_ptr<DetectionSourceConfig> (*make_config)();
};

// Every tracker / detection source, in the order help texts list them.
const std::vector<TrackerEntry>& RegisteredTrackers();
const std::vector<DetectionSourceEntry>& RegisteredDetectionSources();

// The registered names.
std::vector<std::string> TrackerNames();
std::vector<std::string> DetectionSourceNames();

// A tracker by its registered name with its config (starting as the name's defaults).
struct TrackerSpec {
  std::string name;
  Cloned<TrackerConfig> config;
};

// A detection source by its registered name with its config.
struct DetectionSourceSpec {
  std::string name;
  Cloned<DetectionSourceConfig> config;
};

// The registered tracker / source of that name with its default config; throws InputError naming
// the value and the registered names.
TrackerSpec MakeTrackerSpec(std::string_view name);
DetectionSourceSpec MakeDetectionSourceSpec(std::string_view name);

}  // namespace tgrsim::tracker
