#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "tracker/sequence_tracking.h"

namespace tgrsim::harness {

// The tracker under test and where its detections come from, as YAML (docs/scenarios.md,
// "detector", "embedder", "tracker"): `tgrsim track --config FILE` reads such a file, and a
// scenario file holds the same sections (their field table: tracking_fields.h).

// Reads a tracking config (sections detector, embedder, tracker; every key optional, defaults as
// TrackingOptions: TGRMPT on simulated detections with the learned embedders). A relative
// embedder.model is taken relative to the file's folder. Errors name the file, line and key.
tracker::TrackingOptions ReadTrackingConfigFile(const std::filesystem::path& path);

// Parses tracking-config YAML text; file_label names it in messages.
tracker::TrackingOptions ParseTrackingConfigYaml(std::string_view text, std::string_view file_label);

// Returns the config as YAML with every value spelled out; ParseTrackingConfigYaml reads it back
// to the same options (exports are not part of it).
std::string FormatTrackingConfigYaml(const tracker::TrackingOptions& options);

}  // namespace tgrsim::harness
