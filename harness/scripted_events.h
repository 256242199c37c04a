#pragma once

#include <limits>
#include <string>
#include <vector>

#include "harness/criteria.h"
#include "harness/sequence_files.h"
#include "metrics/id_events.h"
#include "sim/script.h"

namespace tgrsim::harness {

// The thresholds of the realisation rules (docs/scenarios.md, "Events"): what the ground truth
// must show for a scripted event to count as having happened.
struct RealisationRules {
  double hidden_visibility{0.1};      // hidden: visibility below this (or out of the field of view)
  double hide_share{0.8};             // hide_behind: hidden for at least this share of the hold
  double swap_hidden_s{0.5};          // swap behind an obstacle: both hidden at once at least this long
  double place_error_m{0.6};          // swap, walk_to: ends this close to the place it went for
  double cross_overlap{0.3};          // cross in front of another: the boxes' intersection / the other's box
  double cross_overlap_s{0.3};        // ... for at least this long, with the crossing person nearer
  double cross_in_view_share{0.8};    // cross alone: in view for this share of the walk across
  double away_share{0.9};             // leave_view: out of the field of view; leave_group: out of the
                                      // considered ground truth, for this share of the hold
  double border_visibility_min{0.2};  // at_view_border: visibility within [min, max] (half cut)
  double border_visibility_max{0.8};
  double border_share{0.8};        // ... for this share of the hold
  double standing_speed_mps{0.2};  // hold: slower than this
  double standing_share{0.9};      // ... for this share of the hold
  double robot_share{0.9};         // head_sweep / base_turn: reaches this share of the amplitude
};

// One scripted event after the run: whether its premise held, checked on the exact ground truth.
struct EventOutcome {
  std::string name;  // the action's `event`
  sim::ActionKind kind{sim::ActionKind::kWalkTo};
  int line{0};              // the action's line in the scenario file
  std::vector<int> people;  // ground-truth ids it concerns: its actors (robot actions: the group
                            // members in the considered ground truth when it started)
  int start_frame{0};       // the action's first and last frame (1-based; 0: it did not start / end)
  int end_frame{0};
  int hold_first{0};  // its main window (the hide, the absence, the walk across)
  int hold_last{0};
  bool realised{false};
  std::string finding;  // what the ground truth showed ("person 3 was visible for 46% of the hide")
  double premise_slack{std::numeric_limits<double>::quiet_NaN()};  // how much room the premise had (>= 0 when realised)
  std::vector<Eigen::Vector2d> places_W;  // where its actors went (hide spots, far places, the other's place)
};

// Checks every named event of the script against the frames' ground truth (records: what each
// action did, World::script_records()).
std::vector<EventOutcome> CheckEvents(const sim::ScriptConfig& script, const std::vector<sim::ActionRecord>& records,
                                      const std::vector<FrameRecord>& frames, int group_size, double min_visibility,
                                      const RealisationRules& rules = {});

// Judges the event criteria of `criteria` (figure criteria are skipped) on the id timeline, each
// in a window around its event and only when the event was realised; the window after an event is
// grace_s + settle_s long (events section). A criterion whose event was not realised is NOT
// JUDGED, one that found no frame to judge INCONCLUSIVE.
std::vector<Verdict> JudgeEvents(const std::vector<Criterion>& criteria, const std::vector<EventOutcome>& events,
                                 const metrics::IdTimeline& timeline, double frame_rate_hz, double window_s, int group_size);

// The ids a person held just before an event and just after it ("3 -> 3", "- -> 7").
std::string IdsAround(const EventOutcome& event, const metrics::IdTimeline& timeline, int window_frames);

}  // namespace tgrsim::harness
