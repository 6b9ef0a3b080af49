// Benchmarks of in-process matches: simulated cycles/s per thread (3v2, full agent code) and episodes/s of the
// in-process and process evaluators (their ratio is the speed-up); projects a thesis-default training run.
#include <benchmark/benchmark.h>
#include <spdlog/sinks/null_sink.h>

#include <unistd.h>
#include <filesystem>
#include <random>

#include "trainer/inprocess/in_process_evaluator.hpp"
#include "trainer/inprocess/in_process_match.hpp"
#include "trainer/inprocess/keepaway_env.hpp"
#include "trainer/policy_export.hpp"
#include "trainer/process_evaluator.hpp"

namespace {

using namespace trainer;
using namespace trainer::inprocess;

constexpr double kThesisEpisodes = 200000.0;  // population 50, N_B 50, N_D 10, N_A 100, 200 generations, k 10

// One server step plus every agent's decode, world model, decision and encode for it, hand-coded keepers.
void BM_InProcessCycles(benchmark::State& state) {
  MatchOptions o;
  o.setup.seed = 42;
  InProcessMatch match(std::move(o));
  for (int i = 0; i < 50; ++i) match.advance();  // connect and kick off
  const auto first = match.cycles();
  for (auto _ : state) match.advance();
  const auto cycles = match.cycles() - first;
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  state.counters["episodes"] = static_cast<double>(match.episodes().size());
}
BENCHMARK(BM_InProcessCycles)->Unit(benchmark::kMicrosecond)->MinTime(3.0);

Genome bench_genome(const GenomeLayout& layout) {
  std::mt19937_64 rng(5);
  return random_genome(layout.gene_count(), GeneBounds{}, rng);
}

void report(benchmark::State& state, double episodes) {
  state.counters["episodes_per_s"] = benchmark::Counter(episodes, benchmark::Counter::kIsRate);
  state.counters["s_per_episode"] =
      benchmark::Counter(episodes, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["thesis_run_h"] = benchmark::Counter(episodes * 3600.0 / kThesisEpisodes,
                                                      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Episodes/s of InProcessEvaluator with `jobs` threads: a batch of 2 x jobs evaluations of 10 episodes each.
void BM_InProcessEvaluator(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  InProcessEvaluatorOptions o;
  o.jobs = jobs;
  InProcessEvaluator ev(o, nullptr);
  const Genome g = bench_genome(o.layout);
  double episodes = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    std::vector<EvalRequest> reqs;
    for (int i = 0; i < 2 * jobs; ++i) reqs.push_back({&g, 10, seed++, "bench"});
    const auto r = ev.evaluate(reqs);
    for (const auto& x : r) episodes += static_cast<double>(x.durations_s.size());
  }
  report(state, episodes);
}
BENCHMARK(BM_InProcessEvaluator)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(5.0);

// Episodes/s of ProcessEvaluator (build/bin/minisim + 5 keepaway_player processes over UDP), same batches.
void BM_ProcessEvaluator(benchmark::State& state) {
  const int jobs = static_cast<int>(state.range(0));
  const std::string bin = KA_BIN_DIR;
  ProcessEvaluatorOptions o;
  o.server_cmd = {bin + "/minisim"};
  o.player_cmd = {bin + "/keepaway_player"};
  o.jobs = jobs;
  o.work_dir = std::filesystem::temp_directory_path() / ("ka_bench_proc_" + std::to_string(::getpid()));
  const GenomeLayout layout;
  o.write_policy = [layout](const Genome& g, const std::filesystem::path& p) { write_genome_policy(layout, g, p); };
  auto log = std::make_shared<spdlog::logger>("bench", std::make_shared<spdlog::sinks::null_sink_mt>());
  ProcessEvaluator ev(o, log);
  const Genome g = bench_genome(layout);
  double episodes = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    std::vector<EvalRequest> reqs;
    for (int i = 0; i < 2 * jobs; ++i) reqs.push_back({&g, 10, seed++, "bench" + std::to_string(seed)});
    try {
      const auto r = ev.evaluate(reqs);
      for (const auto& x : r) episodes += static_cast<double>(x.durations_s.size());
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
  report(state, episodes);
  std::filesystem::remove_all(o.work_dir);
}
BENCHMARK(BM_ProcessEvaluator)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace

// KeepawayEnv (the C++ environment the Python package wraps): SMDP steps per second of always-hold keepers (a step is
// then about one cycle), episodes reset as they end with seeds 1, 2, 3, ...; Arg = environments stepped together
// (step_async, then step_wait: each match on its own thread, as keepaway.VectorEnv steps them). The baseline of
// tests/bench/python_env_bench.py, which plays the same episodes through the binding.
void BM_KeepawayEnvSteps(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  std::vector<std::unique_ptr<trainer::inprocess::KeepawayEnv>> envs;
  std::uint64_t seed = 1;
  for (std::size_t i = 0; i < n; ++i) {
    envs.push_back(std::make_unique<trainer::inprocess::KeepawayEnv>(trainer::inprocess::EnvOptions{}));
    (void)envs.back()->reset(seed++);
  }
  for (auto _ : state) {
    for (auto& e : envs) e->step_async(0);
    for (auto& e : envs) {
      const auto r = e->step_wait();
      if (r.terminated || r.truncated) (void)e->reset(seed++);
    }
  }
  state.counters["env_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KeepawayEnvSteps)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond)->UseRealTime()->MinTime(5.0);
