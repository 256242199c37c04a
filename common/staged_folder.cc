#include "common/staged_folder.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <string>

#include "common/input_error.h"

namespace tgrsim {
namespace fs = std::filesystem;

namespace {

std::string HostName() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0 || name[0] == '\0') return "host";
  std::string host(name);
  std::replace(host.begin(), host.end(), '/', '_');
  return host;
}

const std::string& ThisHost() {
  static const std::string host = HostName();
  return host;
}

// Whether the writer named by a leftover's suffix "HOST-PID-N" ran on this host and is gone.
bool WriterIsGone(std::string_view suffix) {
  const size_t last = suffix.rfind('-');
  if (last == std::string_view::npos || last == 0) return false;
  const size_t before = suffix.rfind('-', last - 1);
  if (before == std::string_view::npos) return false;
  if (suffix.substr(0, before) != ThisHost()) return false;
  const std::string_view pid_text = suffix.substr(before + 1, last - before - 1);
  long pid = 0;
  const auto [end, error] = std::from_chars(pid_text.data(), pid_text.data() + pid_text.size(), pid);
  if (error != std::errc() || end != pid_text.data() + pid_text.size() || pid <= 0) return false;
  if (pid == getpid()) return false;
  return kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

std::string StagingSuffix() {
  static std::atomic<unsigned> counter{0};
  return ThisHost() + "-" + std::to_string(getpid()) + "-" + std::to_string(counter++);
}

int RemoveLeftovers(const fs::path& target, LeftoverOwners owners) {
  std::error_code error;
  fs::path clean = target;
  if (clean.filename().empty()) clean = clean.parent_path();
  const fs::path parent = clean.parent_path().empty() ? fs::path(".") : clean.parent_path();
  if (!fs::is_directory(parent, error)) return 0;
  const std::string name = clean.filename().string();
  int removed = 0;
  for (const auto& entry : fs::directory_iterator(parent, error)) {
    const std::string leftover = entry.path().filename().string();
    for (const char* mark : {".tmp-tgrsim-", ".old-tgrsim-"}) {
      const std::string prefix = name + mark;
      if (leftover.size() <= prefix.size() || leftover.compare(0, prefix.size(), prefix) != 0) continue;
      if (owners == LeftoverOwners::kDeadWritersOfThisHost && !WriterIsGone(std::string_view(leftover).substr(prefix.size()))) {
        continue;
      }
      std::error_code ignored;
      if (fs::remove_all(entry.path(), ignored) > 0 && !ignored) ++removed;
    }
  }
  return removed;
}

StagedFolder::StagedFolder(const fs::path& target) : target_(target) {
  if (target_.filename().empty()) target_ = target_.parent_path();
  RemoveLeftoversOfDeadWriters(target_);
  staging_ = target_.string() + ".tmp-tgrsim-" + StagingSuffix();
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
  const fs::path old = target_.string() + ".old-tgrsim-" + StagingSuffix();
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
