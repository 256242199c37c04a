#include "search/sampler.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/name_table.h"

namespace tgrsim::search {
namespace {

using nlohmann::json;

// Halton's sequence with a Cranley-Patterson rotation drawn from the seed: the low-discrepancy
// points of index 1, 2, ... shifted by one random offset per parameter (modulo 1).
class HaltonSampler : public Sampler {
 public:
  explicit HaltonSampler(const SamplerContext& context) : dims_(context.choices.size()) {
    Rng rng(context.seed);
    for (size_t d = 0; d < dims_; ++d) shift_.push_back(rng.Uniform());
    int candidate = 2;
    while (bases_.size() < dims_) {
      bool prime = true;
      for (int b : bases_) prime = prime && candidate % b != 0;
      if (prime) bases_.push_back(candidate);
      ++candidate;
    }
  }
  std::vector<Point> Draw(int count) override {
    std::vector<Point> points;
    for (int k = 0; k < count; ++k, ++index_) {
      Point p(dims_);
      for (size_t d = 0; d < dims_; ++d) {
        double f = 1.0;
        double r = 0.0;
        for (uint64_t i = index_; i > 0; i /= static_cast<uint64_t>(bases_[d])) {
          f /= bases_[d];
          r += f * static_cast<double>(i % static_cast<uint64_t>(bases_[d]));
        }
        p[d] = std::fmod(r + shift_[d], 1.0);
      }
      points.push_back(p);
    }
    return points;
  }
  void Learn(const std::vector<Point>&, const std::vector<double>&) override {}
  std::string SaveState() const override { return json{{"index", index_}}.dump(); }
  void LoadState(const std::string& text) override { index_ = json::parse(text).at("index").get<uint64_t>(); }

 private:
  size_t dims_;
  std::vector<int> bases_;
  std::vector<double> shift_;
  uint64_t index_{1};
};

// Independent uniform draws: the baseline.
class RandomSampler : public Sampler {
 public:
  explicit RandomSampler(const SamplerContext& context) : dims_(context.choices.size()), rng_(context.seed) {}
  std::vector<Point> Draw(int count) override {
    std::vector<Point> points(static_cast<size_t>(count), Point(dims_));
    for (Point& p : points) {
      for (double& u : p) u = rng_.Uniform();
    }
    return points;
  }
  void Learn(const std::vector<Point>&, const std::vector<double>&) override {}
  std::string SaveState() const override { return json{{"rng", rng_.Save()}}.dump(); }
  void LoadState(const std::string& text) override { rng_.Load(json::parse(text).at("rng").get<std::string>()); }

 private:
  size_t dims_;
  Rng rng_;
};

// The cross-entropy method: the first round uniform; after each round, the worst share of it
// (lowest ranking, ties at its quantile and every failure included) refits the sampling distribution
// (a fifth of each later round still uniform), a normal truncated to [0, 1) per numeric
// parameter and a categorical one per choice, smoothed with the previous fit; repeat.
class CrossEntropySampler : public Sampler {
 public:
  static constexpr double kSmoothing = 0.7;  // weight of the new fit
  static constexpr double kMinStd = 0.05;    // in the unit cube: keeps exploring
  static constexpr double kMinShare = 0.05;  // of a choice's value, before normalising
  // after the first round, this share of each round's points is drawn uniformly (a defensive
  // mixture): failures of a tracker come in separate, noisy pockets, and a fit that found one
  // pocket would otherwise never see the others
  static constexpr double kUniformShare = 0.2;

  explicit CrossEntropySampler(const SamplerContext& context)
      : choices_(context.choices), elite_share_(context.elite_share), rng_(context.seed) {
    for (int values : choices_) {
      mean_.push_back(0.5);
      std_.push_back(1.0 / std::sqrt(12.0));  // the uniform's
      probabilities_.push_back(std::vector<double>(static_cast<size_t>(values), values > 0 ? 1.0 / values : 0.0));
    }
  }
  std::vector<Point> Draw(int count) override {
    std::vector<Point> points;
    for (int k = 0; k < count; ++k) {
      Point p(choices_.size());
      const bool uniform = !fitted_ || rng_.Uniform() < kUniformShare;
      for (size_t d = 0; d < choices_.size(); ++d) p[d] = uniform ? rng_.Uniform() : DrawOne(d);
      points.push_back(p);
    }
    return points;
  }
  void Learn(const std::vector<Point>& points, const std::vector<double>& ranking) override {
    if (points.empty()) return;
    std::vector<size_t> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ranking[a] < ranking[b]; });
    // the elite: every point ranked at or below the elite share's quantile (ties included: runs
    // that passed by the same saturated margin are equally good, and none of them is the fit
    // alone), and every failure (ranking < 0) once there are more than the quantile holds: as in
    // cross-entropy for rare events, the level stops at the failure threshold, and the fit then
    // covers the failures found rather than the few with the lowest margins
    size_t elite = std::clamp<size_t>(static_cast<size_t>(std::ceil(elite_share_ * points.size())), 1, points.size());
    const double threshold = std::max(ranking[order[elite - 1]], -0.0);
    while (elite < points.size() && (ranking[order[elite]] <= threshold || ranking[order[elite]] < 0.0)) ++elite;
    for (size_t d = 0; d < choices_.size(); ++d) {
      if (choices_[d] > 0) {
        std::vector<double> counts(static_cast<size_t>(choices_[d]), 0.0);
        for (size_t k = 0; k < elite; ++k) counts[ValueIndex(points[order[k]][d], choices_[d])] += 1.0 / elite;
        double total = 0.0;
        for (size_t v = 0; v < counts.size(); ++v) {
          double& p = probabilities_[d][v];
          p = std::max(kMinShare, kSmoothing * counts[v] + (1.0 - kSmoothing) * p);
          total += p;
        }
        for (double& p : probabilities_[d]) p /= total;
        continue;
      }
      double mean = 0.0;
      for (size_t k = 0; k < elite; ++k) mean += points[order[k]][d] / elite;
      double variance = 0.0;
      for (size_t k = 0; k < elite; ++k) variance += std::pow(points[order[k]][d] - mean, 2) / elite;
      mean_[d] = kSmoothing * mean + (1.0 - kSmoothing) * mean_[d];
      std_[d] = std::max(kMinStd, kSmoothing * std::sqrt(variance) + (1.0 - kSmoothing) * std_[d]);
    }
    fitted_ = true;
  }
  std::string SaveState() const override {
    return json{{"fitted", fitted_}, {"mean", mean_}, {"std", std_}, {"probabilities", probabilities_}, {"rng", rng_.Save()}}
        .dump();
  }
  void LoadState(const std::string& text) override {
    const json state = json::parse(text);
    const auto mean = state.at("mean").get<std::vector<double>>();
    const auto deviation = state.at("std").get<std::vector<double>>();
    const auto probabilities = state.at("probabilities").get<std::vector<std::vector<double>>>();
    if (mean.size() != choices_.size() || deviation.size() != choices_.size() || probabilities.size() != choices_.size()) {
      throw InputError("cross_entropy state: it has " + std::to_string(mean.size()) + " parameters, the space " +
                       std::to_string(choices_.size()));
    }
    rng_.Load(state.at("rng").get<std::string>());
    fitted_ = state.at("fitted").get<bool>();
    mean_ = mean;
    std_ = deviation;
    probabilities_ = probabilities;
  }

