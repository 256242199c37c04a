#include "metrics/eval_sequence.h"

#include <algorithm>
#include <limits>

#include "dataset/input_error.h"
#include "metrics/box_iou.h"
#include "metrics/linear_assignment.h"

namespace tgrsim::metrics {
namespace {

using dataset::MotRow;

// MOTChallenge class ids (TrackEval's class_name_to_class_id).
constexpr int kPedestrianClass = 1;
constexpr int kNonMotVehicleClass = 6;
constexpr int kMinValidClass = 1;
constexpr int kMaxValidClass = 13;
constexpr int kDistractorClasses[] = {2, 7, 8, 12};  // person_on_vehicle, static_person, distractor, reflection
constexpr double kPreprocIouThreshold = 0.5;       // TrackEval: tracker boxes matched at IoU >= 0.5

// Groups rows by frame, keeping file order inside a frame.
std::vector<std::vector<const MotRow*>> BucketByFrame(std::span<const MotRow> rows, int seq_length) {
  std::vector<std::vector<const MotRow*>> frames(static_cast<size_t>(seq_length));
  for (const MotRow& row : rows) frames[static_cast<size_t>(row.frame_index - 1)].push_back(&row);
  return frames;
}

bool IsDistractor(int class_id, bool mot20) {
  if (mot20 && class_id == kNonMotVehicleClass) return true;
  return std::find(std::begin(kDistractorClasses), std::end(kDistractorClasses), class_id) !=
         std::end(kDistractorClasses);
}

// Maps each id to its rank among the sorted distinct ids (numpy.unique order).
std::vector<int> SortedDistinct(std::vector<int> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

int Rank(const std::vector<int>& sorted, int id) {
  return static_cast<int>(std::lower_bound(sorted.begin(), sorted.end(), id) - sorted.begin());
}

}  // namespace

FrameView EvalSequence::Frame(int t) const {
  const auto frame = static_cast<size_t>(t);
  FrameView view;
  view.gt_ids = std::span<const int>(gt_ids).subspan(gt_begin[frame], gt_begin[frame + 1] - gt_begin[frame]);
  view.tracker_ids = std::span<const int>(tracker_ids)
                         .subspan(tracker_begin[frame], tracker_begin[frame + 1] - tracker_begin[frame]);
  view.similarity = std::span<const double>(similarity)
                        .subspan(similarity_begin[frame], similarity_begin[frame + 1] - similarity_begin[frame]);
  return view;
}

EvalSequence PrepareSequence(std::span<const MotRow> gt, std::span<const MotRow> tracker, int seq_length,
                             const PreprocConfig& preproc, std::string_view gt_label,
                             std::string_view tracker_label) {
  for (const MotRow& row : tracker) {
    if (row.class_id > kPedestrianClass) {
      throw dataset::InputError(dataset::LocatedMessage(
          tracker_label, row.line,
          "class " + std::to_string(row.class_id) + " is not pedestrian (1); only pedestrians can be evaluated"));
    }
  }
  const bool class_preproc = preproc.enabled && preproc.benchmark != "MOT15";
  const bool mot20 = preproc.benchmark == "MOT20";
  if (class_preproc) {
    for (const MotRow& row : gt) {
      if (row.class_id < kMinValidClass || row.class_id > kMaxValidClass) {
        throw dataset::InputError(dataset::LocatedMessage(
            gt_label, row.line,
            "class " + std::to_string(row.class_id) +
                " is not a MOTChallenge class (1..13); fix the gt or evaluate without --preproc"));
      }
    }
  }

  const auto gt_frames = BucketByFrame(gt, seq_length);
  auto tracker_frames = BucketByFrame(tracker, seq_length);

  // distractor preprocessing: drop tracker boxes matched to gt of a distractor class
  if (class_preproc) {
    LinearAssignmentSolver solver;
    std::vector<double> scores;
    for (int t = 0; t < seq_length; ++t) {
      const auto& frame_gt = gt_frames[static_cast<size_t>(t)];
      auto& frame_tracker = tracker_frames[static_cast<size_t>(t)];
      if (frame_gt.empty() || frame_tracker.empty()) continue;
      ComputeBoxIou(frame_gt, frame_tracker, scores);
      for (double& score : scores) {
        if (score < kPreprocIouThreshold - std::numeric_limits<double>::epsilon()) score = 0.0;
      }
      const Assignment& matches = solver.SolveMaximize(scores, static_cast<int>(frame_gt.size()),
                                                       static_cast<int>(frame_tracker.size()));
      std::vector<char> remove(frame_tracker.size(), 0);
      for (size_t k = 0; k < matches.row_indices.size(); ++k) {
        const auto i = static_cast<size_t>(matches.row_indices[k]);
        const auto j = static_cast<size_t>(matches.col_indices[k]);
        if (scores[i * frame_tracker.size() + j] > std::numeric_limits<double>::epsilon() &&
            IsDistractor(frame_gt[i]->class_id, mot20)) {
          remove[j] = 1;
        }
      }
      std::vector<const MotRow*> kept;
      for (size_t j = 0; j < frame_tracker.size(); ++j) {
        if (!remove[j]) kept.push_back(frame_tracker[j]);
      }
      frame_tracker = std::move(kept);
    }
  }

  auto keep_gt = [&](const MotRow& row) {
    return row.zero_marked != 0 && (!class_preproc || row.class_id == kPedestrianClass);
  };

  EvalSequence sequence;
  sequence.num_frames = seq_length;
  std::vector<int> gt_id_list;
  std::vector<int> tracker_id_list;
  for (int t = 0; t < seq_length; ++t) {
    for (const MotRow* row : gt_frames[static_cast<size_t>(t)]) {
      if (keep_gt(*row)) gt_id_list.push_back(row->id);
    }
    for (const MotRow* row : tracker_frames[static_cast<size_t>(t)]) tracker_id_list.push_back(row->id);
  }
  sequence.gt_original_ids = SortedDistinct(gt_id_list);
  sequence.tracker_original_ids = SortedDistinct(tracker_id_list);
  sequence.num_gt_ids = static_cast<int>(sequence.gt_original_ids.size());
  sequence.num_tracker_ids = static_cast<int>(sequence.tracker_original_ids.size());

  sequence.gt_begin.assign(static_cast<size_t>(seq_length) + 1, 0);
  sequence.tracker_begin.assign(static_cast<size_t>(seq_length) + 1, 0);
  sequence.similarity_begin.assign(static_cast<size_t>(seq_length) + 1, 0);
  sequence.gt_ids.reserve(gt_id_list.size());
  sequence.tracker_ids.reserve(tracker_id_list.size());
  std::vector<const MotRow*> kept_gt;
  for (int t = 0; t < seq_length; ++t) {
    const auto frame = static_cast<size_t>(t);
    kept_gt.clear();
    for (const MotRow* row : gt_frames[frame]) {
      if (keep_gt(*row)) kept_gt.push_back(row);
    }
    const auto& frame_tracker = tracker_frames[frame];
    for (const MotRow* row : kept_gt) sequence.gt_ids.push_back(Rank(sequence.gt_original_ids, row->id));
    for (const MotRow* row : frame_tracker) {
      sequence.tracker_ids.push_back(Rank(sequence.tracker_original_ids, row->id));
    }
    const size_t offset = sequence.similarity.size();
    for (const MotRow* g : kept_gt) {
      for (const MotRow* p : frame_tracker) sequence.similarity.push_back(BoxIou(*g, *p));
    }
    sequence.gt_begin[frame + 1] = static_cast<int>(sequence.gt_ids.size());
    sequence.tracker_begin[frame + 1] = static_cast<int>(sequence.tracker_ids.size());
    sequence.similarity_begin[frame] = offset;
    sequence.similarity_begin[frame + 1] = sequence.similarity.size();
  }
  return sequence;
}

}  // namespace tgrsim::metrics
