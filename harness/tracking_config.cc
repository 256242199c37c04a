#include "harness/tracking_config.h"

#include "common/input_error.h"
#include "common/yaml_fields.h"
#include "harness/tracking_fields.h"

namespace tgrsim::harness {

tracker::TrackingOptions ParseTrackingConfigYaml(std::string_view text, std::string_view file_label) {
  const std::string label(file_label);
  const YAML::Node root = LoadOneYamlDocument(text, label);
  tracker::TrackingOptions options;
  YamlReader reader(root, label);
  VisitTracking(reader, options);
  reader.Finish();
  ValidateAtKeyLine(reader, [&] { options.ValidateOrThrow(); });
  return options;
}

tracker::TrackingOptions ReadTrackingConfigFile(const std::filesystem::path& path) {
  tracker::TrackingOptions options = ParseTrackingConfigYaml(ReadTextFile(path), path.string());
  if (!options.onnx.model.empty() && options.onnx.model.is_relative())
    options.onnx.model = path.parent_path() / options.onnx.model;
  for (tracker::OnnxEmbedderConfig* c : {&options.learned_wb, &options.learned_hs}) {
    if (!c->model.empty() && c->model.is_relative()) c->model = path.parent_path() / c->model;
  }
  return options;
}

std::string FormatTrackingConfigYaml(const tracker::TrackingOptions& options) {
  tracker::TrackingOptions copy = options;
  YamlWriter writer;
  VisitTracking(writer, copy);
  return writer.Finish();
}

}  // namespace tgrsim::harness
