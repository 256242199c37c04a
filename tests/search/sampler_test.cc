#include "search/sampler.h"

#include <cmath>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/input_error.h"

namespace tgrsim::search {
namespace sampler_test {

using ::testing::HasSubstr;

SamplerContext Numeric(int dims, uint64_t seed) {
  SamplerContext c;
  c.choices.assign(static_cast<size_t>(dims), 0);
  c.seed = seed;
  return c;
}

// Distance between a and b on the circle of circumference 1 (values modulo 1).
double CircularGap(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 1.0);
  return std::min(d, 1.0 - d);
}

// The ranking of the concentration tests: distance to (0.2, 0.8), lower is better.
double DistanceToTarget(const Point& p) { return std::hypot(p[0] - 0.2, p[1] - 0.8); }

std::vector<double> RankingOf(const std::vector<Point>& points) {
  std::vector<double> ranking;
  for (const Point& p : points) ranking.push_back(DistanceToTarget(p));
  return ranking;
}

// The points of the last of `rounds` rounds of `size`, each learnt from with RankingOf.
std::vector<Point> LastRound(Sampler& sampler, int rounds, int size) {
  std::vector<Point> points;
  for (int r = 0; r < rounds; ++r) {
    points = sampler.Draw(size);
    if (r + 1 < rounds) sampler.Learn(points, RankingOf(points));
  }
  return points;
}

Point MeanOf(const std::vector<Point>& points) {
  Point mean(points.front().size(), 0.0);
  for (const Point& p : points) {
    for (size_t d = 0; d < p.size(); ++d) mean[d] += p[d] / static_cast<double>(points.size());
  }
  return mean;
}

TEST(RngTest, IsDeterministicForASeed) {
  Rng a(7);
  Rng b(7);
  for (int k = 0; k < 100; ++k) ASSERT_EQ(a.Uniform(), b.Uniform()) << k;
  for (int k = 0; k < 100; ++k) ASSERT_EQ(a.Normal(), b.Normal()) << k;
}

TEST(RngTest, AnotherSeedGivesAnotherStream) {
  Rng a(7);
  Rng b(8);
  int same = 0;
  for (int k = 0; k < 100; ++k) same += a.Uniform() == b.Uniform() ? 1 : 0;
  EXPECT_EQ(same, 0);
}

TEST(RngTest, SaveAndLoadContinueTheSameStream) {
  Rng a(42);
  for (int k = 0; k < 17; ++k) a.Uniform();
  const std::string state = a.Save();
  EXPECT_EQ(state.size(), 64u);
  std::vector<double> next;
  for (int k = 0; k < 20; ++k) next.push_back(a.Uniform());
  Rng b(999);
  b.Load(state);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(b.Uniform(), next[static_cast<size_t>(k)]) << k;
  EXPECT_EQ(a.Save(), b.Save());
}

TEST(RngTest, LoadRefusesAStateThatIsNot64HexDigits) {
  Rng a(1);
  EXPECT_THROW(a.Load("1234"), InputError);
  EXPECT_THROW(a.Load(std::string(64, 'g')), InputError);
  try {
    a.Load("xyz");
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("'xyz'"));
  }
}

TEST(RngTest, UniformLiesInTheUnitIntervalAndNormalIsStandard) {
  Rng rng(3);
  double sum = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double u = rng.Uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 20000, 0.5, 0.01);  // standard error 0.002
  double mean = 0.0;
  double square = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double z = rng.Normal();
    mean += z / 20000;
    square += z * z / 20000;
  }
  EXPECT_NEAR(mean, 0.0, 0.03);    // standard error 0.007
  EXPECT_NEAR(square, 1.0, 0.05);  // standard error 0.01
}

