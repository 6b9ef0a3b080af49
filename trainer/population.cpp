// Ranking and summary statistics of a population.
#include "trainer/population.hpp"

#include <algorithm>
#include <numeric>

namespace trainer {

std::vector<std::size_t> rank_by_fitness(const Population& pop) {
  std::vector<std::size_t> order(pop.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&pop](std::size_t a, std::size_t b) {
    if (pop[a].episodes != pop[b].episodes) return pop[a].episodes > pop[b].episodes;
    if (pop[a].fitness != pop[b].fitness) return pop[a].fitness > pop[b].fitness;
    return pop[a].id < pop[b].id;
  });
  return order;
}

void pool_measurement(Individual& into, double fitness, int episodes) {
  const double n = static_cast<double>(into.episodes) + static_cast<double>(episodes);
  if (n > 0.0) into.fitness = (into.fitness * into.episodes + fitness * episodes) / n;
  into.episodes += episodes;
}

double mean_fitness(const Population& pop) {
  if (pop.empty()) return 0.0;
  double sum = 0.0;
  for (const Individual& ind : pop) sum += ind.fitness;
  return sum / static_cast<double>(pop.size());
}

}  // namespace trainer
