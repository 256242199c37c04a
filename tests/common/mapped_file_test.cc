#include "common/mapped_file.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim {
namespace {

using ::testing::HasSubstr;

std::filesystem::path MappedTempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("tgrsim_mapped_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(MappedFileTest, HoldsTheBytesReadTextFileReads) {
  const auto dir = MappedTempDir("bytes");
  std::string bytes = "1,2\r\n3";
  bytes += '\0';
  bytes += "\xff tail";
  { std::ofstream(dir / "a.txt", std::ios::binary) << bytes; }
  const MappedFile file(dir / "a.txt");
  EXPECT_EQ(file.Text(), bytes);
  EXPECT_EQ(file.Text(), ReadTextFile(dir / "a.txt"));
}

TEST(MappedFileTest, EmptyFileIsEmptyText) {
  const auto dir = MappedTempDir("empty");
  { std::ofstream(dir / "empty.txt"); }
  EXPECT_TRUE(MappedFile(dir / "empty.txt").Text().empty());
}

TEST(MappedFileTest, FileWithoutSizeIsReadWhole) {
  // procfs reports size 0 but has content: it must be read, not mapped as empty
  const MappedFile file("/proc/self/status");
  EXPECT_THAT(std::string(file.Text()), HasSubstr("Name:"));
}

TEST(MappedFileTest, MovedFileKeepsItsBytes) {
  const auto dir = MappedTempDir("move");
  { std::ofstream(dir / "a.txt", std::ios::binary) << "abc"; }
  MappedFile first(dir / "a.txt");
  MappedFile second(std::move(first));
  EXPECT_EQ(second.Text(), "abc");
  MappedFile third("/proc/self/status");
  third = std::move(second);
  EXPECT_EQ(third.Text(), "abc");
}

TEST(MappedFileTest, MissingFileAndFolderNameThePath) {
  const auto dir = MappedTempDir("missing");
  try {
    const MappedFile file(dir / "nope.txt");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("nope.txt: no such file"));
  }
  try {
    const MappedFile file(dir);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("is a directory"));
  }
}

}  // namespace
}  // namespace tgrsim
