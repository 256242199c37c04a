#pragma once

#include <span>

#include "metrics/eval_sequence.h"

namespace tgrsim::metrics {

// Identity fields as TrackEval's identity.py computes them (threshold IoU 0.5).
struct IdentityResult {
  int idtp{0};       // IDTP
  int idfn{0};       // IDFN
  int idfp{0};       // IDFP
  double idf1{0.0};  // IDF1
  double idr{0.0};   // IDR
  double idp{0.0};   // IDP
};

// Identity of one sequence. TrackEval solves a (G+T) x (G+T) assignment over false-negative and
// false-positive cost blocks; its optimum always equals a maximum-weight matching of gt ids to
// tracker ids on the per-pair counts of frames with IoU >= 0.5, which is what is solved here
// (the same IDTP, IDFN, IDFP; tests check it against the full construction).
IdentityResult ComputeIdentity(const EvalSequence& sequence);

// Combines sequences: counts summed, ratios recomputed.
IdentityResult CombineIdentity(std::span<const IdentityResult> sequences);

}  // namespace tgrsim::metrics
