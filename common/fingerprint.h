#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

#include "common/mapped_file.h"

namespace tgrsim {

// 64-bit FNV-1a of some bytes as 16 hex digits: the stamp of a cached stage's settings and the
// checksum of a dataset's files (not a cryptographic hash: it finds accidents, not attacks).
inline std::string Fingerprint(std::string_view bytes) {
  uint64_t hash = 1469598103934665603ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 1099511628211ULL;
  }
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

// The fingerprint of a file's bytes; throws InputError naming a file that cannot be read.
inline std::string FileFingerprint(const std::filesystem::path& path) { return Fingerprint(MappedFile(path).Text()); }

}  // namespace tgrsim
