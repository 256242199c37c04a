// StagedFolder and the removal of killed writers' leftovers, against the files on disk and
// processes that are known to be gone (a child waited for) or alive (this test).
#include "common/staged_folder.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim {
namespace {

namespace fs = std::filesystem;

class StagedFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("tgrsim_staged_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // This host's name as staging names spell it ("HOST-PID-N" without "-PID-N").
  static std::string Host() {
    std::string suffix = StagingSuffix();
    suffix.erase(suffix.rfind('-'));
    suffix.erase(suffix.rfind('-'));
    return suffix;
  }

  // The pid of a process that has exited and been reaped.
  static pid_t DeadPid() {
    const pid_t pid = fork();
    if (pid == 0) _exit(0);
    int status = 0;
    waitpid(pid, &status, 0);
    return pid;
  }

  static void Touch(const fs::path& path) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << "x";
  }

  fs::path dir_;
};

TEST_F(StagedFolderTest, AppearsOnlyWhenCommitted) {
  const fs::path target = dir_ / "out";
  {
    StagedFolder folder(target);
    Touch(folder.path() / "a.txt");
    EXPECT_FALSE(fs::exists(target));
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_TRUE(fs::is_empty(dir_));  // the uncommitted staging folder is gone
  {
    StagedFolder folder(target);
    Touch(folder.path() / "b.txt");
    folder.Commit();
  }
  EXPECT_TRUE(fs::exists(target / "b.txt"));
}

TEST_F(StagedFolderTest, LeftoversOfDeadWritersOfThisHostAreRemoved) {
  const std::string dead = Host() + "-" + std::to_string(DeadPid()) + "-0";
  const std::string alive = Host() + "-" + std::to_string(getppid()) + "-0";  // the process that runs this test
  Touch(dir_ / ("out.tmp-tgrsim-" + dead) / "frame.jpg");
  Touch(dir_ / ("out.old-tgrsim-" + dead) / "frame.jpg");
  Touch(dir_ / ("out.tmp-tgrsim-" + alive) / "frame.jpg");
  Touch(dir_ / ("out.tmp-tgrsim-another-host-" + std::to_string(DeadPid()) + "-0") / "frame.jpg");
  Touch(dir_ / ("output.tmp-tgrsim-" + dead) / "frame.jpg");  // another target's
  Touch(dir_ / "out.tmp-tgrsim-garbage");
  EXPECT_EQ(RemoveLeftoversOfDeadWriters(dir_ / "out"), 2);
  EXPECT_FALSE(fs::exists(dir_ / ("out.tmp-tgrsim-" + dead)));
  EXPECT_FALSE(fs::exists(dir_ / ("out.old-tgrsim-" + dead)));
  EXPECT_TRUE(fs::exists(dir_ / ("out.tmp-tgrsim-" + alive)));
  EXPECT_TRUE(fs::exists(dir_ / ("output.tmp-tgrsim-" + dead)));
  EXPECT_TRUE(fs::exists(dir_ / "out.tmp-tgrsim-garbage"));
  // the next staged writer of the target cleans them too
  Touch(dir_ / ("out.tmp-tgrsim-" + dead) / "frame.jpg");
  StagedFolder folder(dir_ / "out");
  EXPECT_FALSE(fs::exists(dir_ / ("out.tmp-tgrsim-" + dead)));
}

TEST_F(StagedFolderTest, APathThroughAFileIsRefusedWithItsName) {
  Touch(dir_ / "file");
  try {
    StagedFolder folder(dir_ / "file" / "out");
    FAIL() << "a folder was staged under a file";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("file/out: cannot create the output folder"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace tgrsim
