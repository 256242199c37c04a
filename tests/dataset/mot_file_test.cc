#include "dataset/mot_file.h"

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::dataset {
namespace {

using ::testing::MatchesRegex;

// Returns the message of the InputError that parsing throws, or "" when it does not throw.
std::string ParseError(const std::string& text, MotFileKind kind, int seq_length = 10) {
  try {
    ParseMotText(text, "seq/gt.txt", kind, seq_length);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(ParseMotTextTest, ReadsGroundTruthColumns) {
  const auto rows = ParseMotText("1,3,10.5,20,30,40,1,1,0.75\n2,3,11,21,31,41,0,7,0.5\n", "gt.txt", MotFileKind::kGroundTruth, 5);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].frame_index, 1);
  EXPECT_EQ(rows[0].id, 3);
  EXPECT_DOUBLE_EQ(rows[0].x, 10.5);
  EXPECT_DOUBLE_EQ(rows[0].height, 40.0);
  EXPECT_EQ(rows[0].zero_marked, 1);
  EXPECT_EQ(rows[0].class_id, 1);
  EXPECT_DOUBLE_EQ(rows[0].visibility, 0.75);
  EXPECT_EQ(rows[1].zero_marked, 0);
  EXPECT_EQ(rows[1].class_id, 7);
  EXPECT_EQ(rows[1].line, 2);
}

TEST(ParseMotTextTest, ReadsTrackerRowsWithAndWithoutOptionalColumns) {
  const auto rows = ParseMotText("1,5,1,2,3,4\n1,6,1,2,3,4,0.9,-1,-1,-1\n", "t.txt", MotFileKind::kTracker, 1);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].confidence, 1.0);
  EXPECT_EQ(rows[0].class_id, 1);
  EXPECT_DOUBLE_EQ(rows[1].confidence, 0.9);
  EXPECT_EQ(rows[1].class_id, -1);
}

TEST(ParseMotTextTest, AcceptsSpacesCrlfBlankLinesAndTrailingComma) {
  const auto rows = ParseMotText("1 2 3 4 5 6\r\n\n  \n2, 2, 3.0 ,4,5,6,\r\n", "t.txt", MotFileKind::kTracker, 2);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].line, 4);
  EXPECT_DOUBLE_EQ(rows[1].x, 3.0);
}

TEST(ParseMotTextTest, EmptyTextGivesNoRows) { EXPECT_TRUE(ParseMotText("", "t.txt", MotFileKind::kTracker, 1).empty()); }

TEST(ParseMotTextTest, NonNumericFieldNamesLineColumnAndValue) {
  EXPECT_THAT(ParseError("1,1,1,1,1,1\n2,1,abc,1,1,1\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:2: column 3 \\(x\\) value 'abc' is not a number"));
}

TEST(ParseMotTextTest, MissingFieldIsReported) {
  EXPECT_THAT(ParseError("1,1,,1,1,1\n", MotFileKind::kTracker), MatchesRegex("seq/gt\\.txt:1: column 3 \\(x\\) is missing.*"));
}

TEST(ParseMotTextTest, TooFewColumnsForTracker) {
  EXPECT_THAT(ParseError("1,1,1,1,1\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: has 5 columns, expected at least 6 for a tracker"));
}

TEST(ParseMotTextTest, DetectionsMayRepeatTheirIdButNeedAConfidence) {
  const std::vector<MotRow> rows =
      ParseMotText("1,-1,10,20,30,40,0.9,-1,-1,-1\n1,-1,50,20,30,40,0.4,-1,-1,-1\n", "det.txt", MotFileKind::kDetection, 5);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[1].confidence, 0.4);
  EXPECT_THAT(ParseError("1,-1,1,1,1,1\n", MotFileKind::kDetection),
              MatchesRegex("seq/gt\\.txt:1: has 6 columns, expected at least 7 for detections"));
  EXPECT_THAT(ParseError("1,-1,1,1,1,1,1\n1,-1,1,1,1,1,1\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:2: id -1 appears twice in frame 1.*"));
}

TEST(ParseMotTextTest, TooFewColumnsForGroundTruth) {
  EXPECT_THAT(ParseError("1,1,1,1,1,1,1\n", MotFileKind::kGroundTruth),
              MatchesRegex("seq/gt\\.txt:1: has 7 columns, expected at least 8 for ground truth"));
}

