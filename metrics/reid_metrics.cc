#include "metrics/reid_metrics.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <utility>

namespace tgrsim::metrics {
namespace {

Eigen::VectorXf Normalised(const Eigen::VectorXf& v) {
  const float norm = v.norm();
  return norm > 0.0f ? Eigen::VectorXf(v / norm) : v;
}

// Adds one query's ranking (true-match flags in rank order) to the running sums.
void AddRanking(const std::vector<char>& matches, ReidScores* sums) {
  int found = 0;
  double precision_sum = 0.0;
  int last = -1;
  for (size_t r = 0; r < matches.size(); ++r) {
    if (!matches[r]) continue;
    ++found;
    precision_sum += static_cast<double>(found) / static_cast<double>(r + 1);
    last = static_cast<int>(r);
  }
  if (found == 0) return;
  ++sums->queries;
  sums->rank1 += matches[0] ? 1.0 : 0.0;
  sums->rank5 += std::any_of(matches.begin(), matches.begin() + static_cast<std::ptrdiff_t>(std::min<size_t>(5, matches.size())),
                             [](char m) { return m != 0; })
                     ? 1.0
                     : 0.0;
  sums->map += precision_sum / found;
  sums->minp += static_cast<double>(found) / static_cast<double>(last + 1);
}

ReidScores Means(ReidScores sums) {
  if (sums.queries == 0) return sums;
  const double n = sums.queries;
  sums.rank1 /= n;
  sums.rank5 /= n;
  sums.map /= n;
  sums.minp /= n;
  return sums;
}

// One (group, camera) of EvaluateWithinRound's protocol: its crops by frame, the frame that starts
// the second half, and per identity the sum of its first `gallery_crops` unit features of the first
// half with their count.
struct RoundGallery {
  std::vector<const ReidSample*> crops;
  int middle{0};
  std::map<int, std::pair<Eigen::VectorXf, int>> gallery;
};

std::vector<RoundGallery> SplitRounds(const std::vector<ReidSample>& samples, int gallery_crops) {
  std::map<std::pair<int, int>, std::vector<const ReidSample*>> by_round;  // (group, camera)
  for (const ReidSample& s : samples) by_round[{s.identity / 10, s.camera}].push_back(&s);
  std::vector<RoundGallery> rounds;
  for (auto& [key, crops] : by_round) {
    RoundGallery r;
    r.crops = std::move(crops);
    std::stable_sort(r.crops.begin(), r.crops.end(),
                     [](const ReidSample* a, const ReidSample* b) { return a->frame < b->frame; });
    r.middle = r.crops[r.crops.size() / 2]->frame;
    for (const ReidSample* s : r.crops) {
      if (s->frame >= r.middle) continue;
      auto [it, inserted] = r.gallery.try_emplace(s->identity, Eigen::VectorXf::Zero(s->feature.size()), 0);
      if (it->second.second >= gallery_crops) continue;
      it->second.first += Normalised(s->feature);
      ++it->second.second;
    }
    rounds.push_back(std::move(r));
  }
  return rounds;
}

}  // namespace

double CosineDistance(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  const double na = a.norm();
  const double nb = b.norm();
  if (!(na > 0.0) || !(nb > 0.0)) return 1.0;
  return 1.0 - static_cast<double>(a.dot(b)) / (na * nb);
}

ReidScores EvaluateCrossCamera(const std::vector<ReidSample>& queries, const std::vector<ReidSample>& gallery) {
  std::vector<Eigen::VectorXf> g(gallery.size());
  for (size_t j = 0; j < gallery.size(); ++j) g[j] = Normalised(gallery[j].feature);
  ReidScores sums;
  std::vector<std::pair<double, size_t>> order;
  std::vector<char> matches;
  for (const ReidSample& q : queries) {
    const Eigen::VectorXf qf = Normalised(q.feature);
    order.clear();
    for (size_t j = 0; j < gallery.size(); ++j) {
      if (gallery[j].identity == q.identity && gallery[j].camera == q.camera) continue;
      order.emplace_back(1.0 - static_cast<double>(qf.dot(g[j])), j);
    }
    std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    matches.clear();
    for (const auto& [distance, j] : order) matches.push_back(gallery[j].identity == q.identity ? 1 : 0);
    AddRanking(matches, &sums);
  }
  return Means(sums);
}

ReidScores EvaluateWithinRound(const std::vector<ReidSample>& samples, int gallery_crops) {
  ReidScores sums;
  for (const RoundGallery& round : SplitRounds(samples, gallery_crops)) {
    if (round.gallery.size() < 2) continue;
    std::vector<int> ids;
    std::vector<Eigen::VectorXf> means;
    for (const auto& [identity, sum] : round.gallery) {
      ids.push_back(identity);
      means.push_back(Normalised(sum.first));
    }
    std::vector<std::pair<double, size_t>> order;
    std::vector<char> matches;
    for (const ReidSample* s : round.crops) {
      if (s->frame < round.middle || round.gallery.count(s->identity) == 0) continue;
      const Eigen::VectorXf qf = Normalised(s->feature);
      order.clear();
      for (size_t j = 0; j < means.size(); ++j) order.emplace_back(1.0 - static_cast<double>(qf.dot(means[j])), j);
      std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      matches.clear();
      for (const auto& [distance, j] : order) matches.push_back(ids[j] == s->identity ? 1 : 0);
      AddRanking(matches, &sums);
    }
  }
  return Means(sums);
}

ReidDistances WithinRoundDistances(const std::vector<ReidSample>& samples, int gallery_crops) {
  ReidDistances out;
  for (const RoundGallery& round : SplitRounds(samples, gallery_crops)) {
    for (const ReidSample* s : round.crops) {
      if (s->frame < round.middle) continue;
      const Eigen::VectorXf qf = Normalised(s->feature);
      // the mean over a gallery of 1 - q.g is 1 - q.(sum of g) / n, with unit q and g
      for (const auto& [identity, sum] : round.gallery) {
        const double d = 1.0 - static_cast<double>(qf.dot(sum.first)) / sum.second;
        (identity == s->identity ? out.same : out.different).push_back(d);
      }
    }
  }
  return out;
}

}  // namespace tgrsim::metrics
