#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/trackeval_layout.h"
#include "metrics/clear.h"
#include "metrics/eval_sequence.h"
#include "metrics/hota.h"
#include "metrics/identity.h"

namespace tgrsim::metrics {

// Which metric families to compute; Count is always computed (as TrackEval does).
struct MetricSelection {
  bool hota{true};       // HOTA
  bool clear{true};      // CLEAR
  bool identity{true};   // Identity
  bool tgr_hota{true};   // TGR_HOTA: the TGRMPT authors' evaluator
  bool tgrp_hota{true};  // TGRP_HOTA: the paper's equation 2

  // Parses a comma-separated list of HOTA, CLEAR, Identity, TGR_HOTA, TGRP_HOTA (case-insensitive);
  // throws InputError naming an unknown entry.
  static MetricSelection Parse(std::string_view list);
};

// TrackEval's Count metric.
struct CountResult {
  int dets{0};     // Dets: tracker boxes
  int gt_dets{0};  // GT_Dets
  int ids{0};      // IDs: tracker ids
  int gt_ids{0};   // GT_IDs
};

// Every selected metric of one sequence, or of several combined.
struct SequenceScores {
  std::optional<HotaResult> hota;
  std::optional<HotaResult> tgr_hota;
  std::optional<HotaResult> tgrp_hota;
  std::optional<ClearResult> clear;
  std::optional<IdentityResult> identity;
  CountResult count;
};

// Scores one prepared sequence.
SequenceScores ScoreSequence(const EvalSequence& sequence, const MetricSelection& metrics);

// Combines sequences exactly as TrackEval's combine_sequences does for each metric.
SequenceScores CombineScores(std::span<const SequenceScores> sequences, const MetricSelection& metrics);

// One tracker's scores over a benchmark split.
struct TrackerEvaluation {
  std::string tracker;                      // tracker name
  std::vector<std::string> sequence_names;  // in seqmap order
  std::vector<SequenceScores> sequences;    // same order
  SequenceScores combined;                  // "COMBINED"
};

// Evaluation options shared by both command forms.
struct EvalOptions {
  MetricSelection metrics;
  PreprocConfig preproc;
  int num_threads{0};  // 0: one per hardware thread
};

// Reads, checks and scores every (tracker, sequence) of a resolved layout, sequences in parallel.
// Throws InputError for the first bad file in (tracker, sequence) order.
std::vector<TrackerEvaluation> EvaluatePlan(const dataset::EvalPlan& plan, const EvalOptions& options);

// Returns the last frame either set of rows mentions (at least 1): a sequence's length when no
// seqinfo.ini gives it.
int LastFrame(std::span<const dataset::MotRow> gt, std::span<const dataset::MotRow> tracker);

// Reads and checks one ground-truth file against one tracker file, ready to score. Without
// seq_length, the sequence ends at the last frame either file mentions.
EvalSequence PrepareFiles(const std::filesystem::path& gt_file, const std::filesystem::path& tracker_file,
                          std::optional<int> seq_length, const PreprocConfig& preproc);

// Reads, checks and scores one ground-truth file against one tracker file (PrepareFiles, then
// ScoreSequence).
SequenceScores EvaluateFiles(const std::filesystem::path& gt_file, const std::filesystem::path& tracker_file,
                             std::optional<int> seq_length, const EvalOptions& options);

}  // namespace tgrsim::metrics
