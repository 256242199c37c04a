#pragma once

// The field table of a tracking config (internal to scenarios/): read and written by
// tracking_config.cc and, inside scenario files, by scenario.cc.

#include <string>

#include "common/yaml_fields.h"
#include "tracker/sequence_tracking.h"

namespace tgrsim::harness {

// The field table of the three sections; `v` is a YamlReader or a YamlWriter (yaml_fields.h).
// detector.source and tracker.type come first: each picks a registered source / tracker
// (tracker/registry.h), whose own keys follow; the tracker type sets the preset that the
// section's other keys then change.
template <class V>
void VisitTracking(V& v, tracker::TrackingOptions& t) {
  VisitorOf<V> fields(v);
  v.Section("detector", [&] {
    std::string source = t.detector.name;
    v.Choice("source", source, tracker::DetectionSourceNames());
    v.OnRead([&] {
      if (source != t.detector.name) t.detector = tracker::MakeDetectionSourceSpec(source);
    });
    t.detector.config->Visit(fields);
  });
  v.Section("embedder", [&] {
    v.Choice("type", t.embedder);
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
    std::string type = t.tracker.name;
    v.Choice("type", type, tracker::TrackerNames());
    v.OnRead([&] { t.tracker = tracker::MakeTrackerSpec(type); });
    v.Choice("features", t.parts);
    v.Choice("boxes", t.boxes);
    v.Value("normalise_parts", t.normalise_parts);
    t.tracker.config->Visit(fields);
  });
}

}  // namespace tgrsim::harness
