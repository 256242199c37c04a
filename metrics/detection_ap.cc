#include "metrics/detection_ap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

#include "common/input_error.h"

namespace tgrsim::metrics {
namespace {

using Key = std::pair<long, int>;  // (image id, category id)

// np.linspace(start, stop, num): i * ((stop - start) / (num - 1)) + start, the last value exactly stop.
std::vector<double> Linspace(double start, double stop, int num) {
  std::vector<double> values(static_cast<size_t>(num));
  const double step = (stop - start) / (num - 1);
  for (int i = 0; i < num; ++i) values[static_cast<size_t>(i)] = i * step + start;
  values.back() = stop;
  return values;
}

// Indices of `detections` sorted by descending score, ties in their given order (np.argsort of
// -score, kind mergesort).
std::vector<size_t> ByScore(const std::vector<ApDetection>& all, const std::vector<size_t>& indices) {
  std::vector<size_t> sorted = indices;
  std::stable_sort(sorted.begin(), sorted.end(), [&](size_t a, size_t b) { return all[a].score > all[b].score; });
  return sorted;
}

// COCOeval.evaluateImg for one image and category (area range and max detections fixed).
struct ImageEvaluation {
  std::vector<double> scores;              // detections kept, by score
  std::vector<std::vector<char>> matched;  // [threshold][detection]
  std::vector<std::vector<char>> ignored;  // [threshold][detection]
  long positives{0};                       // truths not ignored
};

ImageEvaluation EvaluateImage(const std::vector<ApTruth>& truths, const std::vector<size_t>& truth_indices,
                              const std::vector<ApDetection>& detections, const std::vector<size_t>& detection_indices,
                              const std::vector<double>& thresholds, const CocoApParams& params) {
  // truths: the ignored ones last (stable)
  std::vector<size_t> gt = truth_indices;
  auto is_ignored = [&](size_t g) {
    const ApTruth& t = truths[g];
    return t.crowd || t.area < params.min_area || t.area > params.max_area;
  };
  std::stable_sort(gt.begin(), gt.end(), [&](size_t a, size_t b) { return !is_ignored(a) && is_ignored(b); });
  std::vector<size_t> dt = ByScore(detections, detection_indices);
  if (dt.size() > static_cast<size_t>(params.max_detections)) dt.resize(static_cast<size_t>(params.max_detections));

  const size_t g_count = gt.size();
  const size_t d_count = dt.size();
  std::vector<char> gt_ignored(g_count);
  ImageEvaluation e;
  for (size_t g = 0; g < g_count; ++g) {
    gt_ignored[g] = is_ignored(gt[g]) ? 1 : 0;
    if (!gt_ignored[g]) ++e.positives;
  }
  std::vector<double> iou(d_count * g_count);
  for (size_t d = 0; d < d_count; ++d) {
    for (size_t g = 0; g < g_count; ++g) {
      iou[d * g_count + g] = CocoIou(detections[dt[d]].box, truths[gt[g]].box, truths[gt[g]].crowd);
    }
  }
  for (size_t d = 0; d < d_count; ++d) e.scores.push_back(detections[dt[d]].score);
  e.matched.assign(thresholds.size(), std::vector<char>(d_count, 0));
  e.ignored.assign(thresholds.size(), std::vector<char>(d_count, 0));
  for (size_t t = 0; t < thresholds.size(); ++t) {
    std::vector<char> gt_taken(g_count, 0);
    for (size_t d = 0; d < d_count; ++d) {
      double best = std::min(thresholds[t], 1.0 - 1e-10);
      long m = -1;
      for (size_t g = 0; g < g_count; ++g) {
        if (gt_taken[g] && !truths[gt[g]].crowd) continue;  // a non-crowd box is matched once
        // matched a real box already and the rest are ignored ones: stop
        if (m > -1 && !gt_ignored[static_cast<size_t>(m)] && gt_ignored[g]) break;
        if (iou[d * g_count + g] < best) continue;
        best = iou[d * g_count + g];
        m = static_cast<long>(g);
      }
      if (m == -1) continue;
      e.ignored[t][d] = gt_ignored[static_cast<size_t>(m)];
      e.matched[t][d] = 1;
      gt_taken[static_cast<size_t>(m)] = 1;
    }
    // an unmatched detection outside the area range is ignored
    for (size_t d = 0; d < d_count; ++d) {
      const CocoBox& b = detections[dt[d]].box;
      const double area = b.width * b.height;
      if (!e.matched[t][d] && (area < params.min_area || area > params.max_area)) e.ignored[t][d] = 1;
    }
  }
  return e;
}

}  // namespace

void CocoApParams::ValidateOrThrow() const {
  if (max_detections < 1) throw InputError("max_detections must be at least 1, got " + std::to_string(max_detections));
  if (!(min_area >= 0.0 && max_area > min_area)) {
    throw InputError("the area range must satisfy 0 <= min < max, got [" + ShortestText(min_area) + ", " +
                     ShortestText(max_area) + "]");
  }
}

double CocoIou(const CocoBox& d, const CocoBox& g, bool crowd) {
  // bbIou's order of operations
  const double ga = g.width * g.height;
  const double da = d.width * d.height;
  const double w = std::fmin(d.width + d.x, g.width + g.x) - std::fmax(d.x, g.x);
  if (w <= 0) return 0.0;
  const double h = std::fmin(d.height + d.y, g.height + g.y) - std::fmax(d.y, g.y);
  if (h <= 0) return 0.0;
  const double i = w * h;
  const double u = crowd ? da : da + ga - i;
  return i / u;
}

std::vector<CocoApResult> EvaluateCocoAp(const std::vector<long>& image_ids, const std::vector<int>& category_ids,
                                         const std::vector<ApTruth>& truths, const std::vector<ApDetection>& detections,
                                         const CocoApParams& params) {
  params.ValidateOrThrow();
  const std::vector<double> thresholds = Linspace(0.5, 0.95, 10);
  const std::vector<double> recall_points = Linspace(0.0, 1.0, 101);
  std::vector<long> images = image_ids;
  std::sort(images.begin(), images.end());
  images.erase(std::unique(images.begin(), images.end()), images.end());

  std::map<Key, std::vector<size_t>> truths_of;
  std::map<Key, std::vector<size_t>> detections_of;
  for (size_t i = 0; i < truths.size(); ++i) truths_of[{truths[i].image_id, truths[i].category_id}].push_back(i);
  for (size_t i = 0; i < detections.size(); ++i) {
    detections_of[{detections[i].image_id, detections[i].category_id}].push_back(i);
  }
  const std::vector<size_t> none;

  std::vector<CocoApResult> results;
  for (const int category : category_ids) {
    CocoApResult result;
    result.category_id = category;
    // COCOeval.accumulate: every image's kept detections, merged by score (stable, image order)
    std::vector<double> scores;
    std::vector<std::vector<char>> matched(thresholds.size());
    std::vector<std::vector<char>> ignored(thresholds.size());
    bool any = false;
    for (const long image : images) {
      const auto t = truths_of.find({image, category});
      const auto d = detections_of.find({image, category});
      if (t == truths_of.end() && d == detections_of.end()) continue;  // COCOeval's None
      any = true;
      const ImageEvaluation e = EvaluateImage(truths, t == truths_of.end() ? none : t->second, detections,
                                              d == detections_of.end() ? none : d->second, thresholds, params);
      result.positives += e.positives;
      scores.insert(scores.end(), e.scores.begin(), e.scores.end());
      for (size_t k = 0; k < thresholds.size(); ++k) {
        matched[k].insert(matched[k].end(), e.matched[k].begin(), e.matched[k].end());
        ignored[k].insert(ignored[k].end(), e.ignored[k].begin(), e.ignored[k].end());
      }
    }
    result.detections = static_cast<long>(scores.size());
    if (!any || result.positives == 0) {
      results.push_back(result);
      continue;
    }
    result.defined = true;
    std::vector<size_t> order(scores.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] > scores[b]; });
    const double eps = std::numeric_limits<double>::epsilon();  // np.spacing(1)
    double ap_sum = 0.0;
    double recall_sum = 0.0;
    for (size_t k = 0; k < thresholds.size(); ++k) {
      const size_t n = order.size();
      std::vector<double> recall(n);
      std::vector<double> precision(n);
      double tp = 0.0;
      double fp = 0.0;
      for (size_t j = 0; j < n; ++j) {
        const size_t i = order[j];
        if (!ignored[k][i]) (matched[k][i] ? tp : fp) += 1.0;
        recall[j] = tp / static_cast<double>(result.positives);
        precision[j] = tp / (fp + tp + eps);
      }
      recall_sum += n > 0 ? recall.back() : 0.0;
      for (size_t j = n; j-- > 1;) precision[j - 1] = std::max(precision[j - 1], precision[j]);
      double q_sum = 0.0;
      for (const double r : recall_points) {
        const size_t j = static_cast<size_t>(std::lower_bound(recall.begin(), recall.end(), r) - recall.begin());
        if (j >= n) break;  // this recall and every higher one: precision 0
        q_sum += precision[j];
      }
      const double ap_k = q_sum / static_cast<double>(recall_points.size());
      ap_sum += ap_k;
      if (k == 0) result.ap50 = ap_k;
      if (k == 5) result.ap75 = ap_k;
    }
    result.ap = ap_sum / static_cast<double>(thresholds.size());
    result.recall = recall_sum / static_cast<double>(thresholds.size());
    results.push_back(result);
  }
  return results;
}

