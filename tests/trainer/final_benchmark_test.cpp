// Tests of the final benchmark: statistics, paired seeds for the result and hand-coded, the gain and its CI.
#include "trainer/final_benchmark.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace trainer {
namespace {

/// Plays "hand" as 10 s episodes and genomes as 12 s ones plus the seed's last digit / 10, recording the requests.
class ScriptedEvaluator final : public Evaluator {
 public:
  std::vector<EvalResult> evaluate(std::span<const EvalRequest> requests) override {
    std::vector<EvalResult> out;
    for (const auto& r : requests) {
      seen.push_back(r);
      const double base = r.keeper_policy == "hand" ? 10.0 : 12.0;
      out.push_back(
          {std::vector<double>(static_cast<std::size_t>(r.episodes), base + static_cast<double>(r.seed % 10) / 10.0)});
    }
    return out;
  }
  std::string name() const override { return "scripted"; }
  std::vector<EvalRequest> seen;
};

TEST(FinalBenchmark, StatsOfKnownSamples) {
  const DurationStats s = duration_stats({1.0, 2.0, 3.0, 4.0});
  EXPECT_EQ(s.episodes, 4);
  EXPECT_DOUBLE_EQ(s.mean_s, 2.5);
  EXPECT_NEAR(s.std_s, std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_NEAR(s.ci95_s, 1.96 * std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
  EXPECT_EQ(duration_stats({}).episodes, 0);
  EXPECT_EQ(duration_stats({7.0}).ci95_s, 0.0);
}

TEST(FinalBenchmark, PlaysBothPoliciesOnTheSameFreshSeedsAndReportsTheGain) {
  ScriptedEvaluator ev;
  const Genome g{std::vector<double>(117, 0.1)};
  const BenchmarkResult b = run_final_benchmark(ev, "minisim", g, 25, 4, 99);
  ASSERT_EQ(ev.seen.size(), 8u);
  std::set<std::uint64_t> seeds;
  int evolved_episodes = 0, hand_episodes = 0;
  for (std::size_t i = 0; i < ev.seen.size(); i += 2) {
    EXPECT_EQ(ev.seen[i].genome, &g);
    EXPECT_TRUE(ev.seen[i].keeper_policy.empty());
    EXPECT_EQ(ev.seen[i + 1].keeper_policy, "hand");
    EXPECT_EQ(ev.seen[i].seed, ev.seen[i + 1].seed);  // paired
    EXPECT_EQ(ev.seen[i].episodes, ev.seen[i + 1].episodes);
    seeds.insert(ev.seen[i].seed);
    evolved_episodes += ev.seen[i].episodes;
    hand_episodes += ev.seen[i + 1].episodes;
  }
  EXPECT_EQ(seeds.size(), 4u);
  EXPECT_EQ(evolved_episodes, 25);
  EXPECT_EQ(hand_episodes, 25);
  EXPECT_EQ(b.evolved.episodes, 25);
  EXPECT_NEAR(b.diff_s, 2.0, 1e-12);  // the seed term is the same on both sides
  EXPECT_NEAR(b.gain, b.evolved.mean_s / b.hand.mean_s, 1e-12);
  EXPECT_NEAR(b.diff_ci95_s, std::hypot(b.evolved.ci95_s, b.hand.ci95_s), 1e-12);
  const auto j = to_json(b);
  EXPECT_EQ(j.at("server"), "minisim");
  EXPECT_EQ(j.at("hand").at("episodes"), 25);
  // Another run seed draws other matches.
  ScriptedEvaluator other;
  run_final_benchmark(other, "minisim", g, 25, 4, 100);
  EXPECT_NE(other.seen[0].seed, ev.seen[0].seed);
}

}  // namespace
}  // namespace trainer
