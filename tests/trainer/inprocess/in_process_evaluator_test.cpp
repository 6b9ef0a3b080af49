// Tests of InProcessEvaluator: sizes, determinism across job counts and batch order, staggered joins, option checks.
#include <gtest/gtest.h>

#include "keepaway_agent/join_gaps.hpp"

#include <random>

#include "trainer/inprocess/in_process_evaluator.hpp"

namespace trainer::inprocess {
namespace {

Genome genome(std::uint64_t seed, const GenomeLayout& layout) {
  std::mt19937_64 rng(seed);
  return random_genome(layout.gene_count(), GeneBounds{}, rng);
}

InProcessEvaluatorOptions opts(int jobs) {
  InProcessEvaluatorOptions o;
  o.jobs = jobs;
  return o;
}

TEST(InProcessEvaluator, ResultsDependOnlyOnGenomeAndSeed) {
  const GenomeLayout layout;
  const Genome g1 = genome(1, layout), g2 = genome(2, layout);
  std::vector<EvalRequest> reqs = {{&g1, 3, 10, "a"}, {&g2, 2, 20, "b"}, {&g1, 3, 30, "c"}, {&g1, 3, 10, "d"}};
  InProcessEvaluator one(opts(1), nullptr), two(opts(2), nullptr);
  const auto r1 = one.evaluate(reqs);
  const auto r2 = two.evaluate(reqs);
  ASSERT_EQ(r1.size(), 4u);
  EXPECT_EQ(r1[0].durations_s.size(), 3u);
  EXPECT_EQ(r1[1].durations_s.size(), 2u);
  for (std::size_t i = 0; i < r1.size(); ++i) EXPECT_EQ(r1[i].durations_s, r2[i].durations_s) << i;
  EXPECT_EQ(r1[0].durations_s, r1[3].durations_s);  // same genome and seed
  EXPECT_NE(r1[0].durations_s, r1[2].durations_s);  // another seed
  for (double d : r1[0].durations_s) EXPECT_GT(d, 0.0);
  // Batch order does not matter.
  std::vector<EvalRequest> reversed(reqs.rbegin(), reqs.rend());
  const auto r3 = two.evaluate(reversed);
  for (std::size_t i = 0; i < r1.size(); ++i) EXPECT_EQ(r3[r1.size() - 1 - i].durations_s, r1[i].durations_s);
}

TEST(InProcessEvaluator, RefusesBadOptionsAndRequests) {
  EXPECT_THROW(InProcessEvaluator(opts(0), nullptr), std::invalid_argument);
  InProcessEvaluatorOptions o = opts(1);
  o.server_args = {"server::keepaway_width=-3"};
  EXPECT_THROW(InProcessEvaluator(o, nullptr), std::invalid_argument);
  InProcessEvaluator ev(opts(1), nullptr);
  std::vector<EvalRequest> bad = {{nullptr, 3, 1, "x"}};
  EXPECT_THROW(ev.evaluate(bad), EvaluationError);
  const GenomeLayout layout;
  const Genome wrong{std::vector<double>(5, 0.0)};
  std::vector<EvalRequest> short_genome = {{&wrong, 1, 1, "y"}};
  EXPECT_THROW(ev.evaluate(short_genome), EvaluationError);
  EXPECT_EQ(ev.name(), "inprocess");
}

TEST(InProcessEvaluator, StaggeredJoinsAreDeterministicAndChangeTheEpisodes) {
  const GenomeLayout layout;
  const Genome g = genome(3, layout);
  std::vector<EvalRequest> reqs = {{&g, 4, 10, "j"}};
  InProcessEvaluatorOptions staggered = opts(1);
  staggered.join_cycles = 1;
  const auto held = InProcessEvaluator(opts(1), nullptr).evaluate(reqs);
  const auto a = InProcessEvaluator(staggered, nullptr).evaluate(reqs);
  const auto b = InProcessEvaluator(staggered, nullptr).evaluate(reqs);
  EXPECT_EQ(a[0].durations_s, b[0].durations_s);
  // The players' vision timers start at other cycles, so they see at other times and the episodes differ.
  EXPECT_NE(a[0].durations_s, held[0].durations_s);
  staggered.join_cycles = -2;
  EXPECT_THROW(InProcessEvaluator(staggered, nullptr), std::invalid_argument);
  staggered.join_cycles = 1001;
  EXPECT_THROW(InProcessEvaluator(staggered, nullptr), std::invalid_argument);
}

TEST(InProcessEvaluator, SeededJoinGapsRepeatPerSeedAndVaryBetweenMatches) {
  const GenomeLayout layout;
  const Genome g = genome(3, layout);
  InProcessEvaluatorOptions seeded = opts(1);
  seeded.join_cycles = keepaway::kSeededJoinGaps;
  // Two match seeds whose gaps differ, and one whose gaps are those of a fixed setting.
  std::uint64_t s1 = 10, s2 = 11;
  while (keepaway::join_gaps(s2, 5) == keepaway::join_gaps(s1, 5)) ++s2;
  const std::vector<EvalRequest> reqs = {{&g, 4, s1, "a"}, {&g, 4, s2, "b"}};
  const auto a = InProcessEvaluator(seeded, nullptr).evaluate(reqs);
  const auto b = InProcessEvaluator(seeded, nullptr).evaluate(reqs);
  EXPECT_EQ(a[0].durations_s, b[0].durations_s);
  EXPECT_EQ(a[1].durations_s, b[1].durations_s);
  std::uint64_t ones = 1;
  while (keepaway::join_gaps(ones, 5) != std::vector<int>(5, 1)) ++ones;
  InProcessEvaluatorOptions fixed = opts(1);
  fixed.join_cycles = 1;
  const std::vector<EvalRequest> one = {{&g, 4, ones, "c"}};
  EXPECT_EQ(InProcessEvaluator(seeded, nullptr).evaluate(one)[0].durations_s,
            InProcessEvaluator(fixed, nullptr).evaluate(one)[0].durations_s);
}

}  // namespace
}  // namespace trainer::inprocess
