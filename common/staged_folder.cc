#include "common/staged_folder.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <string>

#include "common/input_error.h"

namespace tgrsim {
namespace fs = std::filesystem;

namespace {

std::string UniqueSuffix() {
  static std::atomic<unsigned> counter{0};
  return std::to_string(getpid()) + "-" + std::to_string(counter++);
}

}  // namespace

StagedFolder::StagedFolder(const fs::path& target) : target_(target) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  staging_ = target_.string() + ".tmp-tgrsim-" + UniqueSuffix();
  std::error_code error;
  fs::remove_all(staging_, error);
  fs::create_directories(staging_, error);
  if (error || !fs::is_directory(staging_)) {
    throw InputError(target_.string() + ": cannot create the output folder (" +
                     (error ? error.message() : std::string("not a directory")) + ")");
  }
}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code error;
  fs::remove_all(staging_, error);
}

void StagedFolder::Commit() {
  std::error_code error;
  const fs::path old = target_.string() + ".old-tgrsim-" + UniqueSuffix();
  const bool replacing = fs::exists(target_, error);
  if (replacing) {
    fs::rename(target_, old, error);
    if (error) throw InputError(target_.string() + ": cannot be replaced (" + error.message() + ")");
  }
  fs::rename(staging_, target_, error);
  if (error) {
    std::error_code ignored;
    if (replacing) fs::rename(old, target_, ignored);
    throw InputError(target_.string() + ": cannot be written (" + error.message() + ")");
  }
  committed_ = true;
  if (replacing) fs::remove_all(old, error);
}

void CheckReplaceableFolder(const std::filesystem::path& out, std::initializer_list<const char*> markers, std::string_view kind) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path target = fs::absolute(out).lexically_normal();
  const fs::path cwd = fs::current_path(error).lexically_normal();
  const auto [mismatch, unused] = std::mismatch(target.begin(), target.end(), cwd.begin(), cwd.end());
  if (mismatch == target.end() || (target.filename().empty() && std::next(mismatch) == target.end())) {
    throw InputError(out.string() + ": is the working directory or holds it; pick a new folder");
  }
  if (!fs::exists(target, error)) return;
  if (!fs::is_directory(target, error)) throw InputError(out.string() + ": exists and is not a folder");
  if (fs::is_empty(target, error)) return;
  std::string names;
  bool complete = true;
  for (const char* marker : markers) {
    names += (names.empty() ? "" : " and ") + std::string(marker);
    complete = complete && fs::exists(target / marker, error);
  }
  if (!complete) {
    throw InputError(out.string() + ": exists and is not a " + std::string(kind) + " (no " + names +
                     "); remove it or pick another --out");
  }
}

}  // namespace tgrsim
