// Tests of the three-phase schedule with a deterministic fake evaluator: episode counts per phase, best-list
// re-evaluation, stopping rules, determinism, and resume from a JSON checkpoint.
#include "trainer/three_phase.hpp"

#include <gtest/gtest.h>

#include <spdlog/sinks/null_sink.h>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <set>

#include "trainer/cross_entropy.hpp"
#include "trainer/fake_evaluator.hpp"
#include "trainer/run_files.hpp"

namespace trainer {
namespace {

std::shared_ptr<spdlog::logger> quiet() {
  return std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::null_sink_mt>());
}

/// Records every request (episodes and labels) and forwards to a FakeEvaluator.
class RecordingEvaluator final : public Evaluator {
 public:
  std::vector<EvalResult> evaluate(std::span<const EvalRequest> requests) override {
    batches.emplace_back();
    std::vector<EvalResult> results = fake.evaluate(requests);
    for (std::size_t i = 0; i < requests.size(); ++i) {
      const auto& d = results[i].durations_s;
      const double mean = d.empty() ? 0.0 : std::accumulate(d.begin(), d.end(), 0.0) / static_cast<double>(d.size());
      batches.back().push_back({requests[i].episodes, requests[i].seed, requests[i].label, *requests[i].genome, mean});
    }
    return results;
  }
  std::string name() const override { return "recording"; }
  struct Seen {
    int episodes;
    std::uint64_t seed;
    std::string label;
    Genome genome;  ///< a copy: the population it came from is gone by the time tests look
    double mean;    ///< of the durations returned
  };
  std::vector<std::vector<Seen>> batches;
  FakeEvaluator fake;
};

GaConfig small_config() {
  GaConfig c;
  c.seed = 11;
  c.population = 12;
  c.episodes_best = 5;
  c.episodes_generation = 2;
  c.episodes_final = 7;
  c.max_generations = 6;
  c.convergence_limit = 50;
  c.best_list_size = 3;
  return c;
}

TEST(ThreePhaseGa, PreEvolutionMeasuresEveryoneWithNbAndSeedsTheBestList) {
  RecordingEvaluator ev;
  ThreePhaseGa ga(small_config(), ev, quiet());
  GaState s = ga.initial_state();
  ga.step(s);
  ASSERT_EQ(ev.batches.size(), 1u);
  ASSERT_EQ(ev.batches[0].size(), 12u);
  for (const auto& r : ev.batches[0]) EXPECT_EQ(r.episodes, 5);
  EXPECT_EQ(ev.batches[0][0].label, "g0-id1-nb");
  EXPECT_EQ(s.phase, Phase::kEvolution);
  ASSERT_EQ(s.best_list.size(), 3u);
  ASSERT_EQ(s.population.size(), 12u);
  for (const auto& ind : s.population) EXPECT_EQ(ind.genome.genes.size(), 117u);
  const auto order = rank_by_fitness(s.population);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(s.best_list[i].id, s.population[order[i]].id);
  ASSERT_EQ(s.history.size(), 1u);
  EXPECT_EQ(s.history[0].evaluations, 12);
  EXPECT_EQ(s.history[0].episodes, 60);
  EXPECT_DOUBLE_EQ(s.history[0].best_list_max, s.population[order[0]].fitness);
  EXPECT_DOUBLE_EQ(s.history[0].best_list_min, s.population[order[2]].fitness);
}

TEST(ThreePhaseGa, ScreeningRacesTheDrawnChromosomesDownByHalvingOnPooledEpisodes) {
  GaConfig c = small_config();
  c.screen = 50;
  c.screen_episodes = 2;
  RecordingEvaluator ev;
  ThreePhaseGa ga(c, ev, quiet());
  GaState s = ga.initial_state();
  ga.step(s);
  // 50 on 2 episodes, the better 25 on 4 more, the better 12 (--population) on N_B = 5 afresh.
  ASSERT_EQ(ev.batches.size(), 3u);
  ASSERT_EQ(ev.batches[0].size(), 50u);
  ASSERT_EQ(ev.batches[1].size(), 25u);
  ASSERT_EQ(ev.batches[2].size(), 12u);
  EXPECT_EQ(ev.batches[0][0].label, "g0-id1-screen0");
  for (const auto& [batch, episodes] : {std::pair{0, 2}, std::pair{1, 4}, std::pair{2, 5}}) {
    for (const auto& r : ev.batches[static_cast<std::size_t>(batch)]) EXPECT_EQ(r.episodes, episodes) << r.label;
  }
  // Each rung keeps the best by the mean over all the episodes played so far.
  std::map<std::vector<double>, double> first;
  for (const auto& r : ev.batches[0]) first[r.genome.genes] = r.mean;
  std::vector<double> rung0;
  rung0.reserve(first.size());
  for (const auto& [genes, mean] : first) rung0.push_back(mean);
  std::sort(rung0.rbegin(), rung0.rend());
  std::vector<std::pair<double, std::vector<double>>> pooled;
  for (const auto& r : ev.batches[1]) {
    ASSERT_TRUE(first.contains(r.genome.genes));
    EXPECT_GE(first[r.genome.genes], rung0[24]);
    pooled.emplace_back((2.0 * first[r.genome.genes] + 4.0 * r.mean) / 6.0, r.genome.genes);
  }
  std::sort(pooled.rbegin(), pooled.rend());
  std::set<std::vector<double>> expected;
  for (std::size_t k = 0; k < 12; ++k) expected.insert(pooled[k].second);
  std::set<std::vector<double>> kept;
  for (const auto& ind : s.population) kept.insert(ind.genome.genes);
  EXPECT_EQ(kept, expected);
  for (const auto& ind : s.population) EXPECT_EQ(ind.episodes, 5);  // the best list starts from fresh N_B means
  EXPECT_EQ(s.history[0].evaluations, 87);
  EXPECT_EQ(s.history[0].episodes, 50 * 2 + 25 * 4 + 12 * 5);
  // On the fake landscape the survivors are better than the chromosomes drawn.
  double drawn = 0.0;
  for (const auto& r : ev.batches[0]) drawn += ev.fake.expected_duration_s(r.genome) / 50.0;
  double survivors = 0.0;
  for (const auto& ind : s.population) survivors += ev.fake.expected_duration_s(ind.genome) / 12.0;
  EXPECT_GT(survivors, drawn);
}

TEST(ThreePhaseGa, GenerationMeasuresWithNdAndReMeasuresOnlyCandidatesWithNb) {
  RecordingEvaluator ev;
  ThreePhaseGa ga(small_config(), ev, quiet());
  GaState s = ga.initial_state();
  ga.step(s);
  const double min_before = s.best_list.back().fitness;
  ga.step(s);
  ASSERT_GE(ev.batches.size(), 2u);
  ASSERT_EQ(ev.batches[1].size(), 12u);
  for (const auto& r : ev.batches[1]) EXPECT_EQ(r.episodes, 2);
  std::size_t beat = 0;
  for (const auto& ind : s.population) beat += ind.fitness > min_before ? 1 : 0;
  const std::size_t expected_candidates = std::min<std::size_t>(beat, 3);
  const std::size_t rechecked = ev.batches.size() == 3 ? ev.batches[2].size() : 0;
  EXPECT_EQ(rechecked, expected_candidates);
  if (rechecked > 0) {
    for (const auto& r : ev.batches[2]) EXPECT_EQ(r.episodes, 5);
  }
  EXPECT_EQ(s.history.back().evaluations, static_cast<std::int64_t>(12 + rechecked));
  EXPECT_EQ(s.history.back().episodes, static_cast<std::int64_t>(24 + 5 * rechecked));
  for (const auto& b : s.best_list) EXPECT_EQ(b.episodes, 5);  // the list only holds N_B measurements
  EXPECT_GE(s.best_list.back().fitness, min_before);
}

TEST(ThreePhaseGa, ARacedGenerationHalvesOnPooledEpisodesAndRanksByHowFarEachGot) {
  GaConfig c = small_config();
  c.race_episodes = 2;
  c.common_seeds = true;
  RecordingEvaluator ev;
  ThreePhaseGa ga(c, ev, quiet());
  GaState s = ga.initial_state();
  ga.step(s);
  const std::size_t before = ev.batches.size();
  ga.step(s);
  // 12 on 2 episodes, the better 6 on 4 new ones, then the best 3 (--best-list) are the race's end; N_D is unused.
  ASSERT_GE(ev.batches.size(), before + 2);
  const auto& rung0 = ev.batches[before];
  const auto& rung1 = ev.batches[before + 1];
  ASSERT_EQ(rung0.size(), 12u);
  ASSERT_EQ(rung1.size(), 6u);
  for (const auto& r : rung0) EXPECT_EQ(r.episodes, 2) << r.label;
  for (const auto& r : rung1) EXPECT_EQ(r.episodes, 4) << r.label;
  EXPECT_EQ(rung1.front().label.rfind("g1-id", 0), 0u);
  EXPECT_NE(rung1.front().label.find("-race1"), std::string::npos) << rung1.front().label;
  std::map<std::vector<double>, double> first;
  for (const auto& r : rung0) first[r.genome.genes] = r.mean;
  std::vector<double> means0;
  means0.reserve(first.size());
  for (const auto& [genes, mean] : first) means0.push_back(mean);
  std::sort(means0.rbegin(), means0.rend());
  std::map<std::vector<double>, double> pooled;
  for (const auto& r : rung1) {
    ASSERT_TRUE(first.contains(r.genome.genes));
    EXPECT_GE(first[r.genome.genes], means0[5]);  // the better half of rung 0 went on
    pooled[r.genome.genes] = (2.0 * first[r.genome.genes] + 4.0 * r.mean) / 6.0;
  }
  // The population keeps everyone: the six that went on with their pooled means over 6 episodes, ranked ahead of
  // the six that dropped out with their 2, whatever those means are.
  ASSERT_EQ(s.population.size(), 12u);
  const auto order = rank_by_fitness(s.population);
  for (std::size_t k = 0; k < 12; ++k) {
    const Individual& ind = s.population[order[k]];
    if (k < 6) {
      ASSERT_TRUE(pooled.contains(ind.genome.genes));
      EXPECT_EQ(ind.episodes, 6);
      EXPECT_NEAR(ind.fitness, pooled[ind.genome.genes], 1e-9);
    } else {
      EXPECT_EQ(ind.episodes, 2);
      EXPECT_NEAR(ind.fitness, first[ind.genome.genes], 1e-9);
    }
  }
  // Candidates for the best list come from the front of that ranking, each re-measured with N_B.
  const std::size_t rechecked = ev.batches.size() == before + 3 ? ev.batches[before + 2].size() : 0;
  for (std::size_t b = before + 2; b < ev.batches.size(); ++b) {
    for (const auto& r : ev.batches[b]) {
      EXPECT_EQ(r.episodes, 5);
      EXPECT_TRUE(pooled.contains(r.genome.genes)) << r.label;
    }
  }
  EXPECT_EQ(s.history.back().episodes, static_cast<std::int64_t>(12 * 2 + 6 * 4 + 5 * rechecked));
}

TEST(ThreePhaseGa, ARestartDrawsAFreshScreenedPopulationAndKeepsTheBestList) {
  GaConfig c = small_config();
  c.restart_every = 2;
  c.screen = 30;
  RecordingEvaluator ev;
  ThreePhaseGa ga(c, ev, quiet());
  GaState s = ga.initial_state();
  for (int step = 0; step < 3; ++step) ga.step(s);  // pre-evolution, generations 1 and 2: bred
  for (const Individual& ind : s.population) EXPECT_GT(ind.born, 0);
  const std::vector<Individual> list_before = s.best_list;
  const std::uint64_t next_id = s.next_id;
  const std::size_t before = ev.batches.size();
  ga.step(s);  // generation 3: a restart
  // A new race of 30 drawn chromosomes (30 on 2 episodes, 15 on 4, 12 kept) and no N_D batch; then the candidates.
  ASSERT_GE(ev.batches.size(), before + 2);
  ASSERT_EQ(ev.batches[before].size(), 30u);
  ASSERT_EQ(ev.batches[before + 1].size(), 15u);
  EXPECT_NE(ev.batches[before].front().label.find("g3-id"), std::string::npos);
  EXPECT_NE(ev.batches[before].front().label.find("-screen0"), std::string::npos);
  ASSERT_LE(ev.batches.size(), before + 3);
  for (std::size_t b = before + 2; b < ev.batches.size(); ++b) {
    for (const auto& r : ev.batches[b]) EXPECT_NE(r.label.find("-nb"), std::string::npos) << r.label;
  }
  ASSERT_EQ(s.population.size(), 12u);
  for (const Individual& ind : s.population) {
    EXPECT_GE(ind.id, next_id);  // every one new
    EXPECT_EQ(ind.born, 3);
    EXPECT_EQ(ind.episodes, 6);
  }
  // The list kept what it had, except where a newcomer beat its minimum.
  ASSERT_EQ(s.best_list.size(), list_before.size());
  EXPECT_GE(s.best_list.back().fitness, list_before.back().fitness);
  std::size_t kept = 0;
  for (const Individual& b : s.best_list) kept += b.id < next_id ? 1 : 0;
  const std::size_t rechecked = ev.batches.size() == before + 3 ? ev.batches[before + 2].size() : 0;
  EXPECT_LE(s.best_list.size() - kept, rechecked);
  const std::size_t before4 = ev.batches.size();
  ga.step(s);  // generation 4 breeds from the restart's population again, measured with N_D
  ASSERT_GT(ev.batches.size(), before4);
  EXPECT_EQ(ev.batches[before4].size(), 12u);
  EXPECT_NE(ev.batches[before4].front().label.find("-nd"), std::string::npos) << ev.batches[before4].front().label;
  for (const Individual& ind : s.population) EXPECT_EQ(ind.born, 4);
}

TEST(Population, RanksMoreEpisodesFirstThenFitness) {
  Population pop(3);
  pop[0].id = 1;
  pop[0].fitness = 20.0;  // dropped out of a race early, on a lucky mean
  pop[0].episodes = 2;
  pop[1].id = 2;
  pop[1].fitness = 12.0;
  pop[1].episodes = 6;
  pop[2].id = 3;
  pop[2].fitness = 14.0;
  pop[2].episodes = 6;
  EXPECT_EQ(rank_by_fitness(pop), (std::vector<std::size_t>{2, 1, 0}));
}

TEST(ThreePhaseGa, RemeasuredBestListMembersPoolTheirEpisodesBeforeCandidatesAreOffered) {
  GaConfig c = small_config();
  c.remeasure_best_list = true;
  RecordingEvaluator ev;
  ThreePhaseGa ga(c, ev, quiet());
  GaState s = ga.initial_state();
  ga.step(s);
  const std::vector<Individual> before = s.best_list;
  ga.step(s);
  // The generation on N_D, then the 3 members on N_B again, then the candidates that beat the pooled list's minimum.
  ASSERT_GE(ev.batches.size(), 2u);
  ASSERT_EQ(ev.batches[1].size(), 12u);
  ASSERT_GE(ev.batches.size(), 3u);
  ASSERT_EQ(ev.batches[2].size(), 3u);
  BestList pooled(3);
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& r = ev.batches[2][i];
    EXPECT_EQ(r.label, "g1-id" + std::to_string(before[i].id) + "-nb-again");
    EXPECT_EQ(r.episodes, 5);
    EXPECT_EQ(r.genome.genes, before[i].genome.genes);
    Individual m = before[i];
    m.fitness = (before[i].fitness + r.mean) / 2.0;  // 5 episodes then 5 more
    m.episodes = 10;
    pooled.offer(m);
  }
  std::size_t beat = 0;
  for (const auto& ind : s.population) beat += pooled.beats_minimum(ind.fitness) ? 1 : 0;
  const std::size_t offered = ev.batches.size() == 4 ? ev.batches[3].size() : 0;
  EXPECT_EQ(offered, std::min<std::size_t>(beat, 3));
  // Every member still in the list carries its pooled mean over 10 episodes.
  for (const auto& b : s.best_list) {
    for (const auto& p : pooled.items()) {
      if (p.id != b.id) continue;
      EXPECT_EQ(b.episodes, 10);
      EXPECT_DOUBLE_EQ(b.fitness, p.fitness);
    }
  }
  EXPECT_EQ(s.history.back().episodes, static_cast<std::int64_t>(24 + 15 + 5 * offered));
}