std::vector<char> FoundTruths(const std::vector<ApTruth>& truths, const std::vector<ApDetection>& detections,
                              double iou_threshold, double min_score) {
  std::map<Key, std::vector<size_t>> truths_of;
  std::map<Key, std::vector<size_t>> detections_of;
  for (size_t i = 0; i < truths.size(); ++i) truths_of[{truths[i].image_id, truths[i].category_id}].push_back(i);
  for (size_t i = 0; i < detections.size(); ++i) {
    if (detections[i].score >= min_score) detections_of[{detections[i].image_id, detections[i].category_id}].push_back(i);
  }
  std::vector<char> found(truths.size(), 0);
  for (const auto& [key, dt_indices] : detections_of) {
    const auto t = truths_of.find(key);
    if (t == truths_of.end()) continue;
    for (const size_t d : ByScore(detections, dt_indices)) {
      double best = std::min(iou_threshold, 1.0 - 1e-10);
      long m = -1;
      for (const size_t g : t->second) {
        if (found[g]) continue;
        const double iou = CocoIou(detections[d].box, truths[g].box, false);
        if (iou < best) continue;
        best = iou;
        m = static_cast<long>(g);
      }
      if (m >= 0) found[static_cast<size_t>(m)] = 1;
    }
  }
  return found;
}

}  // namespace tgrsim::metrics
