#include "dataset/npy_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::dataset {
namespace {

using ::testing::HasSubstr;

// The fixtures were written by NumPy (tests/data/npy/make_npy_fixtures.py): element (r, c) is
// r * 100 + c + 0.25.
std::filesystem::path Fixture(const char* name) { return std::filesystem::path(TGRSIM_TEST_DATA_DIR) / "npy" / name; }

void ExpectGrid(const NpyMatrix& m, int64_t rows, int64_t cols, double offset = 0.25) {
  ASSERT_EQ(m.rows, rows);
  ASSERT_EQ(m.cols, cols);
  for (int64_t r = 0; r < rows; ++r) {
    for (int64_t c = 0; c < cols; ++c) EXPECT_EQ(m.At(r, c), r * 100 + c + offset) << r << "," << c;
  }
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(NpyFileTest, ReadsWhatNumpyWrites) {
  ExpectGrid(ReadNpyFile(Fixture("grid_f8_c.npy")), 3, 5);
  ExpectGrid(ReadNpyFile(Fixture("grid_f4_fortran.npy")), 3, 5);  // float32, column-major on disk
  ExpectGrid(ReadNpyFile(Fixture("grid_i8.npy")), 2, 3, 0.0);
  ExpectGrid(ReadNpyFile(Fixture("grid_f8_v2.npy")), 2, 4);  // format version 2.0 (4-byte header length)
  const NpyMatrix empty = ReadNpyFile(Fixture("empty_1d.npy"));
  EXPECT_EQ(empty.rows, 0);
  EXPECT_TRUE(empty.values.empty());
}

TEST(NpyFileTest, WritesTheBytesNumpyWrites) {
  NpyMatrix m;
  m.rows = 3;
  m.cols = 5;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 5; ++c) m.values.push_back(r * 100 + c + 0.25);
  }
  EXPECT_EQ(FormatNpy(m), ReadTextFile(Fixture("grid_f8_c.npy")));
  ExpectGrid(ParseNpy(FormatNpy(m), "round trip"), 3, 5);
}

TEST(NpyFileTest, RejectsWhatItCannotRead) {
  EXPECT_THAT(MessageOf([] { ReadNpyFile(Fixture("grid_u1.npy")); }), HasSubstr("dtype '|u1'"));
  EXPECT_THAT(MessageOf([] { ReadNpyFile(Fixture("grid_f8_3d.npy")); }), HasSubstr("3 dimensions"));
  EXPECT_THAT(MessageOf([] { ParseNpy("frame,id\n1,2\n", "det.npy"); }), HasSubstr("det.npy: not a readable .npy file"));
  std::string cut = ReadTextFile(Fixture("grid_f8_c.npy"));
  cut.resize(cut.size() - 8);
  EXPECT_THAT(MessageOf([&] { ParseNpy(cut, "cut.npy"); }), HasSubstr("needs 120 data bytes, the file has 112"));
  std::string big_shape = ReadTextFile(Fixture("grid_f8_c.npy"));
  big_shape.replace(big_shape.find("(3, 5)"), 6, "(9999999999, 5)");  // 9 bytes longer: the data start moves
  EXPECT_THAT(MessageOf([&] { ParseNpy(big_shape, "big.npy"); }), HasSubstr("needs more data than the file's 129 bytes"));
  // a feature file claiming 10^12 rows, or a shape whose product overflows 64 bits: refused, not allocated
  for (const char* shape : {"(999999999999, 5)", "(999999999999, 999999999999)"}) {
    std::string huge = ReadTextFile(Fixture("grid_f8_c.npy"));
    huge.replace(huge.find("(3, 5)"), 6, shape);
    EXPECT_THAT(MessageOf([&] { ParseNpy(huge, "huge.npy"); }), HasSubstr("needs more data than the file's")) << shape;
  }
  std::string claim = ReadTextFile(Fixture("grid_f8_c.npy"));
  claim.replace(claim.find("(3, 5)"), 6, "(1000000000000, 5)");
  EXPECT_THAT(MessageOf([&] { ParseNpy(claim, "claim.npy"); }), HasSubstr("more than the 12 digits a size may have"));
  std::string bad_shape = ReadTextFile(Fixture("grid_f8_c.npy"));
  bad_shape.replace(bad_shape.find("(3, 5)"), 6, "(3, x)");
  EXPECT_THAT(MessageOf([&] { ParseNpy(bad_shape, "x.npy"); }), HasSubstr("shape entry 'x'"));
}

}  // namespace
}  // namespace tgrsim::dataset