TEST(ThreePhaseGa, RunsToMaxGenerationsThenPostEvolutionWithNa) {
  RecordingEvaluator ev;
  ThreePhaseGa ga(small_config(), ev, quiet());
  GaState s = ga.initial_state();
  ga.evolve(s);
  EXPECT_EQ(s.phase, Phase::kDone);
  EXPECT_EQ(s.generation, 6);
  EXPECT_EQ(s.stop_reason, "max generations");
  EXPECT_EQ(s.history.size(), 7u);
  ASSERT_EQ(ev.batches.back().size(), 3u);
  for (const auto& r : ev.batches.back()) EXPECT_EQ(r.episodes, 7);
  const Individual& best = ThreePhaseGa::result(s);
  EXPECT_EQ(best.episodes, 7);
  for (const auto& f : s.final_scores) EXPECT_LE(f.fitness, best.fitness);
}

TEST(ThreePhaseGa, StopsWhenTheBestHasNotImprovedForTheConvergenceLimit) {
  GaConfig c = small_config();
  c.max_generations = 100;
  c.convergence_limit = 3;
  c.mutation_rate = 0.0;
  c.crossover_rate = 0.0;  // children are copies: the best list cannot improve without noise
  FakeEvaluator::Options o;
  o.noise_s = 0.0;
  FakeEvaluator ev(o);
  ThreePhaseGa ga(c, ev, quiet());
  GaState s = ga.initial_state();
  ga.evolve(s);
  EXPECT_EQ(s.stop_reason, "converged");
  EXPECT_EQ(s.generation, 3);
}

