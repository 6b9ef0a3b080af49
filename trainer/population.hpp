// Individual (a genome with its measured fitness) and Population, the GA's unit of work.
#pragma once

#include <cstdint>
#include <vector>

#include "trainer/genome.hpp"

namespace trainer {

/// A genome with the fitness measured for it.
struct Individual {
  std::uint64_t id = 0;  ///< unique within a run, in creation order
  int born = 0;          ///< generation it was created in (0 = pre-evolution)
  Genome genome;
  double fitness = 0.0;  ///< mean episode duration, s
  int episodes = 0;      ///< episodes that fitness is the mean of (0 = not evaluated)
  bool operator==(const Individual&) const = default;
};

/// The chromosomes of one generation.
using Population = std::vector<Individual>;

/// Indices of `pop` best first: more episodes first (in a race, those that got further; otherwise all are equal),
/// then higher fitness, then lower id (deterministic). Means over different episodes are not compared: with common
/// seeds a survivor's later episodes may be harder ones.
std::vector<std::size_t> rank_by_fitness(const Population& pop);

/// Adds a further measurement of the same chromosome: `into`'s fitness becomes the episode-weighted mean of both.
void pool_measurement(Individual& into, double fitness, int episodes);

/// Mean fitness of `pop`, s (0 when empty).
double mean_fitness(const Population& pop);

}  // namespace trainer
