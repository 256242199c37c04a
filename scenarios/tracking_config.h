#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "tracker/sequence_tracking.h"

namespace tgrsim::scenarios {

// The tracker under test and where its detections come from, as YAML (docs/scenarios.md,
// "detector", "embedder", "tracker"): `tgrsim track --config FILE` reads such a file, and a
// scenario file holds the same sections.

// The field table of the three sections; `v` is a YamlReader or a YamlWriter (yaml_fields.h).
// tracker.type comes first: it sets the preset that the section's other keys then change.
template <class V>
void VisitTracking(V& v, tracker::TrackingOptions& t) {
  static const std::vector<std::string> kSources = {"sim", "files", "hog", "features"};
  static const std::vector<std::string> kEmbedders = {"builtin", "onnx", "learned"};
  static const std::vector<std::string> kTrackers = {"tgrmpt", "deepsort", "sort", "bytetrack"};
  static const std::vector<std::string> kParts = {"wb", "hs", "both"};
  static const std::vector<std::string> kDistances = {"min", "mean"};
  v.Section("detector", [&] {
    int source = static_cast<int>(t.source);
    v.Choice("source", source, kSources);
    t.source = static_cast<tracker::DetectionSource>(source);
    std::string wb = t.features_wb.string();
    std::string hs = t.features_hs.string();
    v.Value("features_wb", wb);
    v.Value("features_hs", hs);
    t.features_wb = wb;
    t.features_hs = hs;
    tracker::SimulatedDetectorConfig& d = t.detector;
    v.Value("seed", d.seed);
    v.Value("recall", d.recall);
    v.Value("visibility_zero", d.visibility_zero);
    v.Value("visibility_full", d.visibility_full);
    v.Value("height_zero_px", d.height_zero_px);
    v.Value("height_full_px", d.height_full_px);
    v.Value("width_zero_px", d.width_zero_px);
    v.Value("width_full_px", d.width_full_px);
    v.Value("jitter", d.jitter);
    v.Value("false_positives", d.false_positives);
    v.Value("hs_miss", d.hs_miss);
    v.Value("confidence_mean", d.confidence_mean);
    v.Value("confidence_floor", d.confidence_floor);
    v.Value("confidence_std", d.confidence_std);
    v.Section("hog", [&] {
      tracker::HogDetectorConfig& h = t.hog;
      v.Value("upscale", h.upscale);
      v.Value("hit_threshold", h.hit_threshold);
      v.Value("scale_step", h.scale_step);
      v.Value("window_stride_px", h.window_stride_px);
      v.Value("group_threshold", h.group_threshold);
      v.Value("shrink_width", h.shrink_width);
      v.Value("shrink_height", h.shrink_height);
    });
  });
  v.Section("embedder", [&] {
    int type = static_cast<int>(t.embedder);
    v.Choice("type", type, kEmbedders);
    t.embedder = static_cast<tracker::EmbedderKind>(type);
    tracker::OnnxEmbedderConfig& o = t.onnx;
    std::string model = o.model.string();
    v.Value("model", model);
    o.model = model;
    v.Value("input_width_px", o.input_width_px);
    v.Value("input_height_px", o.input_height_px);
    v.Value("output_dim", o.output_dim);
    v.Value("mean_rgb", o.mean_rgb);
    v.Value("std_rgb", o.std_rgb);
    // learned: the shipped models unless named here
    std::string wb_model = t.learned_wb.model.string();
    std::string hs_model = t.learned_hs.model.string();
    v.Value("wb_model", wb_model);
    v.Value("hs_model", hs_model);
    t.learned_wb.model = wb_model;
    t.learned_hs.model = hs_model;
  });
  v.Section("tracker", [&] {
    int type = static_cast<int>(t.type);
    v.Choice("type", type, kTrackers);
    v.OnRead([&] { t.SetTracker(static_cast<tracker::TrackerType>(type)); });
    int parts = static_cast<int>(t.parts);
    v.Choice("features", parts, kParts);
    t.parts = static_cast<tracker::FeatureParts>(parts);
    v.Value("normalise_parts", t.normalise_parts);
    tracker::DeepSortConfig& c = t.tracker;
    v.Value("use_appearance", c.use_appearance);
    v.Value("matching_cascade", c.matching_cascade);
    v.Value("gating", c.gating);
    int distance = static_cast<int>(c.distance);
    v.Choice("distance", distance, kDistances);
    c.distance = static_cast<tracker::GalleryDistance>(distance);
    v.Value("gallery_budget", c.gallery_budget);
    v.Value("max_cosine_distance", c.max_cosine_distance);
    v.Value("max_iou_distance", c.max_iou_distance);
    v.Value("max_age", c.max_age);
    v.Value("n_init", c.n_init);
    v.Value("min_confidence", c.min_confidence);
    tracker::ByteTrackConfig& b = t.byte_track;
    v.Value("track_thresh", b.track_thresh);
    v.Value("low_thresh", b.low_thresh);
    v.Value("new_track_margin", b.new_track_margin);
    v.Value("match_thresh", b.match_thresh);
    v.Value("second_match_thresh", b.second_match_thresh);
    v.Value("unconfirmed_thresh", b.unconfirmed_thresh);
    v.Value("track_buffer", b.track_buffer);
    v.Value("duplicate_iou_distance", b.duplicate_iou_distance);
  });
}

// Reads a tracking config (sections detector, embedder, tracker; every key optional, defaults as
// TrackingOptions: TGRMPT on simulated detections with the learned embedders). A relative
// embedder.model is taken relative to the file's folder. Errors name the file, line and key.
tracker::TrackingOptions ReadTrackingConfigFile(const std::filesystem::path& path);

// Parses tracking-config YAML text; file_label names it in messages.
tracker::TrackingOptions ParseTrackingConfigYaml(std::string_view text, std::string_view file_label);

// Returns the config as YAML with every value spelled out; ParseTrackingConfigYaml reads it back
// to the same options (exports are not part of it).
std::string FormatTrackingConfigYaml(const tracker::TrackingOptions& options);

}  // namespace tgrsim::scenarios
