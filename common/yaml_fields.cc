#include "common/yaml_fields.h"

namespace tgrsim {
namespace {

// Calls visit(line number, line) for each line of text (without its '\n').
template <class F>
void ForEachLine(std::string_view text, F visit) {
  int line = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    visit(++line, text.substr(pos, end - pos));
    pos = end + 1;
  }
}

// yaml-cpp 0.7 never returns (it allocates nodes until memory runs out) when a document's first
// node starts with ',' ("," or "&a," or "--- !t ,", properties and comment lines before it
// included), and on "- &a," (found by fuzz/fuzz_yaml). Neither is valid YAML (',' cannot start a
// plain scalar), so such text is refused with its line before yaml-cpp sees it.
void RefuseWhatYamlCppLoopsOn(std::string_view text, const std::string& label) {
  auto fail = [&](int line, std::string_view what) {
    throw InputError(LocatedMessage(label, line, "YAML syntax: " + std::string(what) + " ',' cannot start a node"));
  };
  bool document_start = true;
  ForEachLine(text, [&](int line, std::string_view l) {
    size_t k = 0;
    auto skip_blanks = [&] {
      while (k < l.size() && (l[k] == ' ' || l[k] == '\t' || l[k] == '\r')) ++k;
    };
    // a node property: '&name' or '!tag' up to a blank or ','
    auto skip_property = [&] {
      size_t j = k + 1;
      while (j < l.size() && l[j] != ' ' && l[j] != '\t' && l[j] != ',') ++j;
      k = j;
      skip_blanks();
    };
    skip_blanks();
    if (k == l.size() || l[k] == '#') return;
    if (document_start && l[k] == '%') return;  // a directive
    if (l.substr(k, 3) == "---") {
      document_start = true;
      k += 3;
      skip_blanks();
    }
    if (document_start) {
      while (k < l.size() && (l[k] == '&' || l[k] == '!')) skip_property();
      if (k < l.size() && l[k] == ',') fail(line, "the document starts with ',':");
      if (k < l.size() && l[k] != '#') document_start = false;
    }
    // "- &a," anywhere
    while (k < l.size() && l[k] == '-' && (k + 1 == l.size() || l[k + 1] == ' ' || l[k + 1] == '\t')) {
      ++k;
      skip_blanks();
    }
    if (k < l.size() && (l[k] == '&' || l[k] == '!')) {
      skip_property();
      if (k < l.size() && l[k] == ',') fail(line, "an anchor or tag followed by ',':");
    }
  });
}

// The documents a text holds, counted by their "---" markers at the start of a line (a marker before
// any content opens the first one), and whether it holds any content at all (comments and blank
// lines are none). yaml-cpp's LoadAll is not used for this: on some inputs it returns an endless
// stream of documents (found by fuzz/fuzz_yaml).
struct DocumentCount {
  int documents{0};
  bool content{false};
};
DocumentCount CountDocuments(std::string_view text) {
  DocumentCount count;
  bool open = false;  // a document has begun (by a marker or by content)
  ForEachLine(text, [&](int, std::string_view l) {
    const bool marker = l.substr(0, 3) == "---" && (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
    size_t k = 0;
    while (k < l.size() && (l[k] == ' ' || l[k] == '\t' || l[k] == '\r')) ++k;
    const bool blank = k == l.size() || l[k] == '#' || (!open && l[k] == '%');
    if (marker) {
      ++count.documents;
      open = true;
      const std::string_view rest = TrimSpaces(l.substr(3));
      if (!rest.empty() && rest[0] != '#') count.content = true;
    } else if (!blank) {
      count.content = true;
      if (!open) {
        ++count.documents;
        open = true;
      }
    }
  });
  return count;
}

}  // namespace

YAML::Node LoadOneYamlDocument(std::string_view text, const std::string& label) {
  RefuseWhatYamlCppLoopsOn(text, label);
  const DocumentCount count = CountDocuments(text);
  if (count.documents > 1) {
    throw InputError(label + ": expected one YAML document, found " + std::to_string(count.documents));
  }
  if (!count.content) return YAML::Node(YAML::NodeType::Map);  // an empty file: every default
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& error) {
    throw InputError(LocatedMessage(label, error.mark.line + 1, "YAML syntax: " + error.msg));
  }
}

}  // namespace tgrsim
