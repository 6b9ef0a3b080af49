// Genetic operators: roulette-wheel or tournament selection, one-point crossover, Gaussian or Cauchy mutation with
// bound clamping.
#pragma once

#include <cstddef>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "trainer/genome.hpp"

namespace trainer {

/// Index drawn with probability fitness[i] / sum (negative fitness counts as 0; all zero: uniform).
std::size_t roulette_select(std::span<const double> fitness, std::mt19937_64& rng);

/// Tournament selection: the fittest of `size` indices drawn uniformly with replacement (ties: the first drawn).
/// Selection pressure set by `size` alone, whatever the spread of the fitness values.
std::size_t tournament_select(std::span<const double> fitness, int size, std::mt19937_64& rng);

/// One-point crossover: with probability `rate` the children swap tails after a cut point drawn uniformly in
/// [1, n-1] (returned, 0 = no crossover, children are copies). Parents must have equal length.
std::size_t one_point_crossover(const Genome& a, const Genome& b, double rate, std::mt19937_64& rng, Genome& child_a,
                                Genome& child_b);

/// Mutation: each gene independently with probability `rate` gets N(0, sigma) added and is clamped to bounds.
/// Returns the number of genes mutated.
std::size_t mutate_gaussian(Genome& genome, double rate, double sigma, const GeneBounds& bounds, std::mt19937_64& rng);

/// Step distribution of the mutation.
enum class MutationDistribution {
  kGaussian,  ///< N(0, sigma): the thesis's kind of step
  kCauchy,    ///< Cauchy(0, sigma): mostly steps of about sigma, with a heavy tail of large ones (Yao and Liu's
              ///< "fast" evolutionary programming), so one mutation can move a gene far without most children
              ///< being wrecked by large steps
};

/// "gaussian" / "cauchy" <-> the enum; the parser throws std::invalid_argument naming the allowed values.
MutationDistribution mutation_distribution_from_name(const std::string& name);
std::string mutation_distribution_name(MutationDistribution d);

/// Mutation: each gene independently with probability `rate` gets a step drawn from `distribution` (scale
/// `sigma`) added and is clamped to bounds. Returns the number of genes mutated.
std::size_t mutate(Genome& genome, MutationDistribution distribution, double rate, double sigma,
                   const GeneBounds& bounds, std::mt19937_64& rng);

}  // namespace trainer
