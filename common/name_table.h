#pragma once

// One table of names per enum, so that YAML files, flags, reports and error messages spell a value
// the same way and a reordered enum keeps meaning what the files say (no index casts).

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tgrsim {

// Value <-> name of an enum (or of any value type with ==).
template <class E>
class NameTable {
 public:
  NameTable(std::initializer_list<std::pair<E, const char*>> entries) : entries_(entries.begin(), entries.end()) {}

  // The name of a value; a value missing from the table is a programming error.
  const char* Name(E value) const {
    for (const auto& [v, name] : entries_) {
      if (v == value) return name;
    }
    throw std::logic_error("NameTable: a value without a name");
  }

  // The value of a name, or nothing.
  std::optional<E> Find(std::string_view name) const {
    for (const auto& [v, n] : entries_) {
      if (name == n) return v;
    }
    return std::nullopt;
  }

  // Every name, in table order.
  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& entry : entries_) names.emplace_back(entry.second);
    return names;
  }

 private:
  std::vector<std::pair<E, const char*>> entries_;
};

// "a, b or c": the names a message offers.
std::string JoinChoices(const std::vector<std::string>& names);

}  // namespace tgrsim
