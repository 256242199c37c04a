#include "dataset/seqinfo.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::dataset {
namespace {

using ::testing::MatchesRegex;

std::string ParseError(const std::string& text) {
  try {
    ParseSeqInfo(text, "seq/seqinfo.ini");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(ParseSeqInfoTest, ReadsMotChallengeFields) {
  const SeqInfo info = ParseSeqInfo(
      "[Sequence]\nname=MOT17-02\nimDir=img1\nframeRate=30\nseqLength=600\nimWidth=1920\nimHeight=1080\nimExt=.jpg\n", "x");
  EXPECT_EQ(info.name, "MOT17-02");
  EXPECT_EQ(info.seq_length, 600);
  EXPECT_DOUBLE_EQ(info.frame_rate.value(), 30.0);
  EXPECT_EQ(info.image_width_px.value(), 1920);
  EXPECT_EQ(info.image_height_px.value(), 1080);
}

TEST(ParseSeqInfoTest, KeysAreCaseInsensitiveAndOtherSectionsIgnored) {
  const SeqInfo info = ParseSeqInfo("[Other]\nseqLength=3\n[sequence]\nSEQLENGTH = 71\r\n", "x");
  EXPECT_EQ(info.seq_length, 71);
}

TEST(ParseSeqInfoTest, MissingSectionOrLengthIsReported) {
  EXPECT_THAT(ParseError("name=a\n"), MatchesRegex("seq/seqinfo\\.ini: has no \\[Sequence\\] section"));
  EXPECT_THAT(ParseError("[Sequence]\nname=a\n"), MatchesRegex("seq/seqinfo\\.ini: \\[Sequence\\] has no seqLength"));
}

TEST(ParseSeqInfoTest, BadLengthNamesLineAndValue) {
  EXPECT_THAT(ParseError("[Sequence]\nseqLength=abc\n"),
              MatchesRegex("seq/seqinfo\\.ini:2: seqLength must be a positive integer, got 'abc'"));
  EXPECT_THAT(ParseError("[Sequence]\n\nseqLength=0\n"),
              MatchesRegex("seq/seqinfo\\.ini:3: seqLength must be a positive integer, got '0'"));
  // well-formed but absurd: 10^9 frames would be allocated per frame by the evaluation
  EXPECT_THAT(ParseError("[Sequence]\nseqLength=1000000000\n"),
              MatchesRegex("seq/seqinfo\\.ini:2: seqLength 1000000000 is more than the limit of 1000000 frames.*"));
  EXPECT_EQ(ParseSeqInfo("[Sequence]\nseqLength=1000000\n", "s").seq_length, 1000000);
}

TEST(FormatSeqInfoTest, RoundTrips) {
  SeqInfo info;
  info.name = "tour_01";
  info.seq_length = 1234;
  info.frame_rate = 15.0;
  info.image_width_px = 1024;
  info.image_height_px = 1024;
  const SeqInfo parsed = ParseSeqInfo(FormatSeqInfo(info), "x");
  EXPECT_EQ(parsed.name, info.name);
  EXPECT_EQ(parsed.seq_length, info.seq_length);
  EXPECT_EQ(parsed.frame_rate, info.frame_rate);
  EXPECT_EQ(parsed.image_width_px, info.image_width_px);
}

}  // namespace
}  // namespace tgrsim::dataset
