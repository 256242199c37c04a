#include "common/yaml_fields.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace tgrsim {
namespace {

using ::testing::HasSubstr;
using ::testing::MatchesRegex;

struct Item {
  double size_m{1.0};
};

struct Config {
  int count{1};
  std::vector<Item> items;
  std::vector<int> tags;

  void ValidateOrThrow() const {
    for (const Item& item : items) {
      if (item.size_m <= 0.0) throw FieldError(item.size_m, "size_m must be positive");
    }
    if (count > 9) throw FieldError(count, "count must be at most 9");
  }
};

template <class V>
void VisitConfig(V& v, Config& c) {
  v.Value("count", c.count);
  v.List("items", c.items, [&](Item& item, size_t k) {
    v.Value("size_m", item.size_m);
    return "item " + std::to_string(k + 1);
  });
  v.TextList(
      "tags", c.tags, [](const std::string& text) { return std::stoi(text); }, [](int tag) { return std::to_string(tag); },
      "a number");
}

// Reads text as a Config and returns the error message, or "" when it reads and validates.
std::string ReadError(const std::string& text) {
  try {
    const YAML::Node root = LoadOneYamlDocument(text, "c.yaml");
    Config config;
    YamlReader reader(root, "c.yaml", "a config");
    reader.Require({"count"});
    VisitConfig(reader, config);
    reader.Finish();
    ValidateAtKeyLine(reader, [&] { config.ValidateOrThrow(); });
    return "";
  } catch (const InputError& error) {
    return error.what();
  }
}

TEST(YamlReaderTest, FieldErrorIsLocatedAtTheLineOfItsField) {
  // the second item's size is bad: its line, not the first item's, is named (lists are read in place)
  const std::string text = "count: 2\nitems:\n  - size_m: 1\n  - size_m: -3\n";
  EXPECT_EQ(ReadError(text), "c.yaml:4: size_m must be positive");
  EXPECT_EQ(ReadError("items: []\ncount: 12\n"), "c.yaml:2: count must be at most 9");
}

TEST(YamlReaderTest, RequiredUnknownAndRepeatedKeysAreRefused) {
  EXPECT_EQ(ReadError("items: []\n"), "c.yaml:1: missing key 'count'");
  EXPECT_EQ(ReadError("count: 1\nsize: 3\n"), "c.yaml:2: unknown key 'size'");
  EXPECT_EQ(ReadError("count: 1\ncount: 2\n"), "c.yaml:2: key 'count' is given twice");
  EXPECT_EQ(ReadError("- 1\n"), "c.yaml:1: expected a YAML map (a config)");
}

TEST(YamlReaderTest, TextListParsesEachItemAndLocatesABadOne) {
  EXPECT_EQ(ReadError("count: 1\ntags: ['4', '5']\n"), "");
  EXPECT_THAT(ReadError("count: 1\ntags:\n  - 4\n  - [5]\n"), HasSubstr("c.yaml:4: tags[1] must be a number"));
  EXPECT_THAT(ReadError("count: 1\ntags: 4\n"), HasSubstr("c.yaml:2: tags must be a list, each a number"));
}

// Inputs on which yaml-cpp 0.7 never returns (found by fuzz/fuzz_yaml): refused with their line.
TEST(YamlReaderTest, PropertyBeforeACommaIsRefusedBeforeYamlCppLoops) {
  for (const char* text : {"&a,\n", ",\x04==6", "  &a ,\n", "--- &a,\n", "- &a,\n", "!t,\n", "# c\n\n,", "&a\n,",
                           "a: 1\n---\n,", "k:\n  - &a,\n"}) {
    try {
      LoadOneYamlDocument(text, "c.yaml");
      FAIL() << "accepted: " << text;
    } catch (const InputError& error) {
      EXPECT_THAT(error.what(), MatchesRegex("c\\.yaml:[1-3]: YAML syntax: .* ',' cannot start a node")) << text;
    }
  }
  // the same characters where they are valid YAML still read
  EXPECT_NO_THROW(LoadOneYamlDocument("k: [&a 1, *a]\nj: \"&a,\"\n", "c.yaml"));
}

// Every input the YAML fuzzer found (tests/data/fuzz_regressions/yaml/): each reads or is refused
// with an InputError naming the file; none may hang (the ctest timeout would end it).
TEST(YamlReaderTest, FuzzFindingsReadOrAreRefused) {
  const std::filesystem::path dir = std::filesystem::path(TGRSIM_TEST_DATA_DIR) / "fuzz_regressions" / "yaml";
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++inputs;
    const std::string text = ReadTextFile(entry.path());
    try {
      LoadOneYamlDocument(text, "found.yaml");
    } catch (const InputError& error) {
      EXPECT_THAT(error.what(), ::testing::StartsWith("found.yaml")) << entry.path();
    }
  }
  EXPECT_GE(inputs, 3);
}

TEST(YamlWriterTest, WrittenConfigReadsBackToTheSameValues) {
  Config config;
  config.count = 7;
  config.items = {{0.1}, {2.5}};
  config.tags = {3, -1};
  YamlWriter writer;
  VisitConfig(writer, config);
  const std::string text = writer.Finish();
  Config back;
  YamlReader reader(LoadOneYamlDocument(text, "w.yaml"), "w.yaml");
  VisitConfig(reader, back);
  reader.Finish();
  EXPECT_EQ(back.count, 7);
  ASSERT_EQ(back.items.size(), 2u);
  EXPECT_EQ(back.items[0].size_m, 0.1);
  EXPECT_EQ(back.items[1].size_m, 2.5);
  EXPECT_EQ(back.tags, (std::vector<int>{3, -1}));
}

}  // namespace
}  // namespace tgrsim
