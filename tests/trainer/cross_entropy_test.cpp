// Tests of cross-entropy breeding's parts: the elite fit's numbers, its errors, sampling within bounds (the GA with
// --cem-elite is tested in three_phase_test.cpp).
#include "trainer/cross_entropy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace trainer {
namespace {

Individual ind(std::uint64_t id, double fitness, std::vector<double> genes) {
  Individual i;
  i.id = id;
  i.fitness = fitness;
  i.genome.genes = std::move(genes);
  return i;
}

TEST(CrossEntropy, FitsMeanAndStdOfTheFittestOnly) {
  const Population pop{ind(1, 5.0, {1.0, 10.0}), ind(2, 9.0, {3.0, 0.0}), ind(3, 1.0, {100.0, 100.0}),
                       ind(4, 7.0, {5.0, 2.0})};
  const GeneDistribution d = fit_elite(pop, 3, 0.0);  // ids 2, 4, 1; id 3 is left out
  EXPECT_DOUBLE_EQ(d.mean[0], 3.0);
  EXPECT_DOUBLE_EQ(d.mean[1], 4.0);
  EXPECT_DOUBLE_EQ(d.sigma[0], std::sqrt(8.0 / 3.0));   // (0 + 4 + 4) / 3
  EXPECT_DOUBLE_EQ(d.sigma[1], std::sqrt(56.0 / 3.0));  // (16 + 4 + 36) / 3
  const GeneDistribution floored = fit_elite(pop, 3, 0.5);
  EXPECT_DOUBLE_EQ(floored.sigma[0], d.sigma[0] + 0.5);
  // The cap holds each spread to at most it, floor included; below it a spread is left alone.
  const GeneDistribution capped = fit_elite(pop, 3, 0.5, 3.0);
  EXPECT_DOUBLE_EQ(capped.sigma[0], d.sigma[0] + 0.5);  // 2.13
  EXPECT_DOUBLE_EQ(capped.sigma[1], 3.0);               // 4.82 held to 3
  EXPECT_EQ(capped.mean, d.mean);
  // One elite: its genes, with the floor as the spread.
  const GeneDistribution one = fit_elite(pop, 1, 0.25);
  EXPECT_EQ(one.mean, (std::vector<double>{3.0, 0.0}));
  EXPECT_EQ(one.sigma, (std::vector<double>{0.25, 0.25}));
}

TEST(CrossEntropy, RefusesBadArguments) {
  const Population pop{ind(1, 5.0, {1.0, 2.0}), ind(2, 4.0, {1.0})};
  EXPECT_THROW(fit_elite(pop, 0, 0.1), std::invalid_argument);
  EXPECT_THROW(fit_elite(pop, 3, 0.1), std::invalid_argument);
  EXPECT_THROW(fit_elite(pop, 2, 0.1), std::invalid_argument);  // lengths differ
  EXPECT_THROW(fit_elite(pop, 1, -0.1), std::invalid_argument);
  EXPECT_THROW(fit_elite(pop, 1, NAN), std::invalid_argument);
  EXPECT_THROW(fit_elite(pop, 1, 0.1, 0.0), std::invalid_argument);
  EXPECT_THROW(fit_elite(pop, 1, 0.1, NAN), std::invalid_argument);
}

TEST(CrossEntropy, SigmaFloorScheduleIsLinearFromStartToEnd) {
  EXPECT_DOUBLE_EQ(linear_schedule_at(0.5, std::nullopt, 7, 100), 0.5);  // no schedule: constant
  EXPECT_DOUBLE_EQ(linear_schedule_at(2.0, 0.1, 1, 20), 2.0);
  EXPECT_DOUBLE_EQ(linear_schedule_at(2.0, 0.1, 20, 20), 0.1);
  EXPECT_NEAR(linear_schedule_at(2.0, 0.1, 10, 20), 2.0 - 1.9 * 9.0 / 19.0, 1e-12);
  EXPECT_DOUBLE_EQ(linear_schedule_at(2.0, 0.1, 25, 20), 0.1);  // past the last generation (a resumed, longer run)
  EXPECT_DOUBLE_EQ(linear_schedule_at(2.0, 0.1, 1, 1), 0.1);
}

TEST(CrossEntropy, SamplesFollowTheDistributionWithinBounds) {
  const GeneDistribution d{{0.0, 0.9}, {1.0, 1.0}};
  const GeneBounds b{-1.0, 1.0};
  std::mt19937_64 rng(3);
  double sum = 0.0;
  double sq = 0.0;
  int at_hi = 0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    const Genome g = sample_genome(d, b, rng);
    ASSERT_EQ(g.genes.size(), 2u);
    for (const double x : g.genes) ASSERT_TRUE(x >= -1.0 && x <= 1.0);
    at_hi += g.genes[1] == 1.0 ? 1 : 0;
    sum += g.genes[0];
    sq += g.genes[0] * g.genes[0];
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.03);
  EXPECT_NEAR(sq / kN, 0.516, 0.02);            // E[clamp(Z, -1, 1)^2] = 0.683 - 2 phi(1) + 2 P(Z > 1) = 0.516
  EXPECT_NEAR(at_hi / double(kN), 0.46, 0.02);  // P(N(0.9, 1) > 1) = 0.46
  EXPECT_EQ(mean_genome(GeneDistribution{{-3.0, 0.5}, {1.0, 1.0}}, b).genes, (std::vector<double>{-1.0, 0.5}));
}

}  // namespace
}  // namespace trainer
