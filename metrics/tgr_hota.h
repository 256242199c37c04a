#pragma once

#include "metrics/eval_sequence.h"
#include "metrics/hota.h"

namespace tgrsim::metrics {

// TGRHOTA as the TGRMPT authors' evaluator (tgr_hota.py) computes it. Detection part: HOTA's.
// Association: each frame's maximum-IoU assignment (raw IoU, no threshold) binds a gt id and a
// tracker id to each other the first time either is assigned, for the rest of the sequence, even at
// IoU 0; an assigned pair counts only if it is the bound pair. AssA' divides by the kept TPs (TGR_TP)
// and uses HOTA's per-id counts; `hota` is ScoreHota(matching), whose detection part is reused. Combine with CombineHota
// (weights: HOTA_TP, as the authors do).
HotaResult ScoreTgrHota(const EvalSequence& sequence, const HotaMatching& matching, const HotaResult& hota);

// TGRHOTA as the paper's equation 2 reads: at each alpha, a HOTA TP (g, p) counts only if no TP at an
// earlier frame shares exactly one of its two ids (so no pair is locked at IoU below alpha). AssA'
// divides by the kept TPs. Combine with CombineHota (HOTA_TP weights).
HotaResult ScoreTgrpHota(const HotaMatching& matching, const HotaResult& hota);

}  // namespace tgrsim::metrics
