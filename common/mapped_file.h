#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace tgrsim {

// A whole file's bytes, read-only, for parsers that take a string_view. A regular file is mapped
// (populated at once, so reading it costs no page fault per 4 KiB as a copy into a fresh buffer
// does); anything else (a pipe, /dev/stdin) is read into memory. One owner: movable, not copyable.
class MappedFile {
 public:
  // Throws InputError naming the path when it is missing, a directory or cannot be read (the same
  // messages as ReadTextFile).
  explicit MappedFile(const std::filesystem::path& path);
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  MappedFile(MappedFile&& other) noexcept;
  MappedFile& operator=(MappedFile&& other) noexcept;
  ~MappedFile();

  std::string_view Text() const { return mapped_ != nullptr ? std::string_view(mapped_, size_) : std::string_view(copy_); }

 private:
  void Release() noexcept;

  char* mapped_{nullptr};  // the mapping, or null when the bytes are in copy_
  size_t size_{0};         // mapped bytes
  std::string copy_;       // the bytes of a file that cannot be mapped
};

}  // namespace tgrsim