TEST(HaltonTest, PointsAreTheVanDerCorputValuesShiftedModuloOne) {
  const auto sampler = MakeSampler("halton", Numeric(2, 5));
  const std::vector<Point> points = sampler->Draw(4);
  ASSERT_EQ(points.size(), 4u);
  // van der Corput in base 2 and base 3, indices 1..4
  const double base2[] = {1.0 / 2, 1.0 / 4, 3.0 / 4, 1.0 / 8};
  const double base3[] = {1.0 / 3, 2.0 / 3, 1.0 / 9, 4.0 / 9};
  // the shift, recovered from the first point
  const double shift0 = std::fmod(points[0][0] - base2[0] + 1.0, 1.0);
  const double shift1 = std::fmod(points[0][1] - base3[0] + 1.0, 1.0);
  for (size_t k = 1; k < 4; ++k) {
    ASSERT_EQ(points[k].size(), 2u);
    EXPECT_LT(CircularGap(points[k][0], base2[k] + shift0), 1e-12) << k;
    EXPECT_LT(CircularGap(points[k][1], base3[k] + shift1), 1e-12) << k;
  }
}

TEST(HaltonTest, ADrawContinuesTheSequenceOfTheLastDraw) {
  const auto one = MakeSampler("halton", Numeric(3, 9));
  const auto two = MakeSampler("halton", Numeric(3, 9));
  const std::vector<Point> all = one->Draw(6);
  std::vector<Point> parts = two->Draw(2);
  for (const Point& p : two->Draw(4)) parts.push_back(p);
  EXPECT_EQ(parts, all);
}

TEST(HaltonTest, TheThirdDimensionUsesBaseFive) {
  const auto sampler = MakeSampler("halton", Numeric(3, 11));
  const std::vector<Point> points = sampler->Draw(3);
  // base 5: 1/5, 2/5, 3/5: consecutive points differ by 1/5 modulo 1
  EXPECT_LT(CircularGap(points[1][2] - points[0][2], 0.2), 1e-12);
  EXPECT_LT(CircularGap(points[2][2] - points[1][2], 0.2), 1e-12);
}

TEST(SamplerTest, EverySamplerIsDeterministicForASeedAndDiffersForAnother) {
  for (const std::string& name : SamplerNames()) {
    SCOPED_TRACE(name);
    const auto a = MakeSampler(name, Numeric(2, 3));
    const auto b = MakeSampler(name, Numeric(2, 3));
    const auto c = MakeSampler(name, Numeric(2, 4));
    for (int round = 0; round < 3; ++round) {
      const std::vector<Point> pa = a->Draw(10);
      const std::vector<Point> pb = b->Draw(10);
      const std::vector<Point> pc = c->Draw(10);
      EXPECT_EQ(pa, pb) << "round " << round;
      EXPECT_NE(pa, pc) << "round " << round;
      a->Learn(pa, RankingOf(pa));
      b->Learn(pb, RankingOf(pb));
      c->Learn(pc, RankingOf(pc));
    }
  }
}

TEST(SamplerTest, ASamplerRestoredFromASavedStateDrawsTheSameNextPoints) {
  for (const std::string& name : SamplerNames()) {
    SCOPED_TRACE(name);
    const SamplerContext context = Numeric(2, 17);
    const auto original = MakeSampler(name, context);
    for (int round = 0; round < 2; ++round) {
      const std::vector<Point> points = original->Draw(10);
      original->Learn(points, RankingOf(points));
    }
    const std::string state = original->SaveState();
    const std::vector<Point> next = original->Draw(10);
    // a new sampler for the same space (as a resumed search makes it), then the state
    const auto restored = MakeSampler(name, context);
    restored->LoadState(state);
    EXPECT_EQ(restored->Draw(10), next);
    EXPECT_EQ(restored->SaveState(), original->SaveState());
  }
}

TEST(SamplerTest, EveryPointLiesInTheUnitCube) {
  // rankings that pull toward a corner, so that cross_entropy's normals reach past the edges
  for (const std::string& name : SamplerNames()) {
    SCOPED_TRACE(name);
    SamplerContext context = Numeric(3, 23);
    context.choices[2] = 4;
    const auto sampler = MakeSampler(name, context);
    for (int round = 0; round < 6; ++round) {
      const std::vector<Point> points = sampler->Draw(30);
      ASSERT_EQ(points.size(), 30u);
      std::vector<double> ranking;
      for (const Point& p : points) {
        ASSERT_EQ(p.size(), 3u);
        for (double u : p) {
          ASSERT_GE(u, 0.0);
          ASSERT_LT(u, 1.0);
        }
        ranking.push_back(p[0] + (1.0 - p[1]) + p[2]);  // best at (0, 1, 0)
      }
      sampler->Learn(points, ranking);
    }
  }
}

