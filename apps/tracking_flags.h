#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "tracker/sequence_tracking.h"

namespace tgrsim::apps {

// The command-line flags that choose and tune the tracker under test (`tgrsim track`, `tgrsim
// run`); each one given overrides the config it is applied to.
struct TrackingFlags {
  std::string config;  // --config FILE: the detector, embedder and tracker sections
  std::optional<std::string> tracker_name;
  std::optional<std::string> features;
  std::optional<std::string> boxes;
  std::optional<std::string> detector_model;
  std::optional<uint64_t> detector_seed;
  std::optional<double> tau;
  std::optional<int> gallery;
  std::optional<std::string> distance;
  std::optional<int> max_age;
  std::optional<double> false_positives;
  std::optional<double> hs_miss;
  std::optional<double> jitter;
  std::optional<std::string> detections;
  std::optional<std::string> embedder_spec;

  // Adds the flags to a subcommand; config_help says what --config replaces.
  void AddTo(CLI::App* command, const std::string& config_help);

  // Returns `base` (or the --config file's options, when given) with the flags applied and
  // validated; throws InputError naming a bad flag value.
  tracker::TrackingOptions Apply(const tracker::TrackingOptions& base) const;

  // The flags given, as a command line would spell them ("--tracker bytetrack --gallery 1"; "" for none).
  std::string Text() const;
};

}  // namespace tgrsim::apps
