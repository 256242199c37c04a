#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/mot_file.h"
#include "harness/sequence_files.h"
#include "metrics/id_events.h"
#include "sim/hall.h"

namespace tgrsim::harness {

// A stable BGR colour per id (overlays, drawings).
cv::Scalar IdColour(int id);

// Draws the ground truth of a frame onto a BGR image: whole-body boxes (green, grey when below the
// consider threshold), head-shoulder boxes (yellow) and ids.
void DrawGroundTruth(cv::Mat& bgr, const FrameRecord& frame, double min_visibility);

// Draws one frame of a run's overlay video onto a BGR image: the ground truth thin in white (id
// and visibility above the box, grey below the consider threshold), the tracker's boxes thick in
// their id's colour with "T<id>" inside the bottom edge, and the frame, time and phase. Boxes are
// given in the frame's pixels and drawn times box_scale (the image's width over the frame's, for an
// overlay drawn on a smaller copy of the frame); lines and text scale with the image's width.
void DrawRunOverlay(cv::Mat& bgr, const FrameRecord& frame, const std::vector<dataset::MotRow>& tracks, double min_visibility,
                    double box_scale = 1.0);

// A scripted event marked on the id timeline: a frame on the rows of its people over its window,
// with its name (blue when it was realised, magenta when not).
struct TimelineMark {
  std::string name;
  std::vector<int> people;  // ground-truth ids
  int first_frame{0};       // 1-based, inclusive
  int last_frame{0};
  bool realised{true};
};

// Draws the id timeline of a run (BGR): one row per ground-truth person over the frames, coloured by
// the tracker id assigned (white: not in the ground truth, grey: in it without a track), tour
// phases marked above, id switches as black ticks, re-appearances as triangles (green: the old id
// came back, red: it did not), a time axis and a legend. phases[k] is frame k + 1's phase label.
// With a head row, a last row "head on" shows whom the robot's head followed (green: the VIP, red:
// someone else, labelled P<id>); a mark on person 0 frames a moment on that row.
struct HeadRow {
  std::vector<int> person;  // per frame (index frame - 1): the ground-truth id the followed track covered, 0: none
  int vip{0};
};
cv::Mat DrawIdTimeline(const metrics::IdTimeline& timeline, const std::vector<std::string>& phases, double frame_rate_hz,
                       const std::string& title, const std::vector<TimelineMark>& marks = {}, const HeadRow& head = {});

// A named place on the top-down picture of the hall (a scripted event's target).
struct HallPlace {
  std::string label;
  Eigen::Vector2d p_W{0.0, 0.0};
  bool realised{true};
};

// Draws the hall from above (BGR, 40 px per metre, +y up): walls, stands, pillars and cases, the
// robot's path (black, its camera's heading at the start as an arrow), every person's path from
// the ground truth in its id's colour (thick where in the field of view, thin where not, "P<id>"
// at its end), and the places (crosses with their labels).
cv::Mat DrawHallPaths(const sim::HallConfig& hall, const std::vector<FrameRecord>& frames, const std::vector<HallPlace>& places,
                      const std::string& title);

// One panel of a distance histogram: the distances of same-person and different-person pairs.
struct DistancePanel {
  std::string title;
  std::vector<double> same;
  std::vector<double> different;
};

// Draws histograms (BGR) of cosine distances, one panel per entry side by side: the share of
// same-person pairs per bin in green, different-person pairs in red (each normalised to its own
// count), the threshold tau as a vertical line, and per panel the share of same pairs above tau
// and of different pairs at or below it.
cv::Mat DrawDistanceHistogram(const std::vector<DistancePanel>& panels, double tau, const std::string& title);

}  // namespace tgrsim::harness
