#include "harness/head_figures.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <gtest/gtest.h>

namespace tgrsim::harness {
namespace {

// n frames at 25 fps in one phase; every person of `ids` in view, fully visible, with a box of its
// own: [100 id, 100 id + 100] x [100, 300] px (0-based edges). The camera sits at the origin looking
// along world +x (optical +z = world +x), so a person straight ahead is on the optical axis.
std::vector<FrameRecord> HeadFiguresFrames(int n, const std::string& phase, int first_frame = 1,
                                           const std::vector<int>& ids = {1, 2, 3}) {
  std::vector<FrameRecord> frames;
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = -Eigen::Vector3d::UnitY();  // optical +x (right) = world -y
  R_WC.col(1) = -Eigen::Vector3d::UnitZ();  // optical +y (down) = world -z
  R_WC.col(2) = Eigen::Vector3d::UnitX();   // optical +z (forward) = world +x
  for (int k = 0; k < n; ++k) {
    FrameRecord r;
    r.frame = first_frame + k;
    r.time_s = (r.frame - 1) / 25.0;
    r.phase = phase;
    r.X_WC.linear() = R_WC;
    for (int id : ids) {
      sim::PersonTruth p;
      p.id = id;
      p.in_view = true;
      p.visibility = 1.0;
      p.in_field = 1.0;
      p.p_W = Eigen::Vector3d(3.0, 0.0, -1.0);  // straight ahead, below the camera
      p.head_W = Eigen::Vector3d(3.0, 0.0, 1.0);
      p.wb_amodal = {100.0 * id, 100.0, 100.0 * id + 100.0, 300.0};
      r.people.push_back(p);
    }
    frames.push_back(r);
  }
  return frames;
}

std::vector<FrameRecord> HeadFiguresJoin(std::vector<FrameRecord> a, const std::vector<FrameRecord>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

sim::PersonTruth& HeadFiguresPerson(std::vector<FrameRecord>& frames, int frame, int id) {
  for (sim::PersonTruth& p : frames.at(static_cast<size_t>(frame - 1)).people) {
    if (p.id == id) return p;
  }
  throw std::logic_error("no person " + std::to_string(id));
}

// A tracker row (1-based MOTChallenge box) exactly on person `id`'s box.
dataset::MotRow HeadFiguresRowOn(int frame, int track_id, int person_id) {
  dataset::MotRow row;
  row.frame_index = frame;
  row.id = track_id;
  row.x = 100.0 * person_id + 1.0;
  row.y = 101.0;
  row.width = 100.0;
  row.height = 200.0;
  return row;
}

TEST(HeadFigures, MatchesTracksToPeopleOneToOneAboveHalfIou) {
  const std::vector<FrameRecord> frames = HeadFiguresFrames(1, "dwell_E1");
  dataset::MotRow off = HeadFiguresRowOn(1, 9, 3);
  off.x += 60.0;  // IoU with person 3: 40 x 200 / (2 * 20000 - 8000) = 0.25
  const std::vector<std::map<int, int>> m =
      MatchTracksToPeople(frames, {HeadFiguresRowOn(1, 7, 1), HeadFiguresRowOn(1, 8, 2), off});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].size(), 2u);
  EXPECT_EQ(m[0].at(7), 1);
  EXPECT_EQ(m[0].at(8), 2);
  EXPECT_EQ(m[0].count(9), 0u);
}

TEST(HeadFigures, GroupInViewCountsStopFramesWithEveryMemberAtHalfVisibility) {
  // 10 greeting frames, 10 transit frames (not counted), 10 dwell frames
  std::vector<FrameRecord> frames =
      HeadFiguresJoin(HeadFiguresJoin(HeadFiguresFrames(10, "greeting"), HeadFiguresFrames(10, "transit_E1", 11)),
                      HeadFiguresFrames(10, "dwell_E1", 21));
  for (int f = 1; f <= 4; ++f) HeadFiguresPerson(frames, f, 2).visibility = 0.49;   // greeting: 4 frames with P2 hidden
  for (int f = 21; f <= 23; ++f) HeadFiguresPerson(frames, f, 3).in_view = false;   // dwell: 3 frames without P3
  for (int f = 11; f <= 20; ++f) HeadFiguresPerson(frames, f, 1).visibility = 0.0;  // transit: ignored
  // hidden, not cut off, counts against GROUP_IN_VIEW only: P2 above is hidden; P1 half cut at the
  // border in 2 dwell frames counts against both (visibility follows the cut)
  for (int f = 29; f <= 30; ++f) {
    HeadFiguresPerson(frames, f, 1).in_field = 0.4;
    HeadFiguresPerson(frames, f, 1).visibility = 0.4;
  }
  const HeadReport r = ComputeHeadReport(frames, {}, {}, 3, 0, 25.0);
  // 20 stop frames, 9 of them miss someone: 11 / 20; members: (4 * 2 + 3 * 2 + 2 * 2 + 11 * 3) / 20;
  // in the field: all but the 3 frames without P3 and the 2 with P1 cut: 15 / 20
  EXPECT_DOUBLE_EQ(r.figures.at("GROUP_IN_VIEW"), 11.0 / 20.0);
  EXPECT_DOUBLE_EQ(r.figures.at("GROUP_MEMBERS_IN_VIEW"), 51.0 / 20.0);
  EXPECT_DOUBLE_EQ(r.figures.at("GROUP_IN_FIELD"), 15.0 / 20.0);
  EXPECT_EQ(r.figures.count("VIP_ID_KEPT"), 0u);  // no VIP
}

TEST(HeadFigures, ReacquireIsTheTimeUntilEveryMemberIsTrackedAtEachExhibitStop) {
  // E1: 20 frames, every member tracked from the 6th frame (0.2 s after the stop began); E2: 10
  // frames, person 3 never tracked (counts the whole stop, 0.4 s). The greeting is not an exhibit.
  std::vector<FrameRecord> frames =
      HeadFiguresJoin(HeadFiguresJoin(HeadFiguresFrames(5, "greeting"), HeadFiguresFrames(20, "dwell_E1", 6)),
                      HeadFiguresFrames(10, "dwell_E2", 26));
  std::vector<dataset::MotRow> tracks;
  for (int f = 6; f <= 25; ++f) {
    tracks.push_back(HeadFiguresRowOn(f, 1, 1));
    tracks.push_back(HeadFiguresRowOn(f, 2, 2));
    if (f >= 11) tracks.push_back(HeadFiguresRowOn(f, 3, 3));
  }
  for (int f = 26; f <= 35; ++f) tracks.push_back(HeadFiguresRowOn(f, 1, 1));
  const HeadReport r = ComputeHeadReport(frames, tracks, {}, 3, 0, 25.0);
  EXPECT_NEAR(r.figures.at("REACQUIRE_S"), 0.5 * (5 / 25.0 + 10 / 25.0), 1e-12);
}

TEST(HeadFigures, VipIdKeptAndTheMomentTheHeadFollowsSomeoneElse) {
  // 40 dwell frames; the head follows tracker id 5 from frame 3 (when the VIP, P2, got it); the
  // tracker gives id 5 to P1 for frames 6-7 (a flicker: 2 frames, less than 0.5 s), then to P3
  // from frame 25 on (16 frames: 0.64 s)
  const std::vector<FrameRecord> frames = HeadFiguresFrames(40, "dwell_E1");
  std::vector<dataset::MotRow> tracks;
  std::vector<HeadLogEntry> log;
  for (int f = 1; f <= 40; ++f) {
    if (f >= 3) tracks.push_back(HeadFiguresRowOn(f, 5, f >= 25 ? 3 : (f == 6 || f == 7) ? 1 : 2));
    log.push_back({f, f >= 3 ? 5 : 0, 0.0, 0.0});
  }
  const HeadReport r = ComputeHeadReport(frames, tracks, log, 3, 2, 25.0);
  EXPECT_EQ(r.vip_track_id, 5);
  EXPECT_EQ(r.vip_track_frame, 3);
  EXPECT_EQ(r.wrong_frame, 25);
  EXPECT_EQ(r.wrong_person, 3);
  // frames 3..40 count (38): 20 on the VIP, 2 + 16 on someone else
  EXPECT_DOUBLE_EQ(r.figures.at("VIP_ID_KEPT"), 20.0 / 38.0);
  EXPECT_DOUBLE_EQ(r.figures.at("VIP_FOLLOWED_OTHER"), 18.0 / 38.0);
  EXPECT_DOUBLE_EQ(r.figures.at("VIP_IN_VIEW"), 1.0);
  EXPECT_EQ(r.followed_person[4], 2);
  EXPECT_EQ(r.followed_person[5], 1);
  EXPECT_EQ(r.followed_person[24], 3);
  EXPECT_EQ(r.followed_track[0], -2);
  EXPECT_EQ(r.followed_track[2], 5);
}

TEST(HeadFigures, ASpellOnSomeoneElseShorterThanHalfASecondIsNoWrongTurn) {
  // 12 frames (0.48 s) on P3, then back on the VIP: the head did not turn away
  const std::vector<FrameRecord> frames = HeadFiguresFrames(30, "dwell_E1");
  std::vector<dataset::MotRow> tracks;
  std::vector<HeadLogEntry> log;
  for (int f = 1; f <= 30; ++f) {
    tracks.push_back(HeadFiguresRowOn(f, 5, f >= 10 && f < 22 ? 3 : 2));
    log.push_back({f, 5, 0.0, 0.0});
  }
  EXPECT_EQ(ComputeHeadReport(frames, tracks, log, 3, 2, 25.0).wrong_frame, 0);
}

TEST(HeadFigures, AVipNeverTrackedKeepsNothing) {
  const std::vector<FrameRecord> frames = HeadFiguresFrames(10, "dwell_E1");
  const HeadReport r = ComputeHeadReport(frames, {}, {}, 3, 1, 25.0);
  EXPECT_EQ(r.vip_track_frame, 0);
  EXPECT_DOUBLE_EQ(r.figures.at("VIP_ID_KEPT"), 0.0);
}

TEST(HeadFigures, VipCentredWithinTwentyDegreesOfTheOpticalAxis) {
  // the VIP's middle (between floor point and head) at 3 m ahead: on the axis; moved sideways by
  // 3 tan(19 deg) it is centred, by 3 tan(21 deg) not
  std::vector<FrameRecord> frames = HeadFiguresFrames(3, "dwell_E1");
  const double deg = std::numbers::pi / 180.0;
  for (int f = 2; f <= 3; ++f) {
    const double y = -3.0 * std::tan((f == 2 ? 19.0 : 21.0) * deg);
    HeadFiguresPerson(frames, f, 1).p_W.y() = y;
    HeadFiguresPerson(frames, f, 1).head_W.y() = y;
  }
  const HeadReport r = ComputeHeadReport(frames, {}, {}, 3, 1, 25.0);
  EXPECT_DOUBLE_EQ(r.figures.at("VIP_CENTRED"), 2.0 / 3.0);
}

}  // namespace
}  // namespace tgrsim::harness
