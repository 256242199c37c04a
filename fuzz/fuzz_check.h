#pragma once

// What every fuzz target asserts about a parser: an input either parses, or raises the project's
// InputError whose message starts with the file label it was given ("fuzz-input", then ":LINE:" for
// the formats that have lines). Any other exception escapes and libFuzzer reports it as a crash;
// a message without the label traps.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "common/input_error.h"

namespace tgrsim::fuzz {

inline constexpr std::string_view kLabel = "fuzz-input";

inline std::string_view AsText(const uint8_t* data, size_t size) {
  return std::string_view(reinterpret_cast<const char*>(data), size);
}

// Runs parse(); an InputError must name the label (when `labelled`), nothing else may escape it but
// what libFuzzer catches.
template <class F>
void ExpectParsedOrInputError(F parse, bool labelled = true) {
  try {
    parse();
  } catch (const InputError& error) {
    if (labelled && std::string_view(error.what()).substr(0, kLabel.size()) != kLabel) __builtin_trap();
  }
}

}  // namespace tgrsim::fuzz