TEST(ThreePhaseGa, ImprovesOnTheFakeLandscape) {
  for (const bool window : {false, true}) {
    GaConfig c = small_config();
    c.population = 30;
    c.max_generations = 40;
    c.roulette_window = window;
    FakeEvaluator ev;
    ThreePhaseGa ga(c, ev, quiet());
    GaState s = ga.initial_state();
    ga.evolve(s);
    // Raw roulette (the thesis) has little pressure when fitnesses are close; windowing much more.
    EXPECT_GT(s.history.back().best_list_max, s.history.front().best_list_max + (window ? 3.0 : 0.3)) << window;
    if (window) {
      EXPECT_GT(s.history.back().mean, s.history.front().mean + 3.0);
    }
  }
}

TEST(ThreePhaseGa, TournamentSelectionImprovesOnTheFakeLandscape) {
  GaConfig c = small_config();
  c.population = 30;
  c.max_generations = 40;
  c.tournament = 3;
  FakeEvaluator ev;
  ThreePhaseGa ga(c, ev, quiet());
  GaState s = ga.initial_state();
  ga.evolve(s);
  EXPECT_GT(s.history.back().best_list_max, s.history.front().best_list_max + 3.0);
  EXPECT_GT(s.history.back().mean, s.history.front().mean + 3.0);
  // It is another run than the roulette wheel's from the same seed.
  c.tournament = 0;
  ThreePhaseGa roulette(c, ev, quiet());
  GaState r = roulette.initial_state();
  roulette.evolve(r);
  EXPECT_NE(generations_csv(s.history), generations_csv(r.history));
}

