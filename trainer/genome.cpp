// Genome layout arithmetic and random genomes.
#include "trainer/genome.hpp"

namespace trainer {

std::vector<int> GenomeLayout::layer_sizes() const {
  std::vector<int> sizes;
  sizes.push_back(inputs());
  sizes.insert(sizes.end(), hidden_sizes.begin(), hidden_sizes.end());
  sizes.push_back(outputs());
  return sizes;
}

std::size_t GenomeLayout::genes_per_keeper() const {
  const std::vector<int> sizes = layer_sizes();
  std::size_t count = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    const auto in = static_cast<std::size_t>(sizes[l]);
    const auto out = static_cast<std::size_t>(sizes[l + 1]);
    count += in * out + (biases ? out : 0);
  }
  return count;
}

Genome random_genome(std::size_t count, const GeneBounds& bounds, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uniform(bounds.lo, bounds.hi);
  Genome genome;
  genome.genes.resize(count);
  for (double& g : genome.genes) g = uniform(rng);
  return genome;
}

}  // namespace trainer
