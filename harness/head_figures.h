#pragma once

// What the robot saw: figures of a run's head (GROUP_IN_VIEW, ..., VIP_ID_KEPT; docs/scenarios.md),
// from the ground truth, the tracker's rows and what the head controller did each frame.

#include <map>
#include <string>
#include <vector>

#include "dataset/mot_file.h"
#include "harness/sequence_files.h"

namespace tgrsim::harness {

// What the head controller did in one frame.
struct HeadLogEntry {
  int frame{0};
  int followed_id{0};  // the tracker id it followed (0: none)
  double target_pan_rad{0.0};
  double target_tilt_rad{0.0};
};

// The head figures and the moment the head first followed someone other than the VIP.
struct HeadReport {
  std::map<std::string, double> figures;
  int vip{0};                        // ground-truth id (0: no VIP)
  int vip_track_id{0};               // the tracker id the head was given for the VIP
  int vip_track_frame{0};            // the frame it was given
  int wrong_frame{0};                // the first frame the head followed someone else for a while (0: never;
                                     // kWrongPersonMinS)
  int wrong_person{0};               // whom it followed then (ground-truth id)
  std::vector<int> followed_person;  // per frame: the ground-truth id the followed track covered (0: none)
  std::vector<int> followed_track;   // per frame: the followed tracker id (-2: none)
};

// Thresholds of the head figures.
inline constexpr double kHeadInViewVisibility = 0.5;  // a person is "in view" at this visibility or more
inline constexpr double kHeadMatchIou = 0.5;          // a track covers a person at this IoU or more (whole body)
inline constexpr double kVipCentredDeg = 20.0;        // VIP_CENTRED: within this of the optical axis
inline constexpr double kWrongPersonMinS = 0.5;       // following someone else this long is a wrong turn

// Whether the robot stands with its group in this frame: the greeting (stop 0) or an exhibit's stop.
bool AtStop(const FrameRecord& frame);

// Which ground-truth person each tracker id of one frame's rows covers (as MatchTracksToPeople).
std::map<int, int> MatchFrame(const FrameRecord& frame, const std::vector<dataset::MotRow>& rows);

// For each frame, which ground-truth person each tracker id covers: a one-to-one assignment of
// largest total IoU among pairs with IoU >= kHeadMatchIou (amodal whole-body boxes of people in
// view). Returns, per frame (index frame - 1), tracker id -> ground-truth id.
std::vector<std::map<int, int>> MatchTracksToPeople(const std::vector<FrameRecord>& frames,
                                                    const std::vector<dataset::MotRow>& tracks);

// Computes the figures over the stop frames (the greeting and the exhibits' stops, phases greeting
// and dwell_*): GROUP_IN_VIEW, GROUP_IN_FIELD, GROUP_MEMBERS_IN_VIEW, REACQUIRE_S (exhibit stops only) and, with a VIP,
// VIP_IN_VIEW, VIP_CENTRED, VIP_ID_KEPT, VIP_FOLLOWED_OTHER.
HeadReport ComputeHeadReport(const std::vector<FrameRecord>& frames, const std::vector<dataset::MotRow>& tracks,
                             const std::vector<HeadLogEntry>& log, int group_size, int vip, double frame_rate_hz);

}  // namespace tgrsim::harness
