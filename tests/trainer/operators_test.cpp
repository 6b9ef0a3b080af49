// Tests of roulette-wheel and tournament selection, one-point crossover and Gaussian and Cauchy mutation with fixed
// seeds.
#include "trainer/operators.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <vector>

namespace trainer {
namespace {

TEST(RouletteSelect, PicksInProportionToFitness) {
  std::mt19937_64 rng(42);
  const std::vector<double> fitness{1.0, 2.0, 3.0, 4.0};
  std::array<int, 4> counts{};
  const int draws = 20000;
  for (int i = 0; i < draws; ++i) ++counts.at(roulette_select(fitness, rng));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(counts[i] / static_cast<double>(draws), fitness[i] / 10.0, 0.015) << "index " << i;
  }
}

TEST(RouletteSelect, NeverPicksZeroOrNegativeFitness) {
  std::mt19937_64 rng(7);
  const std::vector<double> fitness{0.0, -5.0, 3.0, 0.0};
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(roulette_select(fitness, rng), 2u);
}

TEST(RouletteSelect, AllZeroIsUniform) {
  std::mt19937_64 rng(9);
  const std::vector<double> fitness(5, 0.0);
  std::array<int, 5> counts{};
  for (int i = 0; i < 10000; ++i) ++counts.at(roulette_select(fitness, rng));
  for (const int c : counts) EXPECT_NEAR(c / 10000.0, 0.2, 0.02);
}

TEST(RouletteSelect, SameSeedSamePicks) {
  const std::vector<double> fitness{5.0, 1.0, 9.0, 2.0, 7.0};
  std::mt19937_64 a(123);
  std::mt19937_64 b(123);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(roulette_select(fitness, a), roulette_select(fitness, b));
  EXPECT_THROW(roulette_select(std::vector<double>{}, a), std::invalid_argument);
}

Genome ramp(std::size_t n, double base) {
  Genome g;
  for (std::size_t i = 0; i < n; ++i) g.genes.push_back(base + static_cast<double>(i));
  return g;
}

TEST(TournamentSelect, PicksByRankWithTheTournamentsOdds) {
  // With replacement, the r-th worst of n wins a tournament of k with chance (r^k - (r-1)^k) / n^k.
  std::mt19937_64 rng(11);
  const std::vector<double> fitness{10.0, 40.0, 20.0, 30.0};  // ranks 1, 4, 2, 3
  const std::array<double, 4> expected{1.0 / 16, 7.0 / 16, 3.0 / 16, 5.0 / 16};
  std::array<int, 4> counts{};
  const int draws = 40000;
  for (int i = 0; i < draws; ++i) ++counts.at(tournament_select(fitness, 2, rng));
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_NEAR(counts[i] / static_cast<double>(draws), expected[i], 0.012) << "index " << i;
  }
}

TEST(TournamentSelect, SizeOneIsUniformAndScaleDoesNotMatter) {
  std::mt19937_64 rng(5);
  const std::vector<double> fitness{100.0, 1.0, 50.0};
  std::array<int, 3> counts{};
  for (int i = 0; i < 9000; ++i) ++counts.at(tournament_select(fitness, 1, rng));
  for (const int c : counts) EXPECT_NEAR(c / 9000.0, 1.0 / 3.0, 0.02);
  // Only ranks count: adding a constant to every fitness changes no pick.
  std::vector<double> shifted = fitness;
  for (double& f : shifted) f += 1000.0;
  std::mt19937_64 a(77);
  std::mt19937_64 b(77);
  for (int i = 0; i < 200; ++i) EXPECT_EQ(tournament_select(fitness, 3, a), tournament_select(shifted, 3, b));
}

TEST(TournamentSelect, RejectsAnEmptyPopulationAndSizeZero) {
  std::mt19937_64 rng(1);
  const std::vector<double> none;
  const std::vector<double> some{1.0, 2.0};
  EXPECT_THROW((void)tournament_select(none, 2, rng), std::invalid_argument);
  EXPECT_THROW((void)tournament_select(some, 0, rng), std::invalid_argument);
}

TEST(OnePointCrossover, RateZeroCopiesParents) {
  std::mt19937_64 rng(1);
  const Genome a = ramp(10, 0.0);
  const Genome b = ramp(10, 100.0);
  Genome ca;
  Genome cb;
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(one_point_crossover(a, b, 0.0, rng, ca, cb), 0u);
    EXPECT_EQ(ca, a);
    EXPECT_EQ(cb, b);
  }
}

TEST(OnePointCrossover, RateOneSwapsTailsAfterTheCut) {
  std::mt19937_64 rng(2);
  const Genome a = ramp(10, 0.0);
  const Genome b = ramp(10, 100.0);
  std::array<int, 10> cuts{};
  for (int i = 0; i < 2000; ++i) {
    Genome ca;
    Genome cb;
    const std::size_t cut = one_point_crossover(a, b, 1.0, rng, ca, cb);
    ASSERT_GE(cut, 1u);
    ASSERT_LE(cut, 9u);
    ++cuts.at(cut);
    for (std::size_t g = 0; g < 10; ++g) {
      EXPECT_EQ(ca.genes[g], g < cut ? a.genes[g] : b.genes[g]);
      EXPECT_EQ(cb.genes[g], g < cut ? b.genes[g] : a.genes[g]);
    }
  }
  EXPECT_EQ(cuts[0], 0);
  for (std::size_t c = 1; c < 10; ++c) EXPECT_NEAR(cuts[c] / 2000.0, 1.0 / 9.0, 0.03) << "cut " << c;
}

