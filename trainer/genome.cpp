// Genome layout arithmetic and random genomes.
#include "trainer/genome.hpp"

namespace trainer {

std::vector<int> GenomeLayout::layer_sizes() const {
  std::vector<int> sizes;
  sizes.push_back(inputs());
  for (const int h : hidden_sizes) sizes.push_back(tied_passes ? h * keepers : h);
  sizes.push_back(outputs());
  return sizes;
}

std::vector<int> GenomeLayout::teammate_inputs(int i) const {
  const int n = keepers;
  const int t = takers;
  const int k = i - 2;  // K2 is the first teammate of each group
  return {1 + k, n + t + k, 2 * n + 2 * t - 1 + k, 3 * n + 2 * t - 2 + k};
}

std::vector<int> GenomeLayout::holder_inputs() const {
  std::vector<int> own;
  own.push_back(0);
  for (int j = 0; j < takers; ++j) own.push_back(keepers + j);                   // d(K1, T_j)
  for (int j = 0; j < takers; ++j) own.push_back(2 * keepers + takers - 1 + j);  // d(T_j, C)
  return own;
}

std::size_t GenomeLayout::tied_network_genes(bool hold) const {
  std::size_t in = hold ? holder_inputs().size() : 4;
  std::size_t count = 0;
  for (const int h : hidden_sizes) {
    const auto out = static_cast<std::size_t>(h);
    count += in * out + (biases ? out : 0);
    in = out;
  }
  return count + in + (biases && hold ? 1 : 0);
}

std::size_t GenomeLayout::genes_per_keeper() const {
  if (tied_passes) return tied_network_genes(true) + tied_network_genes(false);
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
