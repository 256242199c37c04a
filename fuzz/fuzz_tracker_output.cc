// An external tracker's output as `tgrsim run` takes it: the MOTChallenge tracker file parsed with
// the sequence's length (dataset/mot_file.h), then scored against a fixed ground truth with every
// metric and the id timeline (harness/run_stages.h ScoreRun). Whatever the rows, the scores must
// be figures the report can hold: shares in [0, 1], counts not negative, nothing NaN but the
// shares that are undefined when nothing happened.
#include <cmath>
#include <string>
#include <vector>

#include "dataset/mot_file.h"
#include "fuzz/fuzz_check.h"
#include "harness/run_stages.h"

namespace {

constexpr int kSeqLength = 200;  // the TUD tracker files of the seed corpus fit

// Three people: one in view throughout, one who leaves for 40 frames and comes back, one who
// crosses the first; boxes in a 512 px image.
std::vector<tgrsim::dataset::MotRow> GroundTruth() {
  std::vector<tgrsim::dataset::MotRow> gt;
  for (int frame = 1; frame <= kSeqLength; ++frame) {
    gt.push_back({frame, 1, 100.0, 200.0, 40.0, 100.0, 1.0, 1, 1, 1.0, 0});
    if (frame < 30 || frame > 70) gt.push_back({frame, 2, 300.0, 180.0, 45.0, 110.0, 1.0, 1, 1, 0.8, 0});
    gt.push_back({frame, 3, 60.0 + 1.5 * frame, 205.0, 38.0, 95.0, 1.0, 1, 1, 0.6, 0});
  }
  return gt;
}

void CheckShare(const std::map<std::string, double>& figures, const char* name) {
  const auto it = figures.find(name);
  if (it == figures.end()) __builtin_trap();
  if (!std::isnan(it->second) && !(it->second >= -1e-9 && it->second <= 1.0 + 1e-9)) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::vector<tgrsim::dataset::MotRow> gt = GroundTruth();
  tgrsim::fuzz::ExpectParsedOrInputError([&] {
    const std::vector<tgrsim::dataset::MotRow> tracks = tgrsim::dataset::ParseMotText(
        tgrsim::fuzz::AsText(data, size), tgrsim::fuzz::kLabel, tgrsim::dataset::MotFileKind::kTracker, kSeqLength);
    const tgrsim::harness::RunScores scores =
        tgrsim::harness::ScoreRun(gt, tracks, kSeqLength, {}, std::string(tgrsim::fuzz::kLabel));
    for (const char* share : {"HOTA", "DetA", "AssA", "LocA", "IDF1", "IDP", "IDR", "MOTP", "TGR_HOTA", "REAPPEAR_SAME_ID"}) {
      CheckShare(scores.figures, share);
    }
    if (!(scores.figures.at("MOTA") <= 1.0 + 1e-9)) __builtin_trap();
    for (const char* count : {"IDSW", "Frag", "MT", "ML", "REAPPEARANCES", "LOST_TRACKS", "EVENT_IDSW"}) {
      if (!(scores.figures.at(count) >= 0.0)) __builtin_trap();
    }
    if (scores.timeline.assigned.size() != 3) __builtin_trap();
  });
  return 0;
}
