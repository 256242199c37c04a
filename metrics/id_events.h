#pragma once

#include <string>
#include <vector>

#include "metrics/eval_sequence.h"

namespace tgrsim::metrics {

// What happened to the identities of a sequence, frame by frame: which tracker id each
// ground-truth person got, and the events a tour-guide robot's tracker is judged by (id switches,
// tracks lost while the person is in view, re-appearances and whether the old id came back).
// Matching per frame as CLEAR's: IoU >= 0.5, pairs of the previous frame kept first, then the
// highest total IoU (SciPy-exact assignment).
struct IdEventConfig {
  double iou_threshold{0.5};
  int min_absence_frames{25};  // a re-appearance follows at least this many frames out of the ground truth (1 s at 25 fps)
  int grace_frames{50};        // the first tracker id within this many frames after a re-appearance is the one judged
  int settle_frames{25};       // the id a re-appearance holds this many frames after it (1 s) is judged too
  int entry_exit_frames{25};   // id switches this close after an entry or before an exit are border transients
};

enum class IdEventKind { kIdSwitch, kLost, kReappearance };

struct IdEvent {
  IdEventKind kind{IdEventKind::kIdSwitch};
  int frame{0};  // 1-based
  int gt_id{0};  // as in the gt file
  int previous_tracker_id{
      -1};                // switch: the id before; lost: the id lost; re-appearance: the last id before the absence (-1: none)
  int tracker_id{-1};     // switch: the new id; re-appearance: the first id within the grace frames (-1: none)
  bool recovered{false};  // re-appearance: tracker_id == previous_tracker_id
  int absent_frames{0};   // re-appearance: frames out of the ground truth before it
  int settled_tracker_id{-1};     // re-appearance: the last id matched up to settle_frames after it (-1: none)
  bool settled_recovered{false};  // re-appearance: settled_tracker_id == previous_tracker_id
  bool near_entry_exit{false};    // switch: within entry_exit_frames after the person entered the ground
                                  // truth or before it left it (a transient at the border of the view)
};

// Per gt person and frame: -2 not in the (considered) ground truth, -1 in it but unmatched, else
// the matched tracker id (as in the tracker file). An entry is a frame in the ground truth after one
// out of it (not the first frame of the sequence), an exit a frame in it before one out of it (not
// the last).
struct IdTimeline {
  std::vector<int> gt_ids;                 // as in the gt file, ascending
  std::vector<std::vector<int>> assigned;  // [person][frame - 1]
  std::vector<IdEvent> events;             // in frame order, then gt id
  int reappearances{0};                    // re-appearances of people who had a tracker id before
  int reappearances_recovered{0};
  int reappearances_settled_recovered{0};  // held their earlier id settle_frames after the re-appearance
  int id_switches{0};
  int id_switches_near_entry_exit{0};
  int lost{0};

  // Share of re-appearances that got their earlier id back; NaN when there was none.
  double ReappearSameIdShare() const;
  // Share of re-appearances that hold their earlier id settle_frames after it; NaN when there was none.
  double ReappearSettledSameIdShare() const;
};

IdTimeline ComputeIdTimeline(const EvalSequence& sequence, const IdEventConfig& config = {});

// "id_switch", "lost", "reappearance".
std::string IdEventName(IdEventKind kind);

}  // namespace tgrsim::metrics
