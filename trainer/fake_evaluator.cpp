// FakeEvaluator: episode durations from a quadratic bowl over the genes plus seeded Gaussian noise.
#include "trainer/fake_evaluator.hpp"

#include <algorithm>
#include <random>

namespace trainer {

double FakeEvaluator::expected_duration_s(const Genome& genome) const {
  if (genome.genes.empty()) return options_.base_s;
  double sq = 0.0;
  for (const double g : genome.genes) sq += (g - options_.target) * (g - options_.target);
  const double mean_sq = sq / static_cast<double>(genome.genes.size());
  return options_.base_s + options_.span_s * std::max(0.0, 1.0 - mean_sq);
}

std::vector<EvalResult> FakeEvaluator::evaluate(std::span<const EvalRequest> requests) {
  std::vector<EvalResult> results(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const EvalRequest& r = requests[i];
    if (r.genome == nullptr || r.episodes < 1 || !r.keeper_policy.empty()) {
      throw EvaluationError("fake evaluator: bad request " + r.label + " (it plays genomes only)");
    }
    const double mean = expected_duration_s(*r.genome);
    std::mt19937_64 rng(r.seed);
    std::normal_distribution<double> noise(0.0, options_.noise_s);
    results[i].durations_s.reserve(static_cast<std::size_t>(r.episodes));
    for (int e = 0; e < r.episodes; ++e) {
      const double d = options_.noise_s > 0.0 ? mean + noise(rng) : mean;
      results[i].durations_s.push_back(std::max(0.1, d));
    }
  }
  return results;
}

}  // namespace trainer
