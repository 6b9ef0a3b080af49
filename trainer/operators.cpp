// Roulette-wheel or tournament selection, one-point crossover and Gaussian or Cauchy mutation; every draw from the
// caller's stream.
#include "trainer/operators.hpp"

#include <algorithm>
#include <stdexcept>

namespace trainer {

std::size_t roulette_select(std::span<const double> fitness, std::mt19937_64& rng) {
  if (fitness.empty()) throw std::invalid_argument("roulette_select: empty population");
  double total = 0.0;
  for (const double f : fitness) total += std::max(f, 0.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double u = uniform(rng);
  if (!(total > 0.0)) {
    const auto i = static_cast<std::size_t>(u * static_cast<double>(fitness.size()));
    return std::min(i, fitness.size() - 1);
  }
  const double target = u * total;
  double acc = 0.0;
  std::size_t last_positive = 0;
  for (std::size_t i = 0; i < fitness.size(); ++i) {
    const double f = std::max(fitness[i], 0.0);
    if (f <= 0.0) continue;
    acc += f;
    last_positive = i;
    if (target < acc) return i;
  }
  return last_positive;  // rounding: u*total landed on the very end
}

std::size_t tournament_select(std::span<const double> fitness, int size, std::mt19937_64& rng) {
  if (fitness.empty()) throw std::invalid_argument("tournament_select: empty population");
  if (size < 1) throw std::invalid_argument("tournament_select: size must be at least 1");
  std::uniform_int_distribution<std::size_t> pick(0, fitness.size() - 1);
  std::size_t best = pick(rng);
  for (int i = 1; i < size; ++i) {
    const std::size_t c = pick(rng);
    if (fitness[c] > fitness[best]) best = c;
  }
  return best;
}

std::size_t one_point_crossover(const Genome& a, const Genome& b, double rate, std::mt19937_64& rng, Genome& child_a,
                                Genome& child_b) {
  if (a.genes.size() != b.genes.size()) throw std::invalid_argument("one_point_crossover: parents differ in length");
  child_a = a;
  child_b = b;
  const std::size_t n = a.genes.size();
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  if (n < 2 || !(uniform(rng) < rate)) return 0;
  std::uniform_int_distribution<std::size_t> cut_dist(1, n - 1);
  const std::size_t cut = cut_dist(rng);
  for (std::size_t i = cut; i < n; ++i) {
    child_a.genes[i] = b.genes[i];
    child_b.genes[i] = a.genes[i];
  }
  return cut;
}

namespace {

/// Each gene with probability `rate` gets `step(rng)` added, clamped to bounds; returns how many were mutated.
template <typename Step>
std::size_t mutate_with(Genome& genome, double rate, Step step, const GeneBounds& bounds, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::size_t mutated = 0;
  for (double& g : genome.genes) {
    if (!(uniform(rng) < rate)) continue;
    g = std::clamp(g + step(rng), bounds.lo, bounds.hi);
    ++mutated;
  }
  return mutated;
}

}  // namespace

std::size_t mutate_gaussian(Genome& genome, double rate, double sigma, const GeneBounds& bounds, std::mt19937_64& rng) {
  return mutate_with(genome, rate, std::normal_distribution<double>(0.0, sigma), bounds, rng);
}

MutationDistribution mutation_distribution_from_name(const std::string& name) {
  if (name == "gaussian") return MutationDistribution::kGaussian;
  if (name == "cauchy") return MutationDistribution::kCauchy;
  throw std::invalid_argument("--mutation-distribution " + name + " is not known (allowed: gaussian, cauchy)");
}

std::string mutation_distribution_name(MutationDistribution d) {
  return d == MutationDistribution::kCauchy ? "cauchy" : "gaussian";
}

std::size_t mutate(Genome& genome, MutationDistribution distribution, double rate, double sigma,
                   const GeneBounds& bounds, std::mt19937_64& rng) {
  if (distribution == MutationDistribution::kGaussian) return mutate_gaussian(genome, rate, sigma, bounds, rng);
  return mutate_with(genome, rate, std::cauchy_distribution<double>(0.0, sigma), bounds, rng);
}

}  // namespace trainer
