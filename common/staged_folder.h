#pragma once

#include <filesystem>
#include <initializer_list>
#include <string_view>

namespace tgrsim {

// A folder that appears complete or not at all: everything is written into a staging folder beside
// the target (TARGET.tmp-tgrsim-HOST-PID-N, a name of this process), and Commit() moves it into
// place, replacing an earlier folder of that name only once the new one is complete. Without
// Commit() the staging folder is removed on destruction (an error leaves nothing half-written); what
// a killed writer left (its process gone) is removed by the next StagedFolder of the same target.
class StagedFolder {
 public:
  // Creates the staging folder (and the target's parent); throws InputError naming the target when
  // it cannot.
  explicit StagedFolder(const std::filesystem::path& target);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  // Returns the staging folder to write into.
  const std::filesystem::path& path() const { return staging_; }
  // Returns the target folder.
  const std::filesystem::path& target() const { return target_; }

  // Moves the staging folder into place; throws InputError when it cannot (the earlier folder,
  // if any, is then left as it was).
  void Commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_{false};
};

// "HOST-PID-N": a name of this process and call for staging folders and temporary files; N counts up.
std::string StagingSuffix();

// Whose leftovers RemoveLeftovers takes: those of writers on this host whose process is gone (a
// writer of another host on a shared filesystem, or one still running, is left alone), or every
// writer's (for a caller that owns the target alone, such as a dataset shard its sequences).
enum class LeftoverOwners { kDeadWritersOfThisHost, kAnyWriter };

// Removes the staging folders, temporaries and set-aside folders (TARGET.tmp-tgrsim-*,
// TARGET.old-tgrsim-*) beside `target` of the given owners; returns how many it removed.
int RemoveLeftovers(const std::filesystem::path& target, LeftoverOwners owners);

// RemoveLeftovers(target, kDeadWritersOfThisHost): what StagedFolder does before it stages.
inline int RemoveLeftoversOfDeadWriters(const std::filesystem::path& target) {
  return RemoveLeftovers(target, LeftoverOwners::kDeadWritersOfThisHost);
}

// Refuses a folder that a staged write would replace unless it is missing, empty, or an earlier
// output of the same kind (it holds every one of `markers`); refuses the working directory and
// its parents. `kind` names the output in the message ("tgrsim sequence", "tgrsim run report").
// Throws InputError naming the folder.
void CheckReplaceableFolder(const std::filesystem::path& out, std::initializer_list<const char*> markers, std::string_view kind);

}  // namespace tgrsim
