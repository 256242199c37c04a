#include "metrics/eval_sequence.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "assignment/linear_assignment.h"
#include "common/input_error.h"
#include "metrics/box_iou.h"

namespace tgrsim::metrics {

using assignment::Assignment;
using assignment::LinearAssignmentSolver;
namespace {

using dataset::MotRow;

// MOTChallenge class ids (TrackEval's class_name_to_class_id).
constexpr int kPedestrianClass = 1;
constexpr int kNonMotVehicleClass = 6;
constexpr int kMinValidClass = 1;
constexpr int kMaxValidClass = 13;
constexpr int kDistractorClasses[] = {2, 7, 8, 12};  // person_on_vehicle, static_person, distractor, reflection
constexpr double kPreprocIouThreshold = 0.5;         // TrackEval: tracker boxes matched at IoU >= 0.5

// Rows grouped by stored frame (the frames that hold a gt or tracker row), file order kept inside a
// frame: stored frame t holds rows[begin[t]..begin[t+1]).
struct FrameBuckets {
  std::vector<size_t> begin;  // size num stored frames + 1
  std::vector<const MotRow*> rows;

  std::span<const MotRow* const> Frame(int t) const {
    const auto frame = static_cast<size_t>(t);
    return std::span<const MotRow* const>(rows).subspan(begin[frame], begin[frame + 1] - begin[frame]);
  }
};

// The distinct values of a list, ascending, and each value's rank among them (numpy.unique order).
// Values within a modest range (frame numbers, the ids trackers write) are counted in a table
// instead of sorted, so ranking is a lookup; any other list falls back to sort and binary search.
class DistinctValues {
 public:
  explicit DistinctValues(std::vector<int> values) {
    if (values.empty()) return;
    const auto [low, high] = std::minmax_element(values.begin(), values.end());
    const int64_t range = int64_t{*high} - int64_t{*low} + 1;
    if (range <= 2 * static_cast<int64_t>(values.size()) + kDenseSlack) {
      offset_ = *low;
      rank_of_.assign(static_cast<size_t>(range), -1);
      for (const int value : values) rank_of_[Slot(value)] = 0;
      for (size_t k = 0; k < rank_of_.size(); ++k) {
        if (rank_of_[k] < 0) continue;
        rank_of_[k] = static_cast<int>(sorted_.size());
        sorted_.push_back(static_cast<int>(offset_ + static_cast<int64_t>(k)));
      }
      return;
    }
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    sorted_ = std::move(values);
  }

  const std::vector<int>& Sorted() const { return sorted_; }
  std::vector<int> TakeSorted() { return std::move(sorted_); }

  // Rank of a value that is in the list.
  int Rank(int value) const {
    if (!rank_of_.empty()) return rank_of_[Slot(value)];
    return static_cast<int>(std::lower_bound(sorted_.begin(), sorted_.end(), value) - sorted_.begin());
  }

 private:
  static constexpr int64_t kDenseSlack = 4096;  // a table this long is always cheaper than a sort

  size_t Slot(int value) const { return static_cast<size_t>(int64_t{value} - offset_); }

