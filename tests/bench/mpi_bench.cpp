// bench_mpi: the MPI evaluator's throughput and rank 0's cost per handed-out batch. Run under mpirun:
//   mpirun -np 2 build/bin/bench_mpi --rank-evaluator fake       (instant evaluations: rank 0's dispatch cost)
//   mpirun -np 2 build/bin/bench_mpi --rank-evaluator inprocess  (real matches: episodes per second)
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <iostream>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "keepaway_agent/join_gaps.hpp"
#include "trainer/mpi/mpi_evaluator.hpp"
#include "trainer/mpi/mpi_session.hpp"
#include "trainer/mpi/mpi_worker.hpp"
#include "trainer/registry/evaluator_registry.hpp"

namespace {

/// CPU seconds of the calling thread (rank 0's dispatching thread).
double thread_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

}  // namespace

int main(int argc, char** argv) {
  auto start = trainer::registry::start_rank(&argc, &argv, "bench_mpi");
  if (start.worker_exit) return *start.worker_exit;
  trainer::mpi::MpiSession* mpi = start.session.get();
  auto log = std::make_shared<spdlog::logger>("bench_mpi", std::make_shared<spdlog::sinks::stderr_color_sink_mt>());
  log->set_level(spdlog::level::warn);

  CLI::App app{"bench_mpi: episodes per second of the MPI evaluator and rank 0's time per handed-out batch"};
  std::string inner = "fake";
  int requests = 2000, episodes = 1, rounds = 3, jobs = 1, batch = 1;
  std::uint64_t seed = 1;
  std::string policy;
  app.add_option("--rank-evaluator", inner, "fake (instant) or inprocess (real matches, random genomes)")
      ->check(CLI::IsMember({"fake", "inprocess"}))
      ->capture_default_str();
  app.add_option("--requests", requests, "requests (matches) per evaluate() call")
      ->capture_default_str()
      ->check(CLI::Range(1, 10000000));
  app.add_option("--episodes", episodes, "episodes per request")->capture_default_str()->check(CLI::Range(1, 100000));
  app.add_option("--rounds", rounds, "evaluate() calls; the figures are their totals")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--jobs", jobs, "threads per rank")->capture_default_str()->check(CLI::Range(1, 256));
  app.add_option("--batch", batch, "requests per handed-out batch (--mpi-batch)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "seed of the genomes and matches")->capture_default_str();
  app.add_option("--policy", policy,
                 "keepers play this policy (e.g. hand, for hand-coded episode lengths) instead of "
                 "random genomes");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::cerr << "bench_mpi: seed " << seed << "\n";
  trainer::GenomeLayout layout;
  trainer::EvaluatorSettings s;
  s.kind = "mpi";
  s.mpi.inner = inner;
  s.mpi.batch = batch;
  s.process.jobs = jobs;
  s.join_cycles = keepaway::kSeededJoinGaps;  // the trainer's default
  auto evaluator = trainer::registry::make_any_evaluator(s, layout, log, false, mpi);
  auto& mpi_eval = dynamic_cast<trainer::mpi::MpiEvaluator&>(*evaluator);
  std::mt19937_64 rng(seed);
  std::vector<trainer::Genome> genomes;
  for (int i = 0; i < 50; ++i) genomes.push_back(trainer::random_genome(layout.gene_count(), {-1, 1}, rng));
  std::vector<trainer::EvalRequest> list;
  for (int i = 0; i < requests; ++i) {
    trainer::EvalRequest r;
    r.genome = &genomes[static_cast<std::size_t>(i) % genomes.size()];
    r.episodes = episodes;
    r.seed = seed * 1000003u + static_cast<std::uint64_t>(i);
    r.label = "bench";
    r.keeper_policy = policy;
    list.push_back(r);
  }
  long played = 0;
  double dispatch_s = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = thread_cpu_s();
  for (int k = 0; k < rounds; ++k) {
    for (const auto& r : evaluator->evaluate(list)) played += static_cast<long>(r.durations_s.size());
    dispatch_s += mpi_eval.last_dispatch_s_per_batch() * ((requests + batch - 1) / batch);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = thread_cpu_s() - cpu0;
  const long batches = static_cast<long>(rounds) * ((requests + batch - 1) / batch);
  std::cout << fmt::format(
      "ranks {} jobs {} rank-evaluator {} batch {}: {} batches, {} episodes in {:.3f} s: {:.1f} episodes/s, "
      "{:.2f} us of wall per batch; rank 0's dispatching thread: {:.2f} us CPU per batch ({:.2f} us in its loop)\n",
      mpi ? mpi->size() : 1, jobs, inner, batch, batches, played, wall, played / wall, 1e6 * wall / batches,
      1e6 * cpu / batches, 1e6 * dispatch_s / batches);
  for (const auto& share : mpi_eval.shares()) {
    std::cout << fmt::format("  rank {}: {} batches, {} episodes\n", share.rank, share.batches, share.episodes);
  }
  return 0;
}