TEST(ParseMotTextTest, NanAndInfinityAreRejected) {
  EXPECT_THAT(ParseError("1,1,nan,1,1,1\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: column 3 \\(x\\) value 'nan' is not finite"));
  EXPECT_THAT(ParseError("1,1,1,1,inf,1\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: column 5 \\(width\\) value 'inf' is not finite"));
  EXPECT_THAT(ParseError("1,1,1,1,1,1,-inf\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: column 7 \\(confidence\\) value '-inf' is not finite"));
}

TEST(ParseMotTextTest, NegativeSizeIsRejected) {
  EXPECT_THAT(ParseError("1,1,1,1,-3.5,1\n", MotFileKind::kTracker), MatchesRegex("seq/gt\\.txt:1: width -3.5 is negative"));
  EXPECT_THAT(ParseError("1,1,1,1,1,-2,1,1\n", MotFileKind::kGroundTruth), MatchesRegex("seq/gt\\.txt:1: height -2 is negative"));
}

TEST(ParseMotTextTest, FrameOutsideSequenceIsRejected) {
  EXPECT_THAT(ParseError("0,1,1,1,1,1\n", MotFileKind::kTracker, 10),
              MatchesRegex("seq/gt\\.txt:1: frame 0 is outside 1\\.\\.10 \\(seqLength\\)"));
  EXPECT_THAT(ParseError("1,1,1,1,1,1\n11,1,1,1,1,1\n", MotFileKind::kTracker, 10),
              MatchesRegex("seq/gt\\.txt:2: frame 11 is outside 1\\.\\.10 \\(seqLength\\)"));
}

TEST(ParseMotTextTest, NonIntegralFrameOrIdIsRejected) {
  EXPECT_THAT(ParseError("1.5,1,1,1,1,1\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: column 1 \\(frame\\) value '1.5' is not an integer"));
  EXPECT_THAT(ParseError("1,2.25,1,1,1,1\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: column 2 \\(id\\) value '2.25' is not an integer"));
}

TEST(ParseMotTextTest, IdTwiceInOneFrameNamesBothLines) {
  EXPECT_THAT(ParseError("1,4,1,1,1,1\n2,4,1,1,1,1\n1,4,5,5,1,1\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:3: id 4 appears twice in frame 1 \\(also on line 1\\)"));
}

TEST(ParseMotTextTest, GroundTruthDuplicateAmongIgnoredRowsIsRejectedToo) {
  // TrackEval checks unique ids on the raw rows, before dropping those whose consider flag is 0
  EXPECT_THAT(ParseError("1,4,1,1,1,1,1,1\n1,4,1,1,1,1,0,1\n", MotFileKind::kGroundTruth),
              MatchesRegex("seq/gt\\.txt:2: id 4 appears twice in frame 1 \\(also on line 1\\)"));
}

TEST(ParseMotTextTest, DuplicateInAnUnsortedFileNamesTheFirstRepeat) {
  EXPECT_THAT(ParseError("3,1,1,1,1,1\n1,2,1,1,1,1\n3,7,1,1,1,1\n1,2,5,5,1,1\n3,1,2,2,1,1\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:4: id 2 appears twice in frame 1 \\(also on line 2\\)"));
}

TEST(ParseMotTextTest, OverflowingBoxIsRejected) {
  EXPECT_THAT(ParseError("1,1,1e308,10,1e308,20\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: box 1e308,10,1e308,20 is too large.*"));
  EXPECT_THAT(ParseError("1,1,0,0,1e200,1e200\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: box 0,0,1e200,1e200 is too large.*"));
}

