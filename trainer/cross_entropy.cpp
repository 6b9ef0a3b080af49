// Cross-entropy breeding: elite fit and sampling; every draw from the caller's stream, so a seed repeats a run.
#include "trainer/cross_entropy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trainer {

GeneDistribution fit_elite(const Population& pop, int elite, double sigma_floor, double sigma_cap) {
  if (elite < 1 || static_cast<std::size_t>(elite) > pop.size()) {
    throw std::invalid_argument("fit_elite: elite " + std::to_string(elite) + " is not in 1.." +
                                std::to_string(pop.size()));
  }
  if (!(sigma_floor >= 0.0) || !std::isfinite(sigma_floor)) {
    throw std::invalid_argument("fit_elite: sigma floor must be a finite number >= 0");
  }
  if (!(sigma_cap > 0.0)) throw std::invalid_argument("fit_elite: sigma cap must be > 0");
  const auto order = rank_by_fitness(pop);
  const std::size_t n = pop[order.front()].genome.genes.size();
  GeneDistribution d{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  for (int e = 0; e < elite; ++e) {
    const auto& g = pop[order[static_cast<std::size_t>(e)]].genome.genes;
    if (g.size() != n) throw std::invalid_argument("fit_elite: genomes of different lengths");
    for (std::size_t j = 0; j < n; ++j) d.mean[j] += g[j];
  }
  for (double& m : d.mean) m /= elite;
  for (int e = 0; e < elite; ++e) {
    const auto& g = pop[order[static_cast<std::size_t>(e)]].genome.genes;
    for (std::size_t j = 0; j < n; ++j) d.sigma[j] += (g[j] - d.mean[j]) * (g[j] - d.mean[j]);
  }
  for (double& s : d.sigma) s = std::min(std::sqrt(s / elite) + sigma_floor, sigma_cap);
  return d;
}

double linear_schedule_at(double start, std::optional<double> end, int generation, int generations) {
  if (!end) return start;
  if (generations <= 1) return *end;
  const double t = std::clamp(static_cast<double>(generation - 1) / static_cast<double>(generations - 1), 0.0, 1.0);
  return std::lerp(start, *end, t);  // exactly `end` at t = 1
}

Genome sample_genome(const GeneDistribution& d, const GeneBounds& bounds, std::mt19937_64& rng) {
  std::normal_distribution<double> unit(0.0, 1.0);
  Genome g;
  g.genes.resize(d.mean.size());
  for (std::size_t j = 0; j < d.mean.size(); ++j) {
    g.genes[j] = std::clamp(d.mean[j] + d.sigma[j] * unit(rng), bounds.lo, bounds.hi);
  }
  return g;
}

Genome mean_genome(const GeneDistribution& d, const GeneBounds& bounds) {
  Genome g;
  g.genes.reserve(d.mean.size());
  for (const double m : d.mean) g.genes.push_back(std::clamp(m, bounds.lo, bounds.hi));
  return g;
}

}  // namespace trainer