TEST(ThreePhaseGa, SameSeedSameRunDifferentSeedDifferentRun) {
  FakeEvaluator ev;
  GaConfig c = small_config();
  ThreePhaseGa a(c, ev, quiet());
  GaState sa = a.initial_state();
  a.evolve(sa);
  GaState sb = a.initial_state();
  a.evolve(sb);
  EXPECT_EQ(sa, sb);
  EXPECT_EQ(generations_csv(sa.history), generations_csv(sb.history));
  c.seed = 12;
  ThreePhaseGa other(c, ev, quiet());
  GaState sc = other.initial_state();
  other.evolve(sc);
  EXPECT_NE(generations_csv(sa.history), generations_csv(sc.history));
}

TEST(ThreePhaseGa, ResumeFromJsonCheckpointRepeatsTheUninterruptedRun) {
  FakeEvaluator ev;
  ThreePhaseGa ga(small_config(), ev, quiet());
  GaState full = ga.initial_state();
  ga.evolve(full);

  GaState part = ga.initial_state();
  ga.step(part);  // pre-evolution
  ga.step(part);  // generation 1
  ASSERT_EQ(part.generation, 1);
  const std::string text = to_json(part).dump();
  GaState resumed = ga_state_from_json(nlohmann::json::parse(text));
  EXPECT_EQ(resumed, part);
  ga.evolve(resumed);
  EXPECT_EQ(resumed, full);
}

