#pragma once

#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace tgrsim {

// Error in data a user gave us (a file, a flag); the CLI prints it and exits with code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An input error about one field of a config aggregate, thrown by its ValidateOrThrow: the field
// is named by its address, so that a reader that filled the field (YamlReader) can say at which
// line of which file the bad value stands.
class FieldError : public InputError {
 public:
  template <class T>
  FieldError(const T& field, const std::string& message) : InputError(message), field_(&field) {}
  const void* field() const { return field_; }

 private:
  const void* field_;
};

// Returns "file:line: message", the form every input error located in a file takes.
std::string LocatedMessage(std::string_view file, int line, std::string_view message);

// Returns text without leading and trailing spaces, tabs and carriage returns.
std::string_view TrimSpaces(std::string_view text);

// Returns the shortest text that reads back as the same double ("0.1", "-325.9", "1e+308"), for
// messages that name a value.
std::string ShortestText(double value);

// Throws InputError "NAME must lie in [0, 1], got VALUE" for the first value outside [0, 1] (or NaN).
void CheckUnitInterval(std::initializer_list<std::pair<const char*, double>> named_values);

// Reads a whole file into memory; throws InputError naming the path when it cannot.
std::string ReadTextFile(const std::filesystem::path& path);

// Writes text to a temporary name beside path, then renames it, so no half-written file is left.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view text);

}  // namespace tgrsim
