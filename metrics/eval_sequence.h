#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/mot_file.h"

namespace tgrsim::metrics {

// TrackEval's optional MOTChallenge preprocessing (off by default: synthetic data has one class).
struct PreprocConfig {
  bool enabled{false};    // TrackEval's DO_PREPROC
  std::string benchmark;  // "MOT15" disables the class handling; "MOT20" adds class 6 to the distractors
};

// One frame of a prepared sequence.
struct FrameView {
  std::span<const int> gt_ids;         // contiguous gt ids (0..num_gt_ids-1), in file order
  std::span<const int> tracker_ids;    // contiguous tracker ids, in file order
  std::span<const double> similarity;  // IoU, row-major gt x tracker

  // Returns the IoU of the frame's gt box i and tracker box j.
  double Similarity(size_t i, size_t j) const { return similarity[i * tracker_ids.size() + j]; }
};

// A sequence as TrackEval's metrics see it: per frame the kept gt and tracker boxes with ids
// relabelled contiguously (sorted by original id) and their IoU matrix. Only frames with a box
// are stored ("stored frames", in frame order): a frame with neither changes no metric, and a
// sequence's length then costs nothing.
struct EvalSequence {
  int num_frames{0};  // seqLength (CLEAR's CLR_Frames)
  int num_gt_ids{0};
  int num_tracker_ids{0};
  std::vector<int> frame_numbers;         // per stored frame, its 1-based frame number
  std::vector<int> gt_begin;              // size stored + 1; stored frame t holds gt boxes [gt_begin[t], gt_begin[t+1])
  std::vector<int> tracker_begin;         // size stored + 1
  std::vector<int> gt_ids;                // per kept gt box, its contiguous id
  std::vector<int> tracker_ids;           // per kept tracker box, its contiguous id
  std::vector<size_t> similarity_begin;   // size stored + 1
  std::vector<double> similarity;         // per stored frame, row-major gt x tracker IoU
  std::vector<int> gt_original_ids;       // contiguous gt id -> id in the file
  std::vector<int> tracker_original_ids;  // contiguous tracker id -> id in the file

  // Returns the number of stored frames.
  int NumStoredFrames() const { return static_cast<int>(frame_numbers.size()); }
  // Returns the boxes and IoU of stored frame t (0-based, in frame order).
  FrameView Frame(int t) const;
  // Returns the number of kept gt boxes.
  int NumGtDets() const { return static_cast<int>(gt_ids.size()); }
  // Returns the number of kept tracker boxes.
  int NumTrackerDets() const { return static_cast<int>(tracker_ids.size()); }
};

// Builds the evaluation data of one sequence as TrackEval's MotChallenge2DBox does: drops gt rows
// whose consider flag is 0, optionally applies the distractor preprocessing, relabels ids.
// Throws InputError naming tracker_label and the line for a tracker class other than pedestrian
// (TrackEval's check), or gt_label for an unknown gt class when preprocessing is on.
EvalSequence PrepareSequence(std::span<const dataset::MotRow> gt, std::span<const dataset::MotRow> tracker, int seq_length,
                             const PreprocConfig& preproc, std::string_view gt_label, std::string_view tracker_label);

}  // namespace tgrsim::metrics