TEST(CrossEntropyTest, ConcentratesOnThePointsItRanksFirst) {
  // 5 rounds of 20; ranking: distance to (0.2, 0.8). Over several seeds, cross_entropy's last
  // round is centred near the target, random's (centred near (0.5, 0.5), 0.42 away) is not.
  double ce_spread = 0.0;
  double random_spread = 0.0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const auto ce = MakeSampler("cross_entropy", Numeric(2, seed));
    const auto random = MakeSampler("random", Numeric(2, seed));
    const std::vector<Point> ce_last = LastRound(*ce, 5, 20);
    const std::vector<Point> random_last = LastRound(*random, 5, 20);
    EXPECT_LT(DistanceToTarget(MeanOf(ce_last)), 0.1);
    EXPECT_GT(DistanceToTarget(MeanOf(random_last)), 0.15);
    for (const Point& p : ce_last) ce_spread += DistanceToTarget(p) / 100.0;
    for (const Point& p : random_last) random_spread += DistanceToTarget(p) / 100.0;
  }
  // the points themselves, on average: near the target against about half the square away
  EXPECT_LT(ce_spread, 0.15);
  EXPECT_GT(random_spread, 0.3);
}

TEST(CrossEntropyTest, AChoiceConcentratesOnTheValueRankedFirst) {
  // dimension 1 is a choice of 3 values; the ranking favours value 2 (u in [2/3, 1))
  SamplerContext context = Numeric(2, 13);
  context.choices[1] = 3;
  const auto sampler = MakeSampler("cross_entropy", context);
  auto rank = [](const std::vector<Point>& points) {
    std::vector<double> ranking;
    for (const Point& p : points) ranking.push_back((p[1] >= 2.0 / 3.0 ? 0.0 : 1.0) + 0.1 * p[0]);
    return ranking;
  };
  std::vector<Point> points;
  for (int round = 0; round < 5; ++round) {
    points = sampler->Draw(20);
    if (round < 4) sampler->Learn(points, rank(points));
  }
  int favoured = 0;
  int fitted = 0;
  for (const Point& p : points) {
    // a fitted choice is drawn at its value's middle (1/6, 1/2 or 5/6); a fifth of the round, on
    // average, is the defensive mixture's uniform draws
    const double v = p[1] * 3.0 - 0.5;
    fitted += std::abs(v - std::round(v)) < 1e-12 ? 1 : 0;
    favoured += p[1] >= 2.0 / 3.0 ? 1 : 0;
  }
  EXPECT_GE(fitted, 10);
  EXPECT_GT(favoured, 10);  // more than half of the round
}

TEST(CrossEntropyTest, LoadStateRefusesAStateOfAnotherSpace) {
  const auto two = MakeSampler("cross_entropy", Numeric(2, 1));
  const auto three = MakeSampler("cross_entropy", Numeric(3, 1));
  EXPECT_THROW(three->LoadState(two->SaveState()), InputError);
}

TEST(SamplerTest, MakeSamplerOfAnUnknownNameThrowsNamingIt) {
  try {
    MakeSampler("annealing", Numeric(2, 1));
    FAIL() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("'annealing'"));
    EXPECT_THAT(error.what(), HasSubstr("halton"));
    EXPECT_THAT(error.what(), HasSubstr("cross_entropy"));
    EXPECT_THAT(error.what(), HasSubstr("random"));
  }
}

TEST(SamplerTest, TheRegisteredSamplersAreHaltonCrossEntropyAndRandom) {
  EXPECT_EQ(SamplerNames(), (std::vector<std::string>{"halton", "cross_entropy", "random"}));
}

}  // namespace sampler_test
}  // namespace tgrsim::search
