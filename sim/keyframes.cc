#include "sim/keyframes.h"

#include <utility>

#include "common/input_error.h"
#include "sim/mujoco_model.h"

namespace tgrsim::sim {
namespace {

// Returns text with XML's five special characters as entities.
std::string XmlEscaped(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// Appends ` name="v0 v1 ..."` unless values is empty (MuJoCo then keeps the model's defaults).
void AppendNumbers(std::string& xml, const char* name, std::span<const double> values) {
  if (values.empty()) return;
  xml += ' ';
  xml += name;
  xml += "=\"";
  for (size_t k = 0; k < values.size(); ++k) {
    if (k > 0) xml += ' ';
    xml += ShortestText(values[k]);
  }
  xml += '"';
}

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

}  // namespace

Keyframe KeyframeOf(const mjModel& model, const mjData& data, std::string name, double time_s) {
  Keyframe key;
  key.name = std::move(name);
  key.time_s = time_s;
  key.qpos.assign(data.qpos, data.qpos + model.nq);
  key.mpos.assign(data.mocap_pos, data.mocap_pos + 3 * model.nmocap);
  key.mquat.assign(data.mocap_quat, data.mocap_quat + 4 * model.nmocap);
  return key;
}

std::string AppendKeyframes(std::string_view mjcf, std::span<const Keyframe> keys) {
  const size_t end = mjcf.rfind("</mujoco>");
  if (end == std::string_view::npos) throw InputError("the MJCF text has no closing </mujoco> to put keyframes before");
  std::string xml(mjcf.substr(0, end));
  xml += "<keyframe>\n";
  for (const Keyframe& key : keys) {
    xml += "  <key name=\"" + XmlEscaped(key.name) + "\" time=\"" + ShortestText(key.time_s) + "\"";
    AppendNumbers(xml, "qpos", key.qpos);
    AppendNumbers(xml, "mpos", key.mpos);
    AppendNumbers(xml, "mquat", key.mquat);
    xml += "/>\n";
  }
  xml += "</keyframe>\n";
  xml += mjcf.substr(end);
  return xml;
}

std::vector<std::string> FileReferences(std::string_view mjcf) {
  std::vector<std::string> files;
  size_t i = 0;
  const size_t n = mjcf.size();
  while (i < n) {
    if (mjcf.compare(i, 4, "<!--") == 0) {
      const size_t close = mjcf.find("-->", i + 4);
      i = close == std::string_view::npos ? n : close + 3;
      continue;
    }
    if (mjcf[i] != '<') {
      ++i;
      continue;
    }
    // a tag: its name, then name="value" pairs up to > (values may hold > inside their quotes)
    ++i;
    while (i < n && !IsSpace(mjcf[i]) && mjcf[i] != '>' && mjcf[i] != '/') ++i;
    while (i < n && mjcf[i] != '>') {
      if (IsSpace(mjcf[i]) || mjcf[i] == '/' || mjcf[i] == '?') {
        ++i;
        continue;
      }
      const size_t name_begin = i;
      while (i < n && !IsSpace(mjcf[i]) && mjcf[i] != '=' && mjcf[i] != '>' && mjcf[i] != '/') ++i;
      const std::string_view name = mjcf.substr(name_begin, i - name_begin);
      while (i < n && IsSpace(mjcf[i])) ++i;
      if (i >= n || mjcf[i] != '=') continue;
      ++i;
      while (i < n && IsSpace(mjcf[i])) ++i;
      if (i >= n || (mjcf[i] != '"' && mjcf[i] != '\'')) continue;
      const char quote = mjcf[i++];
      const size_t value_begin = i;
      while (i < n && mjcf[i] != quote) ++i;
      if (name.substr(0, 4) == "file") files.emplace_back(mjcf.substr(value_begin, i - value_begin));
      if (i < n) ++i;
    }
    if (i < n) ++i;
  }
  return files;
}

int CompiledKeyCount(std::string_view mjcf, std::string_view name) { return LoadModelFromXml(mjcf, name)->nkey; }

}  // namespace tgrsim::sim
