#include "common/yaml_fields.h"

namespace tgrsim {

YAML::Node LoadOneYamlDocument(std::string_view text, const std::string& label) {
  try {
    const std::vector<YAML::Node> documents = YAML::LoadAll(std::string(text));
    if (documents.empty()) return YAML::Node(YAML::NodeType::Map);
    if (documents.size() != 1) {
      throw InputError(label + ": expected one YAML document, found " + std::to_string(documents.size()));
    }
    return documents[0];
  } catch (const YAML::Exception& error) {
    throw InputError(LocatedMessage(label, error.mark.line + 1, "YAML syntax: " + error.msg));
  }
}

}  // namespace tgrsim
