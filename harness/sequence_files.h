#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "dataset/mot_file.h"
#include "sim/ground_truth.h"
#include "tracker/frame_detections.h"

namespace tgrsim::harness {

// Everything known about one generated frame.
struct FrameRecord {
  int frame{0};                                           // 1-based, as img1/000001.jpg
  double time_s{0.0};                                     // tour time
  std::string phase;                                      // "greeting", "transit_E1", "dwell_E1", ... (sim::PhaseLabel)
  Eigen::Isometry3d X_WC{Eigen::Isometry3d::Identity()};  // optical camera pose in the world
  Eigen::Vector2d base_p_W{0.0, 0.0};                     // robot base on the floor
  double base_heading_rad{0.0};
  double pan_rad{0.0};
  double tilt_rad{0.0};
  std::vector<sim::PersonTruth> people;  // every person, in view or not, by id
};

// Which box a MOTChallenge ground-truth file holds.
enum class GtBox { kWholeBody, kHeadShoulder };

// Returns MOTChallenge ground-truth rows (frame, id, left, top, width, height, consider, class 1,
// visibility) of the amodal boxes of the people in view; left/top are 1-based as MOTChallenge's
// (pixel-edge left + 1), coordinates rounded to 0.01 px, visibility to 1e-4; the consider flag is 1
// when visibility >= min_visibility. Rows ordered by frame, then id.
std::vector<dataset::MotRow> GroundTruthRows(const std::vector<FrameRecord>& frames, GtBox box, double min_visibility);

// Returns the ground truth of one frame as the simulated detector sees it: the rows gt.txt and
// gt_hs.txt would hold (so a run and `tgrsim generate` + `tgrsim track` see the same numbers).
std::vector<tracker::TruthBox> DetectorTruth(const FrameRecord& record, double min_visibility);

// Returns the CSV of every person's ground truth in every frame (header line first): tight and
// amodal boxes of both kinds (MOTChallenge's 1-based left/top), pixel counts, visibilities, the
// in-view flag, positions in the world and camera frames, the head centre.
std::string FormatTruthCsv(const std::vector<FrameRecord>& frames);

// Returns the CSV of the per-frame state (header line first): time, phase, camera pose (position
// and quaternion w, x, y, z of X_WC), base pose, head pan and tilt.
std::string FormatFramesCsv(const std::vector<FrameRecord>& frames);

}  // namespace tgrsim::harness