TEST(ThreePhaseGa, EliteCarriesTheBestOfTheBestListUnchanged) {
  GaConfig c = small_config();
  c.elite = 2;
  c.mutation_rate = 1.0;  // every bred child differs from every parent
  FakeEvaluator ev;
  ThreePhaseGa ga(c, ev, quiet());
  GaState s = ga.initial_state();
  ga.step(s);
  Population list = s.best_list;
  std::sort(list.begin(), list.end(), [](const Individual& a, const Individual& b) { return a.fitness > b.fitness; });
  const Population kids = ga.breed(s.population, s, 1);
  ASSERT_EQ(kids.size(), 12u);
  EXPECT_EQ(kids[0].genome.genes, list[0].genome.genes);
  EXPECT_EQ(kids[1].genome.genes, list[1].genome.genes);
  for (std::size_t i = 2; i < kids.size(); ++i) EXPECT_NE(kids[i].genome.genes, list[2].genome.genes);
  // Without elitism (the thesis) no child is a copy.
  c.elite = 0;
  ThreePhaseGa plain(c, ev, quiet());
  GaState p = plain.initial_state();
  plain.step(p);
  for (const auto& k : plain.breed(p.population, p, 1)) {
    for (const auto& b : p.best_list) EXPECT_NE(k.genome.genes, b.genome.genes);
  }
}

