#pragma once

// Samplers of a search space's unit cube (docs/search.md): each draws the points of a round and,
// if it adapts, learns from the round's results before drawing the next. Every draw comes from the
// sampler's own seeded generator, whose state is saved between rounds with the rest of its state,
// so that a search killed between rounds resumes where it stopped and gives the same points.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace tgrsim::search {

using Point = std::vector<double>;  // one u in [0, 1) per parameter

// The space as a sampler sees it.
struct SamplerContext {
  std::vector<int> choices;  // per parameter: 0 for a numeric one, the number of values of a choice
  uint64_t seed{1};
  double elite_share{0.2};  // cross_entropy: the share of a round it refits to (the worst by margin)
};

class Sampler {
 public:
  virtual ~Sampler() = default;
  // The next `count` points.
  virtual std::vector<Point> Draw(int count) = 0;
  // A finished round: its points and their ranking (lower: nearer to a failure, or further past
  // one; docs/search.md says how a run whose premise failed is ranked).
  virtual void Learn(const std::vector<Point>& points, const std::vector<double>& ranking) = 0;
  // The whole state (the generator's included) as JSON text, and back.
  virtual std::string SaveState() const = 0;
  virtual void LoadState(const std::string& json) = 0;
};

// The registered samplers, like the trackers: a name, what it does, how to make one.
struct SamplerEntry {
  std::string name;
  std::string help;
  std::function<std::unique_ptr<Sampler>(const SamplerContext&)> make;
};
const std::vector<SamplerEntry>& RegisteredSamplers();
std::vector<std::string> SamplerNames();
// Throws InputError naming an unknown sampler and the known ones.
std::unique_ptr<Sampler> MakeSampler(const std::string& name, const SamplerContext& context);

// A seeded generator whose draws do not depend on the standard library's distributions.
class Rng {
 public:
  explicit Rng(uint64_t seed);
  double Uniform();  // [0, 1), 53 bits
  double Normal();   // standard normal (Box-Muller)
  std::string Save() const;
  void Load(const std::string& text);

 private:
  uint64_t state_[4];
  uint64_t Next();
};

}  // namespace tgrsim::search
