#pragma once

#include <filesystem>
#include <initializer_list>
#include <string_view>

namespace tgrsim {

// A folder that appears complete or not at all: everything is written into a staging folder beside
// the target (a name of this process), and Commit() moves it into place, replacing an earlier
// folder of that name only once the new one is complete. Without Commit() the staging folder is
// removed on destruction (an error or an interrupted run leaves nothing half-written).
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

// Refuses a folder that a staged write would replace unless it is missing, empty, or an earlier
// output of the same kind (it holds every one of `markers`); refuses the working directory and
// its parents. `kind` names the output in the message ("tgrsim sequence", "tgrsim run report").
// Throws InputError naming the folder.
void CheckReplaceableFolder(const std::filesystem::path& out, std::initializer_list<const char*> markers, std::string_view kind);

}  // namespace tgrsim