TEST(OnePointCrossover, HappensAtTheCrossoverRate) {
  std::mt19937_64 rng(3);
  const Genome a = ramp(117, 0.0);
  const Genome b = ramp(117, 1000.0);
  int crossed = 0;
  for (int i = 0; i < 10000; ++i) {
    Genome ca;
    Genome cb;
    crossed += one_point_crossover(a, b, 0.5, rng, ca, cb) > 0 ? 1 : 0;
  }
  EXPECT_NEAR(crossed / 10000.0, 0.5, 0.02);
  Genome ca;
  Genome cb;
  EXPECT_THROW(one_point_crossover(a, ramp(5, 0.0), 1.0, rng, ca, cb), std::invalid_argument);
}

TEST(MutateGaussian, RateZeroChangesNothing) {
  std::mt19937_64 rng(4);
  Genome g = ramp(20, -0.5);
  const Genome before = g;
  EXPECT_EQ(mutate_gaussian(g, 0.0, 0.5, {-100, 100}, rng), 0u);
  EXPECT_EQ(g, before);
}

TEST(MutateGaussian, MutatesAtTheRateWithTheGivenSpread) {
  std::mt19937_64 rng(5);
  const GeneBounds wide{-1e9, 1e9};
  std::size_t mutated = 0;
  double sum_sq = 0.0;
  const std::size_t genes = 117;
  const int rounds = 400;
  for (int r = 0; r < rounds; ++r) {
    Genome g;
    g.genes.assign(genes, 0.0);
    mutated += mutate_gaussian(g, 0.1, 0.2, wide, rng);
    for (const double x : g.genes) sum_sq += x * x;
  }
  const double rate = static_cast<double>(mutated) / (genes * rounds);
  EXPECT_NEAR(rate, 0.1, 0.01);
  EXPECT_NEAR(std::sqrt(sum_sq / static_cast<double>(mutated)), 0.2, 0.01);
}

TEST(MutateGaussian, ClampsToBounds) {
  std::mt19937_64 rng(6);
  Genome g;
  g.genes.assign(1000, 0.9);
  EXPECT_EQ(mutate_gaussian(g, 1.0, 50.0, {-1.0, 1.0}, rng), 1000u);
  int at_bound = 0;
  for (const double x : g.genes) {
    EXPECT_GE(x, -1.0);
    EXPECT_LE(x, 1.0);
    at_bound += (x == 1.0 || x == -1.0) ? 1 : 0;
  }
  EXPECT_GT(at_bound, 950);
}

}  // namespace

TEST(MutateCauchy, MostlySmallStepsWithAHeavyTail) {
  std::mt19937_64 rng(7);
  const GeneBounds wide{-1e9, 1e9};
  Genome cauchy;
  cauchy.genes.assign(20000, 0.0);
  EXPECT_EQ(mutate(cauchy, MutationDistribution::kCauchy, 1.0, 0.1, wide, rng), 20000u);
  Genome gauss;
  gauss.genes.assign(20000, 0.0);
  EXPECT_EQ(mutate(gauss, MutationDistribution::kGaussian, 1.0, 0.1, wide, rng), 20000u);
  const auto count_over = [](const Genome& g, double a) {
    return std::count_if(g.genes.begin(), g.genes.end(), [a](double x) { return std::abs(x) > a; });
  };
  // Cauchy(0, s): P(|x| > s) = 1/2 and P(|x| > 20 s) = 2/pi atan(1/20) = 3.2 %; a Gaussian of the same scale
  // never steps 20 sigma.
  EXPECT_NEAR(static_cast<double>(count_over(cauchy, 0.1)) / 20000.0, 0.5, 0.02);
  EXPECT_NEAR(static_cast<double>(count_over(cauchy, 2.0)) / 20000.0, 0.0318, 0.005);
  EXPECT_EQ(count_over(gauss, 2.0), 0);
}

TEST(MutateCauchy, RespectsRateAndBounds) {
  std::mt19937_64 rng(8);
  Genome g;
  g.genes.assign(5000, 0.0);
  const std::size_t n = mutate(g, MutationDistribution::kCauchy, 0.1, 1.0, {-2.0, 2.0}, rng);
  EXPECT_NEAR(static_cast<double>(n) / 5000.0, 0.1, 0.015);
  EXPECT_EQ(static_cast<std::size_t>(std::count_if(g.genes.begin(), g.genes.end(), [](double x) { return x != 0.0; })),
            n);
  for (const double x : g.genes) {
    EXPECT_GE(x, -2.0);
    EXPECT_LE(x, 2.0);
  }
}

TEST(MutationDistribution, NamesRoundTripAndUnknownNamesAreRejected) {
  EXPECT_EQ(mutation_distribution_from_name("cauchy"), MutationDistribution::kCauchy);
  EXPECT_EQ(mutation_distribution_from_name(mutation_distribution_name(MutationDistribution::kGaussian)),
            MutationDistribution::kGaussian);
  try {
    (void)mutation_distribution_from_name("uniform");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("uniform"), std::string::npos);
  }
}

}  // namespace trainer