  std::vector<int> sorted_;
  int64_t offset_{0};
  std::vector<int> rank_of_;  // value - offset -> rank, -1 where absent; empty when sorted
};

// The distinct frame numbers of both files.
DistinctValues StoredFrames(std::span<const MotRow> gt, std::span<const MotRow> tracker) {
  std::vector<int> frames;
  frames.reserve(gt.size() + tracker.size());
  for (const MotRow& row : gt) frames.push_back(row.frame_index);
  for (const MotRow& row : tracker) frames.push_back(row.frame_index);
  return DistinctValues(std::move(frames));
}

FrameBuckets BucketByFrame(std::span<const MotRow> rows, const DistinctValues& frames) {
  FrameBuckets buckets;
  buckets.begin.assign(frames.Sorted().size() + 1, 0);
  std::vector<size_t> slot(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    slot[i] = static_cast<size_t>(frames.Rank(rows[i].frame_index));
    ++buckets.begin[slot[i] + 1];
  }
  for (size_t k = 1; k < buckets.begin.size(); ++k) buckets.begin[k] += buckets.begin[k - 1];
  buckets.rows.resize(rows.size());
  std::vector<size_t> fill(buckets.begin.begin(), buckets.begin.end() - 1);
  for (size_t i = 0; i < rows.size(); ++i) buckets.rows[fill[slot[i]]++] = &rows[i];
  return buckets;
}

bool IsDistractor(int class_id, bool mot20) {
  if (mot20 && class_id == kNonMotVehicleClass) return true;
  return std::find(std::begin(kDistractorClasses), std::end(kDistractorClasses), class_id) != std::end(kDistractorClasses);
}

}  // namespace

FrameView EvalSequence::Frame(int t) const {
  const auto frame = static_cast<size_t>(t);
  FrameView view;
  view.gt_ids = std::span<const int>(gt_ids).subspan(gt_begin[frame], gt_begin[frame + 1] - gt_begin[frame]);
  view.tracker_ids =
      std::span<const int>(tracker_ids).subspan(tracker_begin[frame], tracker_begin[frame + 1] - tracker_begin[frame]);
  view.similarity =
      std::span<const double>(similarity).subspan(similarity_begin[frame], similarity_begin[frame + 1] - similarity_begin[frame]);
  return view;
}

EvalSequence PrepareSequence(std::span<const MotRow> gt, std::span<const MotRow> tracker, int seq_length,
                             const PreprocConfig& preproc, std::string_view gt_label, std::string_view tracker_label) {
  for (const MotRow& row : tracker) {
    if (row.class_id > kPedestrianClass) {
      throw InputError(
          LocatedMessage(tracker_label, row.line,
                         "class " + std::to_string(row.class_id) + " is not pedestrian (1); only pedestrians can be evaluated"));
    }
  }
  const bool class_preproc = preproc.enabled && preproc.benchmark != "MOT15";
  const bool mot20 = preproc.benchmark == "MOT20";
  EvalSequence sequence;
  sequence.num_frames = seq_length;
  DistinctValues stored_frames = StoredFrames(gt, tracker);
  const FrameBuckets gt_frames = BucketByFrame(gt, stored_frames);
  const FrameBuckets tracker_frames = BucketByFrame(tracker, stored_frames);
  sequence.frame_numbers = stored_frames.TakeSorted();
  const int num_stored = sequence.NumStoredFrames();
  auto keep_gt = [&](const MotRow& row) { return row.zero_marked != 0 && (!class_preproc || row.class_id == kPedestrianClass); };

  // distractor preprocessing: drop tracker boxes matched to gt of a distractor class
  std::vector<char> tracker_removed(tracker.size(), 0);
  auto keep_tracker = [&](const MotRow& row) { return !tracker_removed[static_cast<size_t>(&row - tracker.data())]; };
  if (class_preproc) {
    LinearAssignmentSolver solver;
    std::vector<double> scores;
    for (int t = 0; t < num_stored; ++t) {
      const auto frame_gt = gt_frames.Frame(t);
      const auto frame_tracker = tracker_frames.Frame(t);
      if (frame_gt.empty() || frame_tracker.empty()) continue;
      // TrackEval checks gt classes only in frames it preprocesses: those with both kinds of box
      for (const MotRow* row : frame_gt) {
        if (row->class_id < kMinValidClass || row->class_id > kMaxValidClass) {
          throw InputError(LocatedMessage(gt_label, row->line,
                                          "class " + std::to_string(row->class_id) +
                                              " is not a MOTChallenge class (1..13); fix the gt or evaluate without --preproc"));
        }
      }
      // only a match to a distractor removes a box: frames without one need no matching
      if (std::none_of(frame_gt.begin(), frame_gt.end(), [&](const MotRow* row) { return IsDistractor(row->class_id, mot20); })) {
        continue;
      }
      ComputeBoxIou(frame_gt, frame_tracker, scores);
      for (double& score : scores) {
        if (score < kPreprocIouThreshold - std::numeric_limits<double>::epsilon()) score = 0.0;
      }
      const Assignment& matches =
          solver.SolveMaximize(scores, static_cast<int>(frame_gt.size()), static_cast<int>(frame_tracker.size()));
      for (size_t k = 0; k < matches.row_indices.size(); ++k) {
        const auto i = static_cast<size_t>(matches.row_indices[k]);
        const auto j = static_cast<size_t>(matches.col_indices[k]);
        if (scores[i * frame_tracker.size() + j] > std::numeric_limits<double>::epsilon() &&
            IsDistractor(frame_gt[i]->class_id, mot20)) {
          tracker_removed[static_cast<size_t>(frame_tracker[j] - tracker.data())] = 1;
        }
      }
    }
  }

  std::vector<int> gt_id_list;
  std::vector<int> tracker_id_list;
  for (const MotRow& row : gt) {
    if (keep_gt(row)) gt_id_list.push_back(row.id);
  }
  for (const MotRow& row : tracker) {
    if (keep_tracker(row)) tracker_id_list.push_back(row.id);
  }
  const size_t num_gt_dets = gt_id_list.size();
  const size_t num_tracker_dets = tracker_id_list.size();
  const DistinctValues gt_id_ranks(std::move(gt_id_list));
  const DistinctValues tracker_id_ranks(std::move(tracker_id_list));
  sequence.gt_original_ids = gt_id_ranks.Sorted();
  sequence.tracker_original_ids = tracker_id_ranks.Sorted();
  sequence.num_gt_ids = static_cast<int>(sequence.gt_original_ids.size());
  sequence.num_tracker_ids = static_cast<int>(sequence.tracker_original_ids.size());

  sequence.gt_begin.assign(static_cast<size_t>(num_stored) + 1, 0);
  sequence.tracker_begin.assign(static_cast<size_t>(num_stored) + 1, 0);
  sequence.similarity_begin.assign(static_cast<size_t>(num_stored) + 1, 0);
  sequence.gt_ids.reserve(num_gt_dets);
  sequence.tracker_ids.reserve(num_tracker_dets);
  size_t num_similarities = 0;  // sized once: the IoU list is the largest array here
  for (int t = 0; t < num_stored; ++t) {
    const auto frame_gt = gt_frames.Frame(t);
    const auto frame_tracker = tracker_frames.Frame(t);
    const auto kept_gt = std::count_if(frame_gt.begin(), frame_gt.end(), [&](const MotRow* row) { return keep_gt(*row); });
    const auto kept_tracker =
        std::count_if(frame_tracker.begin(), frame_tracker.end(), [&](const MotRow* row) { return keep_tracker(*row); });
    num_similarities += static_cast<size_t>(kept_gt) * static_cast<size_t>(kept_tracker);
  }
  sequence.similarity.reserve(num_similarities);
  std::vector<const MotRow*> kept_gt;
  std::vector<const MotRow*> kept_tracker;
  for (int t = 0; t < num_stored; ++t) {
    const auto frame = static_cast<size_t>(t);
    kept_gt.clear();
    kept_tracker.clear();
    for (const MotRow* row : gt_frames.Frame(t)) {
      if (keep_gt(*row)) kept_gt.push_back(row);
    }
    for (const MotRow* row : tracker_frames.Frame(t)) {
      if (keep_tracker(*row)) kept_tracker.push_back(row);
    }
    for (const MotRow* row : kept_gt) sequence.gt_ids.push_back(gt_id_ranks.Rank(row->id));
    for (const MotRow* row : kept_tracker) sequence.tracker_ids.push_back(tracker_id_ranks.Rank(row->id));
    for (const MotRow* g : kept_gt) {
      for (const MotRow* p : kept_tracker) sequence.similarity.push_back(BoxIou(*g, *p));
    }
    sequence.gt_begin[frame + 1] = static_cast<int>(sequence.gt_ids.size());
    sequence.tracker_begin[frame + 1] = static_cast<int>(sequence.tracker_ids.size());
    sequence.similarity_begin[frame + 1] = sequence.similarity.size();
  }
  return sequence;
}

}  // namespace tgrsim::metrics