 private:
  static size_t ValueIndex(double u, int values) {
    return static_cast<size_t>(std::clamp(static_cast<int>(std::floor(u * values)), 0, values - 1));
  }
  double DrawOne(size_t d) {
    if (choices_[d] > 0) {
      // the value's middle in the unit cube, so that the value maps back to itself
      double r = rng_.Uniform();
      size_t v = 0;
      while (v + 1 < probabilities_[d].size() && r >= probabilities_[d][v]) r -= probabilities_[d][v++];
      return (v + 0.5) / choices_[d];
    }
    for (int attempt = 0; attempt < 64; ++attempt) {
      const double u = mean_[d] + std_[d] * rng_.Normal();
      if (u >= 0.0 && u < 1.0) return u;
    }
    return std::clamp(mean_[d], 0.0, std::nextafter(1.0, 0.0));
  }

  std::vector<int> choices_;
  double elite_share_;
  Rng rng_;
  bool fitted_{false};
  std::vector<double> mean_;
  std::vector<double> std_;
  std::vector<std::vector<double>> probabilities_;
};

uint64_t SplitMix(uint64_t& x) {
  uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

uint64_t RotateLeft(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

Rng::Rng(uint64_t seed) {
  for (uint64_t& s : state_) s = SplitMix(seed);
}

// xoshiro256** (Blackman and Vigna)
uint64_t Rng::Next() {
  const uint64_t result = RotateLeft(state_[1] * 5, 7) * 9;
  const uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = RotateLeft(state_[3], 45);
  return result;
}

double Rng::Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

double Rng::Normal() {
  const double u1 = 1.0 - Uniform();  // (0, 1]
  const double u2 = Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

std::string Rng::Save() const {
  char text[80];
  std::snprintf(text, sizeof(text), "%016" PRIx64 "%016" PRIx64 "%016" PRIx64 "%016" PRIx64, state_[0], state_[1], state_[2],
                state_[3]);
  return text;
}

void Rng::Load(const std::string& text) {
  if (text.size() != 64 || text.find_first_not_of("0123456789abcdef") != std::string::npos) {
    throw InputError("a generator state must be 64 hex digits, got '" + text + "'");
  }
  for (int k = 0; k < 4; ++k) state_[k] = std::stoull(text.substr(static_cast<size_t>(16 * k), 16), nullptr, 16);
}

const std::vector<SamplerEntry>& RegisteredSamplers() {
  static const std::vector<SamplerEntry> kSamplers = {
      {"halton", "Halton's low-discrepancy sequence, randomly shifted by the seed: even coverage",
       [](const SamplerContext& c) { return std::make_unique<HaltonSampler>(c); }},
      {"cross_entropy", "rounds: sample, keep the worst share by margin, refit the distribution, repeat",
       [](const SamplerContext& c) { return std::make_unique<CrossEntropySampler>(c); }},
      {"random", "independent uniform draws: the baseline",
       [](const SamplerContext& c) { return std::make_unique<RandomSampler>(c); }},
  };
  return kSamplers;
}

std::vector<std::string> SamplerNames() {
  std::vector<std::string> names;
  for (const SamplerEntry& e : RegisteredSamplers()) names.push_back(e.name);
  return names;
}

std::unique_ptr<Sampler> MakeSampler(const std::string& name, const SamplerContext& context) {
  for (const SamplerEntry& e : RegisteredSamplers()) {
    if (e.name == name) return e.make(context);
  }
  throw InputError("--sampler must be " + JoinChoices(SamplerNames()) + ", got '" + name + "'");
}

}  // namespace tgrsim::search
