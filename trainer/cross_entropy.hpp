// Cross-entropy breeding (an extension): a diagonal Gaussian fitted to a generation's fittest, sampled for the next.
#pragma once

#include <limits>
#include <optional>
#include <random>
#include <vector>

#include "trainer/genome.hpp"
#include "trainer/population.hpp"

namespace trainer {

/// Independent normal distribution per gene.
struct GeneDistribution {
  std::vector<double> mean;
  std::vector<double> sigma;
};

/// Mean and standard deviation, per gene, of the `elite` fittest of `pop` (ranked as rank_by_fitness), each sigma
/// raised by `sigma_floor` so the search keeps exploring when the elite agree, then held to at most `sigma_cap` so
/// it narrows when noise keeps the elite spread out. Throws std::invalid_argument when `elite` is not in
/// 1..pop.size(), the genomes differ in length, `sigma_floor` is negative or `sigma_cap` is not positive.
GeneDistribution fit_elite(const Population& pop, int elite, double sigma_floor,
                           double sigma_cap = std::numeric_limits<double>::infinity());

/// A value of `generation` (1..generations), the sigma floor's or cap's: `start` when `end` is unset, else linear
/// from `start` at generation 1 to `end` at `generations` (and `end` after it).
double linear_schedule_at(double start, std::optional<double> end, int generation, int generations);

/// A genome drawn from `d`, every gene clamped to `bounds`.
Genome sample_genome(const GeneDistribution& d, const GeneBounds& bounds, std::mt19937_64& rng);

/// The distribution's mean as a genome, clamped to `bounds`.
Genome mean_genome(const GeneDistribution& d, const GeneBounds& bounds);

}  // namespace trainer
