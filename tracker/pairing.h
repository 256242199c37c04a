#pragma once

#include <vector>

#include "tracker/detection.h"

namespace tgrsim::tracker {

// TGRMPT's whole-body / head-shoulder pairing (the authors' code): cost(wb i, hs j) = 1 -
// |wb_i ∩ hs_j| / |hs_j|; a pair needs cost <= max_cost (0.4). Before assigning, a wb box with
// several candidate hs boxes keeps the cost of its largest hs box only (the others get max_cost +
// 0.01); then an hs box with several candidate wb boxes keeps the cost of its smallest wb box only.
// A minimum-cost assignment (SciPy's) follows; pairs above max_cost are dropped.
// Returns, per wb box, the index of its hs box or -1 (unmatched hs boxes are dropped).
std::vector<int> PairWholeBodyHeadShoulder(const std::vector<Tlwh>& wb, const std::vector<Tlwh>& hs, double max_cost = 0.4);

}  // namespace tgrsim::tracker