TEST(ParseMotTextTest, EveryColumnIsCheckedAndRowsAreBounded) {
  std::string row = "1,1,1,1,1,1";
  for (int k = 0; k < 11; ++k) row += ",0";
  EXPECT_EQ(ParseError(row + "\n", MotFileKind::kTracker), "");
  EXPECT_THAT(ParseError(row + ",x\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: column 18 value 'x' is not a number"));
  std::string wide = "1,1,1,1,1,1";
  for (int k = 0; k < 70; ++k) wide += ",0";
  EXPECT_THAT(ParseError(wide + "\n", MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: has 76 columns; MOTChallenge rows have at most 64"));
}

TEST(ParseMotTextTest, UnprintableBytesAreEscapedInMessages) {
  const std::string text("1,1,1\0x,1,1,1\n", 14);
  EXPECT_THAT(ParseError(text, MotFileKind::kTracker),
              MatchesRegex("seq/gt\\.txt:1: column 3 \\(x\\) value '1\\\\x00x' is not a number"));
}

TEST(ParseMotTextTest, OnlyNewlinesGiveNoRows) { EXPECT_EQ(ParseError(std::string(100000, '\n'), MotFileKind::kTracker), ""); }

TEST(FormatMotTextTest, RoundTripsThroughTheParser) {
  std::vector<MotRow> rows(2);
  rows[0] = MotRow{3, 7, 0.1, 2.5, 30.25, 60.0, 0.875, 1, -1, -1.0, 0};
  rows[1] = MotRow{4, 8, 1e-3, 1e5, 1.0 / 3.0, 2.0, 0.5, 1, -1, -1.0, 0};
  const auto parsed = ParseMotText(FormatMotText(rows, MotFileKind::kTracker), "t", MotFileKind::kTracker, 4);
  ASSERT_EQ(parsed.size(), 2u);
  for (size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(parsed[k].frame_index, rows[k].frame_index);
    EXPECT_EQ(parsed[k].id, rows[k].id);
    EXPECT_EQ(parsed[k].x, rows[k].x);  // exact: shortest round-trip text
    EXPECT_EQ(parsed[k].width, rows[k].width);
    EXPECT_EQ(parsed[k].confidence, rows[k].confidence);
  }
}

}  // namespace
}  // namespace tgrsim::dataset

namespace tgrsim::dataset {
namespace {

TEST(ParseMotTextTest, NumbersReadExactlyAsStrtod) {
  // the parser's fast decimal path must give the same double as a correctly rounded reader
  const char* samples[] = {"113.84",
                           "0.1",
                           "-0.3",
                           "274.5",
                           "57.307",
                           "130.05",
                           "1e3",
                           "2.5E-1",
                           "0.000001",
                           "123456789012345",
                           "1234567890123456789",
                           "0.30000000000000004",
                           "+7.25",
                           "1.",
                           ".5",
                           "-0",
                           "99999.99999",
                           "3.141592653589793",
                           "00012.5000"};
  for (const char* sample : samples) {
    const std::string line = std::string("1,1,") + sample + ",0,1,1\n";
    const auto rows = ParseMotText(line, "t", MotFileKind::kTracker, 1);
    ASSERT_EQ(rows.size(), 1u) << sample;
    EXPECT_EQ(rows[0].x, std::strtod(sample, nullptr)) << sample;
  }
}

TEST(ParseMotTextTest, RandomDecimalsReadExactlyAsStrtod) {
  // seeded random fields of 1-18 digits, with and without sign and point, leading zeros included
  std::mt19937 generator(20261217);
  std::uniform_int_distribution<int> num_digits(1, 18);
  std::uniform_int_distribution<int> digit(0, 9);
  std::uniform_int_distribution<int> coin(0, 3);
  std::string text;
  std::vector<std::string> samples;
  for (int k = 0; k < 20000; ++k) {
    std::string sample = coin(generator) == 0 ? "-" : "";
    const int n = num_digits(generator);
    std::uniform_int_distribution<int> point_at(0, n);
    const int point = coin(generator) == 0 ? -1 : point_at(generator);
    for (int d = 0; d < n; ++d) {
      if (d == point) sample += '.';
      sample += static_cast<char>('0' + digit(generator));
    }
    if (point == n) sample += '.';
    samples.push_back(sample);
    text += "1," + std::to_string(k + 1) + "," + sample + ",0,1,1\n";
  }
  const auto rows = ParseMotText(text, "t", MotFileKind::kTracker, 1);
  ASSERT_EQ(rows.size(), samples.size());
  for (size_t k = 0; k < samples.size(); ++k) {
    ASSERT_EQ(rows[k].x, std::strtod(samples[k].c_str(), nullptr)) << samples[k];
  }
}

}  // namespace
}  // namespace tgrsim::dataset
