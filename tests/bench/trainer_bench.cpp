// Benchmarks of the trainer: process-evaluator throughput at N_D = 10 on minisim with projected thesis-default run
// time, and the cost of breeding one generation (selection, crossover, mutation) for 117-gene chromosomes.
#include <benchmark/benchmark.h>
#include <spdlog/sinks/null_sink.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "trainer/evaluator_factory.hpp"
#include "trainer/operators.hpp"
#include "trainer/three_phase.hpp"

namespace {

namespace fs = std::filesystem;

std::shared_ptr<spdlog::logger> quiet() {
  return std::make_shared<spdlog::logger>("bench", std::make_shared<spdlog::sinks::null_sink_mt>());
}

/// Episodes (lower and upper bound: no / k re-evaluations per generation) of a thesis-default run.
std::pair<double, double> thesis_episodes(const trainer::GaConfig& c) {
  const double pre = c.population * c.episodes_best;
  const double gens = c.max_generations * static_cast<double>(c.population * c.episodes_generation);
  const double recheck = c.max_generations * static_cast<double>(c.best_list_size * c.episodes_best);
  const double post = c.best_list_size * c.episodes_final;
  return {pre + gens + post, pre + gens + recheck + post};
}

/// Evaluates `jobs` random genomes per iteration (one round of parallel matches), N_D = 10 episodes each.
void BM_ProcessEvaluatorNd10(benchmark::State& state) {
  const std::string bin = KA_BIN_DIR;
  if (!fs::exists(bin + "/minisim") || !fs::exists(bin + "/keepaway_player")) {
    state.SkipWithError("minisim and keepaway_player are not built");
    return;
  }
  const int jobs = static_cast<int>(state.range(0));
  trainer::GaConfig ga;
  trainer::EvaluatorSettings settings;
  settings.process.server_cmd = {bin + "/minisim"};
  settings.process.player_cmd = {bin + "/keepaway_player"};
  settings.process.jobs = jobs;
  settings.process.work_dir = fs::temp_directory_path() / ("bench_trainer_" + std::to_string(::getpid()));
  auto evaluator = trainer::make_evaluator(settings, ga.layout, quiet());
  std::mt19937_64 rng(2024);
  std::int64_t evaluations = 0;
  std::int64_t episodes = 0;
  double simulated_s = 0.0;
  double wall_s = 0.0;
  for (auto _ : state) {
    std::vector<trainer::Genome> genomes;
    for (int j = 0; j < jobs; ++j) genomes.push_back(trainer::random_genome(ga.layout.gene_count(), ga.bounds, rng));
    std::vector<trainer::EvalRequest> requests;
    for (int j = 0; j < jobs; ++j) {
      requests.push_back({&genomes[static_cast<std::size_t>(j)], 10, rng(), "bench" + std::to_string(evaluations + j)});
    }
    const auto t0 = std::chrono::steady_clock::now();
    const auto results = evaluator->evaluate(requests);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const auto& r : results) {
      for (const double d : r.durations_s) simulated_s += d;
      episodes += static_cast<std::int64_t>(r.durations_s.size());
    }
    evaluations += jobs;
  }
  fs::remove_all(settings.process.work_dir);
  const auto [low, high] = thesis_episodes(ga);
  const double eps_per_s = episodes / wall_s;
  state.counters["evaluations_per_s"] = evaluations / wall_s;
  state.counters["episodes_per_s"] = eps_per_s;
  state.counters["mean_episode_s"] = simulated_s / static_cast<double>(episodes);
  state.counters["thesis_run_h_min"] = low / eps_per_s / 3600.0;
  state.counters["thesis_run_h_max"] = high / eps_per_s / 3600.0;
}
BENCHMARK(BM_ProcessEvaluatorNd10)->Arg(1)->Arg(2)->Iterations(3)->Unit(benchmark::kSecond)->UseRealTime();

/// Breeding one thesis-default generation (50 children of 117 genes).
void BM_BreedGeneration(benchmark::State& state) {
  trainer::GaConfig ga;
  class Null final : public trainer::Evaluator {
   public:
    std::vector<trainer::EvalResult> evaluate(std::span<const trainer::EvalRequest> r) override {
      return std::vector<trainer::EvalResult>(r.size());
    }
    std::string name() const override { return "null"; }
  } null_evaluator;
  trainer::ThreePhaseGa algo(ga, null_evaluator, quiet());
  trainer::GaState s = algo.initial_state();
  trainer::Population parents;
  std::mt19937_64 rng(1);
  for (int i = 0; i < ga.population; ++i) {
    trainer::Individual ind;
    ind.id = static_cast<std::uint64_t>(i + 1);
    ind.genome = trainer::random_genome(ga.layout.gene_count(), ga.bounds, rng);
    ind.fitness = 5.0 + i * 0.1;
    parents.push_back(std::move(ind));
  }
  for (auto _ : state) benchmark::DoNotOptimize(algo.breed(parents, s, 1));
  state.SetItemsProcessed(state.iterations() * ga.population);
}
BENCHMARK(BM_BreedGeneration);

}  // namespace
