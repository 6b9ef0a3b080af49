// FinalBenchmark: a run's result against hand-coded on fresh, paired matches of one server, with 95 % CIs.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "trainer/duration_stats.hpp"
#include "trainer/evaluator.hpp"
#include "trainer/genome.hpp"

namespace trainer {

/// The evolved policy and hand-coded, each over the same matches (seeds) of one server.
struct BenchmarkResult {
  std::string server;  ///< "minisim" or "rcssserver"
  DurationStats evolved;
  DurationStats hand;
  double gain = 0.0;         ///< evolved mean / hand mean
  double diff_s = 0.0;       ///< evolved mean - hand mean
  double diff_ci95_s = 0.0;  ///< 95 % CI half-width of that difference (independent samples)
};
nlohmann::json to_json(const BenchmarkResult& r);

/// Plays `episodes` episodes of `genome` and of hand-coded each, spread over `matches` matches whose seeds come from
/// `seed` (the same seeds for both, and none the run used). Throws EvaluationError.
BenchmarkResult run_final_benchmark(Evaluator& evaluator, const std::string& server, const Genome& genome, int episodes,
                                    int matches, std::uint64_t seed);

}  // namespace trainer