TEST(ThreePhaseGa, InitialPopulationAroundAGivenNetwork) {
  GaConfig c = small_config();
  c.init_genes.assign(c.layout.gene_count(), 0.25);
  c.init_sigma = 0.05;
  FakeEvaluator ev;
  ThreePhaseGa ga(c, ev, quiet());
  GaState s = ga.initial_state();
  ga.step(s);
  ASSERT_EQ(s.population.size(), 12u);
  EXPECT_EQ(s.population[0].genome.genes, c.init_genes);  // the network itself
  for (std::size_t i = 1; i < s.population.size(); ++i) {
    const auto& g = s.population[i].genome.genes;
    EXPECT_NE(g, c.init_genes);
    double worst = 0.0;
    for (std::size_t j = 0; j < g.size(); ++j) worst = std::max(worst, std::abs(g[j] - 0.25));
    EXPECT_LT(worst, 6 * 0.05);  // Gaussian noise of sigma 0.05 on every gene
  }
  c.init_genes.resize(5);  // not the layout's gene count
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(ThreePhaseGa, CommonSeedsGiveOneSeedPerBatch) {
  for (const bool common : {false, true}) {
    GaConfig c = small_config();
    c.common_seeds = common;
    RecordingEvaluator ev;
    ThreePhaseGa ga(c, ev, quiet());
    GaState s = ga.initial_state();
    ga.step(s);
    ga.step(s);
    for (const auto& batch : ev.batches) {
      std::set<std::uint64_t> seeds;
      for (const auto& r : batch) seeds.insert(r.seed);
      if (common)
        EXPECT_EQ(seeds.size(), 1u);
      else
        EXPECT_EQ(seeds.size(), batch.size());
    }
  }
}

TEST(ThreePhaseGa, EpisodesPerMatchSplitsEachEvaluationIntoMatchesOfTheirOwn) {
  for (const bool common : {false, true}) {
    GaConfig c = small_config();
    c.episodes_best = 10;
    c.episodes_per_match = 4;
    c.common_seeds = common;
    RecordingEvaluator ev;
    ThreePhaseGa ga(c, ev, quiet());
    GaState s = ga.initial_state();
    ga.step(s);  // pre-evolution: 12 chromosomes x N_B 10 = 3 matches (4, 4, 2 episodes) each
    ASSERT_EQ(ev.batches.size(), 1u);
    const auto& batch = ev.batches[0];
    ASSERT_EQ(batch.size(), 36u);
    std::set<std::uint64_t> seeds;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      EXPECT_EQ(batch[i].episodes, i % 3 == 2 ? 2 : 4) << batch[i].label;
      EXPECT_NE(batch[i].label.find("-m" + std::to_string(i % 3)), std::string::npos) << batch[i].label;
      seeds.insert(batch[i].seed);
      if (common && i >= 3) {
        EXPECT_EQ(batch[i].seed, batch[i % 3].seed);  // every chromosome gets the same matches
      }
    }
    EXPECT_EQ(seeds.size(), common ? 3u : 36u);
    // The fitness is the mean over all the matches' episodes: the fake evaluator's noiseless value.
    for (const Individual& ind : s.population) {
      EXPECT_EQ(ind.episodes, 10);
      EXPECT_NEAR(ind.fitness, FakeEvaluator{}.expected_duration_s(ind.genome), 3.0);
    }
  }
}

