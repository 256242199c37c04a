#include "common/staged_folder.h"

#include <unistd.h>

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

}  // namespace tgrsim
