#include "metrics/evaluator.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <exception>
#include <limits>
#include <system_error>
#include <thread>

#include "common/input_error.h"
#include "dataset/mot_file.h"
#include "metrics/tgr_hota.h"

namespace tgrsim::metrics {
namespace {

// Sequence length used to read files whose length is inferred: any frame an int can hold (only
// frames with boxes are stored, so the length costs nothing).
constexpr int kMaxInferredLength = std::numeric_limits<int>::max();

std::string Upper(std::string_view text) {
  std::string upper(text);
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return upper;
}

template <typename Result, typename Member>
std::vector<Result> Collect(std::span<const SequenceScores> sequences, Member member) {
  std::vector<Result> results;
  results.reserve(sequences.size());
  for (const SequenceScores& scores : sequences) results.push_back(*(scores.*member));
  return results;
}

}  // namespace

MetricSelection MetricSelection::Parse(std::string_view list) {
  MetricSelection selection{false, false, false, false, false};
  size_t pos = 0;
  bool any = false;
  while (pos <= list.size()) {
    size_t end = list.find(',', pos);
    if (end == std::string_view::npos) end = list.size();
    std::string_view item = list.substr(pos, end - pos);
    while (!item.empty() && item.front() == ' ') item.remove_prefix(1);
    while (!item.empty() && item.back() == ' ') item.remove_suffix(1);
    pos = end + 1;
    if (item.empty()) continue;
    const std::string name = Upper(item);
    if (name == "HOTA") {
      selection.hota = true;
    } else if (name == "CLEAR") {
      selection.clear = true;
    } else if (name == "IDENTITY") {
      selection.identity = true;
    } else if (name == "TGR_HOTA" || name == "TGRHOTA") {
      selection.tgr_hota = true;
    } else if (name == "TGRP_HOTA") {
      selection.tgrp_hota = true;
    } else if (name == "COUNT") {
      // always computed
    } else {
      throw InputError("--metrics: unknown metric '" + std::string(item) +
                       "' (expected HOTA, CLEAR, Identity, TGR_HOTA, TGRP_HOTA)");
    }
    any = true;
  }
  if (!any) throw InputError("--metrics: no metric given");
  return selection;
}

SequenceScores ScoreSequence(const EvalSequence& sequence, const MetricSelection& metrics) {
  SequenceScores scores;
  scores.count = CountResult{sequence.NumTrackerDets(), sequence.NumGtDets(), sequence.num_tracker_ids, sequence.num_gt_ids};
  if (metrics.hota || metrics.tgr_hota || metrics.tgrp_hota) {
    const HotaMatching matching = ComputeHotaMatching(sequence);
    HotaResult hota = ScoreHota(matching);
    if (metrics.tgr_hota) scores.tgr_hota = ScoreTgrHota(sequence, matching, hota);
    if (metrics.tgrp_hota) scores.tgrp_hota = ScoreTgrpHota(matching, hota);
    if (metrics.hota) scores.hota = std::move(hota);
  }
  if (metrics.clear) scores.clear = ComputeClear(sequence);
  if (metrics.identity) scores.identity = ComputeIdentity(sequence);
  return scores;
}

SequenceScores CombineScores(std::span<const SequenceScores> sequences, const MetricSelection& metrics) {
  SequenceScores combined;
  for (const SequenceScores& s : sequences) {
    combined.count.dets += s.count.dets;
    combined.count.gt_dets += s.count.gt_dets;
    combined.count.ids += s.count.ids;
    combined.count.gt_ids += s.count.gt_ids;
  }
  if (metrics.hota) combined.hota = CombineHota(Collect<HotaResult>(sequences, &SequenceScores::hota));
  if (metrics.tgr_hota) combined.tgr_hota = CombineHota(Collect<HotaResult>(sequences, &SequenceScores::tgr_hota));
  if (metrics.tgrp_hota) {
    combined.tgrp_hota = CombineHota(Collect<HotaResult>(sequences, &SequenceScores::tgrp_hota));
  }
  if (metrics.clear) combined.clear = CombineClear(Collect<ClearResult>(sequences, &SequenceScores::clear));
  if (metrics.identity) {
    combined.identity = CombineIdentity(Collect<IdentityResult>(sequences, &SequenceScores::identity));
  }
  return combined;
}

int LastFrame(std::span<const dataset::MotRow> gt, std::span<const dataset::MotRow> tracker) {
  int last = 1;
  for (const dataset::MotRow& row : gt) last = std::max(last, row.frame_index);
  for (const dataset::MotRow& row : tracker) last = std::max(last, row.frame_index);
  return last;
}

EvalSequence PrepareFiles(const std::filesystem::path& gt_file, const std::filesystem::path& tracker_file,
                          std::optional<int> seq_length_option, const PreprocConfig& preproc) {
  const int max_length = seq_length_option.value_or(kMaxInferredLength);
  const std::vector<dataset::MotRow> gt = dataset::ReadMotFile(gt_file, dataset::MotFileKind::kGroundTruth, max_length);
  const std::vector<dataset::MotRow> tracker = dataset::ReadMotFile(tracker_file, dataset::MotFileKind::kTracker, max_length);
  const int seq_length = seq_length_option ? max_length : LastFrame(gt, tracker);
  return PrepareSequence(gt, tracker, seq_length, preproc, gt_file.string(), tracker_file.string());
}

SequenceScores EvaluateFiles(const std::filesystem::path& gt_file, const std::filesystem::path& tracker_file,
                             std::optional<int> seq_length, const EvalOptions& options) {
  return ScoreSequence(PrepareFiles(gt_file, tracker_file, seq_length, options.preproc), options.metrics);
}

std::vector<TrackerEvaluation> EvaluatePlan(const dataset::EvalPlan& plan, const EvalOptions& options) {
  const size_t num_sequences = plan.sequences.size();
  const size_t num_tasks = plan.trackers.size() * num_sequences;
  std::vector<SequenceScores> results(num_tasks);
  std::vector<std::exception_ptr> errors(num_tasks);

  std::atomic<size_t> next_task{0};
  auto worker = [&] {
    for (size_t task = next_task++; task < num_tasks; task = next_task++) {
      const dataset::TrackerSpec& tracker = plan.trackers[task / num_sequences];
      const dataset::SequenceSpec& sequence = plan.sequences[task % num_sequences];
      try {
        results[task] =
            EvaluateFiles(sequence.gt_file, dataset::EvalPlan::TrackerFile(tracker, sequence), sequence.seq_length, options);
      } catch (...) {
        errors[task] = std::current_exception();
      }
    }
  };
  size_t num_threads =
      options.num_threads > 0 ? static_cast<size_t>(options.num_threads) : std::max(1u, std::thread::hardware_concurrency());
  num_threads = std::min(num_threads, std::max<size_t>(1, num_tasks));
  {
    std::vector<std::jthread> threads;  // joined when this block ends
    for (size_t k = 1; k < num_threads; ++k) {
      try {
        threads.emplace_back(worker);
      } catch (const std::system_error&) {
        break;  // no more threads to be had: the ones running (and this one) share the work
      }
    }
    worker();
  }
  // report the first failure in a fixed order, whatever the threads' timing
  for (const std::exception_ptr& error : errors) {
    if (error) std::rethrow_exception(error);
  }

  std::vector<TrackerEvaluation> evaluations;
  for (size_t k = 0; k < plan.trackers.size(); ++k) {
    TrackerEvaluation evaluation;
    evaluation.tracker = plan.trackers[k].name;
    for (const dataset::SequenceSpec& sequence : plan.sequences) evaluation.sequence_names.push_back(sequence.name);
    evaluation.sequences.assign(std::make_move_iterator(results.begin() + static_cast<std::ptrdiff_t>(k * num_sequences)),
                                std::make_move_iterator(results.begin() + static_cast<std::ptrdiff_t>((k + 1) * num_sequences)));
    evaluation.combined = CombineScores(evaluation.sequences, options.metrics);
    evaluations.push_back(std::move(evaluation));
  }
  return evaluations;
}

}  // namespace tgrsim::metrics