TEST(ThreePhaseGa, BreedKeepsBoundsAndPopulationSize) {
  GaConfig c = small_config();
  c.population = 7;  // odd: the last child of the last pair is dropped
  c.best_list_size = 2;
  c.mutation_rate = 1.0;
  c.mutation_sigma = 10.0;
  FakeEvaluator ev;
  ThreePhaseGa ga(c, ev, quiet());
  GaState s = ga.initial_state();
  ga.step(s);
  const Population kids = ga.breed(s.population, s, 1);
  ASSERT_EQ(kids.size(), 7u);
  for (const auto& k : kids) {
    EXPECT_EQ(k.born, 1);
    for (const double g : k.genome.genes) {
      EXPECT_GE(g, -1.0);
      EXPECT_LE(g, 1.0);
    }
  }
  EXPECT_EQ(kids.front().id + 6, kids.back().id);
}

TEST(ThreePhaseGa, EvaluatorReturningTooFewEpisodesIsAnError) {
  class Short final : public Evaluator {
   public:
    std::vector<EvalResult> evaluate(std::span<const EvalRequest> requests) override {
      return std::vector<EvalResult>(requests.size(), EvalResult{{1.0}});
    }
    std::string name() const override { return "short"; }
  } ev;
  ThreePhaseGa ga(small_config(), ev, quiet());
  GaState s = ga.initial_state();
  EXPECT_THROW(ga.step(s), EvaluationError);
}

/// small_config() with cross-entropy breeding (5 of 20 fitted), 30 generations.
GaConfig cem_config() {
  GaConfig c = small_config();
  c.seed = 5;
  c.population = 20;
  c.max_generations = 30;
  c.convergence_limit = 100;
  c.cem_elite = 5;
  return c;
}

