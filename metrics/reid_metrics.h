#pragma once

#include <vector>

#include <Eigen/Core>

namespace tgrsim::metrics {

// One crop of a re-identification set: who, which camera (TGRDB round), which time chunk, which
// frame, and its feature.
struct ReidSample {
  int identity{0};
  int camera{0};
  int sequence{0};
  int frame{0};
  Eigen::VectorXf feature;
};

// Ranking figures over the queries that have at least one true match in their gallery.
struct ReidScores {
  int queries{0};  // queries scored (with a true match)
  double rank1{0.0};
  double rank5{0.0};
  double map{0.0};   // mean average precision
  double minp{0.0};  // mean inverse negative penalty (Ye et al. 2021): matches found / rank of the last one
};

// fast-reid's protocol (as Market-1501's): cosine distance between L2-normalised features; for each
// query the gallery crops of the same identity *and* the same camera are left out; a stable sort
// by distance (ties keep the gallery's order).
ReidScores EvaluateCrossCamera(const std::vector<ReidSample>& queries, const std::vector<ReidSample>& gallery);

// The protocol a tour tracker faces, per group (identity / 10) and camera (round): each person of
// the round is in the gallery once, as the mean of its first `gallery_crops` L2-normalised features
// (by frame) in the first half of the round's frames; every crop of the second half is a query,
// ranked among the round's people. Only rank-1 and rank-5 are meaningful (one match per query);
// map is the mean reciprocal rank.
ReidScores EvaluateWithinRound(const std::vector<ReidSample>& samples, int gallery_crops = 10);

// Distances a tour tracker's threshold sees, per group and camera as EvaluateWithinRound splits them:
// each person's gallery holds its first `gallery_crops` crops (by frame) of the first half; every
// crop of the second half gets, for each person of the round, the mean cosine distance to that
// person's gallery (TGRMPT's mean distance over its gallery of 50). Same person -> `same`,
// another -> `different`.
struct ReidDistances {
  std::vector<double> same;
  std::vector<double> different;
};
ReidDistances WithinRoundDistances(const std::vector<ReidSample>& samples, int gallery_crops = 50);

// Cosine distance 1 - a.b / (|a| |b|); 1 when either is zero.
double CosineDistance(const Eigen::VectorXf& a, const Eigen::VectorXf& b);

}  // namespace tgrsim::metrics
