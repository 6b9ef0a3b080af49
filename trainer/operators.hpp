// Genetic operators: roulette-wheel selection, one-point crossover, Gaussian mutation with bound clamping.
#pragma once

#include <cstddef>
#include <random>
#include <span>
#include <vector>

#include "trainer/genome.hpp"

namespace trainer {

/// Index drawn with probability fitness[i] / sum (negative fitness counts as 0; all zero: uniform).
std::size_t roulette_select(std::span<const double> fitness, std::mt19937_64& rng);

/// One-point crossover: with probability `rate` the children swap tails after a cut point drawn uniformly in
/// [1, n-1] (returned, 0 = no crossover, children are copies). Parents must have equal length.
std::size_t one_point_crossover(const Genome& a, const Genome& b, double rate, std::mt19937_64& rng,
                                Genome& child_a, Genome& child_b);

/// Mutation: each gene independently with probability `rate` gets N(0, sigma) added and is clamped to bounds.
/// Returns the number of genes mutated.
std::size_t mutate_gaussian(Genome& genome, double rate, double sigma, const GeneBounds& bounds,
                            std::mt19937_64& rng);

}  // namespace trainer