TEST(ThreePhaseGaCrossEntropy, FirstChildIsTheEliteMeanTheRestAreDrawn) {
  FakeEvaluator ev;
  ThreePhaseGa ga(cem_config(), ev, quiet());
  GaState s = ga.initial_state();
  ga.step(s);
  const GeneDistribution d = fit_elite(s.population, 5, 0.05);
  const Population kids = ga.breed(s.population, s, 1);
  ASSERT_EQ(kids.size(), 20u);
  EXPECT_EQ(kids[0].genome.genes, mean_genome(d, GeneBounds{}).genes);
  for (std::size_t i = 1; i < kids.size(); ++i) {
    EXPECT_NE(kids[i].genome.genes, kids[0].genome.genes);
    EXPECT_EQ(kids[i].born, 1);
  }
}

/// Breeds generations 1, 15 and 30 of `c` (30 generations) from one population and checks each child 1 against a
/// draw from `fit(population, value)`, value the schedule's at that generation: `start` at 1, `end` at 30, linear
/// between. Returns the population bred from.
Population expect_scheduled_children(const GaConfig& c, double start, double end,
                                     const std::function<GeneDistribution(const Population&, double)>& fit) {
  FakeEvaluator ev;
  ThreePhaseGa ga(c, ev, quiet());
  GaState s = ga.initial_state();
  ga.step(s);
  for (const auto& [g, value] :
       {std::pair{1, start}, std::pair{15, std::lerp(start, end, 14.0 / 29.0)}, std::pair{30, end}}) {
    GaState bred = s;
    GaState expected = s;
    const Population kids = ga.breed(s.population, bred, g);
    EXPECT_EQ(kids[1].genome.genes, sample_genome(fit(s.population, value), c.bounds, expected.streams.mutation).genes)
        << "generation " << g;
  }
  return s.population;
}

TEST(ThreePhaseGaCrossEntropy, SigmaFloorFollowsItsSchedule) {
  GaConfig c = cem_config();
  c.cem_sigma_floor = 3.0;
  c.cem_sigma_floor_end = 0.0;
  expect_scheduled_children(c, 3.0, 0.0, [](const Population& p, double floor) { return fit_elite(p, 5, floor); });
}

TEST(ThreePhaseGaCrossEntropy, SigmaCapFollowsItsSchedule) {
  GaConfig c = cem_config();
  c.cem_sigma_cap = 2.0;
  c.cem_sigma_cap_end = 0.1;
  const double floor = c.cem_sigma_floor;
  const Population pop = expect_scheduled_children(
      c, 2.0, 0.1, [floor](const Population& p, double cap) { return fit_elite(p, 5, floor, cap); });
  // The random population's elite spread (about 0.58 in the gene range [-1, 1]) is above the last cap, so it binds.
  for (const double sigma : fit_elite(pop, 5, floor, 0.1).sigma) EXPECT_DOUBLE_EQ(sigma, 0.1);
  const GeneDistribution uncapped = fit_elite(pop, 5, floor);
  for (const double sigma : uncapped.sigma) EXPECT_GT(sigma, 0.1);
}

TEST(ThreePhaseGaCrossEntropy, ImprovesOnTheFakeLandscapeAndResumes) {
  FakeEvaluator ev;
  ThreePhaseGa ga(cem_config(), ev, quiet());
  GaState full = ga.initial_state();
  ga.evolve(full);
  EXPECT_GT(full.history.back().mean, full.history.front().mean + 3.0);
  EXPECT_GT(full.history.back().best_list_max, full.history.front().best_list_max + 3.0);

  GaState part = ga.initial_state();
  for (int i = 0; i < 4; ++i) ga.step(part);
  GaState resumed = ga_state_from_json(nlohmann::json::parse(to_json(part).dump()));
  ga.evolve(resumed);
  EXPECT_EQ(resumed, full);

  GaConfig plain = cem_config();
  plain.cem_elite = 0;
  ThreePhaseGa other(plain, ev, quiet());
  GaState o = other.initial_state();
  other.evolve(o);
  EXPECT_NE(generations_csv(o.history), generations_csv(full.history));
}

}  // namespace
}  // namespace trainer
