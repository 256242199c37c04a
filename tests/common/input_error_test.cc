#include "common/input_error.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tgrsim {
namespace {

using ::testing::MatchesRegex;

std::filesystem::path TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("tgrsim_common_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(LocatedMessageTest, JoinsFileLineAndMessage) {
  EXPECT_EQ(LocatedMessage("gt/gt.txt", 231, "width -3.5 is negative"), "gt/gt.txt:231: width -3.5 is negative");
}

TEST(ReadTextFileTest, ReadsBytesExactly) {
  const auto dir = TempDir("read");
  { std::ofstream(dir / "a.txt", std::ios::binary) << "1,2\r\n3"; }
  EXPECT_EQ(ReadTextFile(dir / "a.txt"), "1,2\r\n3");
}

TEST(ReadTextFileTest, MissingFileNamesThePath) {
  const auto dir = TempDir("missing");
  try {
    ReadTextFile(dir / "nope.txt");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), MatchesRegex(".*nope\\.txt: no such file"));
  }
}

TEST(ReadTextFileTest, DirectoryIsRejected) {
  const auto dir = TempDir("dir");
  EXPECT_THROW(ReadTextFile(dir), InputError);
}

TEST(WriteFileAtomicallyTest, WritesAndLeavesNoTemporary) {
  const auto dir = TempDir("write");
  WriteFileAtomically(dir / "out.json", "{}\n");
  EXPECT_EQ(ReadTextFile(dir / "out.json"), "{}\n");
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++count;
  }
  EXPECT_EQ(count, 1);
}

TEST(WriteFileAtomicallyTest, MissingFolderThrowsAndWritesNothing) {
  const auto dir = TempDir("write_missing");
  EXPECT_THROW(WriteFileAtomically(dir / "no" / "out.json", "x"), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
}

}  // namespace
}  // namespace tgrsim
