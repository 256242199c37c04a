#pragma once

#include "dataset/mot_file.h"
#include "tracker/detection.h"

namespace tgrsim::tracker {

// A MOTChallenge row (1-based box, id -1 as detection files have it) of a 0-based image box.
dataset::MotRow ToMotRow(int frame, const Tlwh& box, double confidence);

// The 0-based image box of a MOTChallenge row (MOTChallenge boxes are 1-based).
Tlwh FromMotRow(const dataset::MotRow& row);

}  // namespace tgrsim::tracker
