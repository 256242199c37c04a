#pragma once

#include <span>

#include "metrics/eval_sequence.h"

namespace tgrsim::metrics {

// CLEAR MOT fields as TrackEval's clear.py computes them (threshold IoU 0.5).
struct ClearResult {
  int clr_tp{0};             // CLR_TP
  int clr_fn{0};             // CLR_FN
  int clr_fp{0};             // CLR_FP
  int idsw{0};               // IDSW
  int mt{0};                 // MT: tracked for more than 80% of its boxes
  int pt{0};                 // PT: at least 20%, not MT
  int ml{0};                 // ML: the rest
  int frag{0};               // Frag
  int clr_frames{0};         // CLR_Frames
  double motp_sum{0.0};      // MOTP_sum: IoU summed over TPs
  double mota{0.0};          // MOTA
  double motp{0.0};          // MOTP
  double moda{0.0};          // MODA
  double clr_re{0.0};        // CLR_Re
  double clr_pr{0.0};        // CLR_Pr
  double mtr{0.0};           // MTR
  double ptr{0.0};           // PTR
  double mlr{0.0};           // MLR
  double smota{0.0};         // sMOTA
  double clr_f1{0.0};        // CLR_F1
  double fp_per_frame{0.0};  // FP_per_frame
  double motal{0.0};         // MOTAL
};

// CLEAR of one sequence. Keeps TrackEval's quirks: a frame with no gt or no tracker boxes does not
// reset the previous frame's matches (so it neither fragments nor breaks the continuity bonus).
ClearResult ComputeClear(const EvalSequence& sequence);

// Combines sequences: counts and MOTP_sum summed, ratios recomputed.
ClearResult CombineClear(std::span<const ClearResult> sequences);

}  // namespace tgrsim::metrics
