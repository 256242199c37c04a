#include "common/input_error.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>

#include "common/staged_folder.h"

namespace tgrsim {

std::string LocatedMessage(std::string_view file, int line, std::string_view message) {
  std::string text(file);
  text += ':';
  text += std::to_string(line);
  text += ": ";
  text += message;
  return text;
}

std::string_view TrimSpaces(std::string_view text) {
  const size_t first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const size_t last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

std::string ShortestText(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string ReadTextFile(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(path.string() + ": is a directory, expected a file");
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream) {
    const bool exists = std::filesystem::exists(path, error);
    throw InputError(path.string() + (exists ? ": cannot be read" : ": no such file"));
  }
  // a regular file is read in one go; a pipe or a procfs file (size 0 or unknown) in chunks
  std::string text;
  const auto size = std::filesystem::is_regular_file(path, error) ? std::filesystem::file_size(path, error) : 0;
  if (!error && size > 0) text.reserve(static_cast<size_t>(size));
  char chunk[1 << 16];
  while (stream.read(chunk, sizeof(chunk)) || stream.gcount() > 0) {
    text.append(chunk, static_cast<size_t>(stream.gcount()));
  }
  if (stream.bad()) {
    throw InputError(path.string() + ": read failed");
  }
  return text;
}

void WriteFileAtomically(const std::filesystem::path& path, std::string_view text) {
  // a name of this process and call, so concurrent writers of one path never share a temporary
  const std::filesystem::path temporary = path.string() + ".tmp-tgrsim-" + StagingSuffix();
  {
    std::ofstream stream(temporary, std::ios::binary | std::ios::trunc);
    if (!stream) {
      throw InputError(path.string() + ": cannot be written (" + std::strerror(errno) + ")");
    }
    stream.write(text.data(), static_cast<std::streamsize>(text.size()));
    stream.flush();
    if (!stream) {
      const int cause = errno;  // EFBIG past `ulimit -f`, ENOSPC on a full disk
      std::error_code ignored;
      std::filesystem::remove(temporary, ignored);
      throw InputError(path.string() + ": write failed (" + std::strerror(cause) + ")");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw InputError(path.string() + ": cannot be written (" + error.message() + ")");
  }
}

void CheckUnitInterval(std::initializer_list<std::pair<const char*, double>> named_values) {
  for (const auto& [name, value] : named_values) {
    if (!(value >= 0.0 && value <= 1.0)) throw InputError(std::string(name) + " must lie in [0, 1], got " + ShortestText(value));
  }
}

}  // namespace tgrsim
