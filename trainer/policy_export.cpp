// Genome <-> policy file mapping in the documented gene order (keeper, layer, row-major weights, biases).
#include "trainer/policy_export.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace trainer {

keepaway::InputScaling trainer_input_scaling(const GenomeLayout& layout) {
  const int n = layout.keepers;
  keepaway::InputScaling s;
  s.offset.assign(static_cast<std::size_t>(layout.inputs()), 0.0);
  s.scale.assign(static_cast<std::size_t>(layout.inputs()), 0.1);
  // The last n - 1 inputs are angles (FORMAT.md, group 7).
  for (int i = layout.inputs() - (n - 1); i < layout.inputs(); ++i) s.scale[static_cast<std::size_t>(i)] = 1.0 / 90.0;
  return s;
}

namespace {

/// The one layer of a tied-pass network from the genes at `g`: the hold weights on the holder's inputs, the pass
/// weights (times the layout's pass scale) on each teammate's inputs, zero elsewhere; the hold bias (the pass
/// biases 0).
keepaway::DenseLayer tied_layer(const GenomeLayout& layout, const std::vector<double>& genes, std::size_t g) {
  const auto in = static_cast<std::size_t>(layout.inputs());
  keepaway::DenseLayer layer;
  layer.inputs = layout.inputs();
  layer.outputs = layout.outputs();
  layer.weights.assign(in * static_cast<std::size_t>(layer.outputs), 0.0);
  layer.biases.assign(static_cast<std::size_t>(layer.outputs), 0.0);
  for (const int input : layout.holder_inputs()) layer.weights[static_cast<std::size_t>(input)] = genes[g++];
  for (int i = 2; i <= layout.keepers; ++i) {
    const std::vector<int> own = layout.teammate_inputs(i);
    for (std::size_t f = 0; f < own.size(); ++f) {
      layer.weights[static_cast<std::size_t>(i - 1) * in + static_cast<std::size_t>(own[f])] =
          layout.pass_scale * genes[g + f];
    }
  }
  if (layout.biases) layer.biases[0] = genes[g + 4];
  return layer;
}

/// One keeper's genes read back from a tied-pass layer (the inverse of tied_layer).
std::vector<double> tied_genes(const GenomeLayout& layout, const keepaway::DenseLayer& layer) {
  const auto in = static_cast<std::size_t>(layout.inputs());
  std::vector<double> genes;
  for (const int input : layout.holder_inputs()) genes.push_back(layer.weights[static_cast<std::size_t>(input)]);
  for (const int input : layout.teammate_inputs(2))
    genes.push_back(layer.weights[in + static_cast<std::size_t>(input)] / layout.pass_scale);
  if (layout.biases) genes.push_back(layer.biases[0]);
  return genes;
}

}  // namespace

keepaway::PolicyFile genome_to_policy(const GenomeLayout& layout, const Genome& genome,
                                      keepaway::Provenance provenance) {
  if (genome.genes.size() != layout.gene_count()) {
    throw std::invalid_argument("genome has " + std::to_string(genome.genes.size()) + " genes, the layout needs " +
                                std::to_string(layout.gene_count()));
  }
  keepaway::PolicyFile policy;
  policy.keepers = layout.keepers;
  policy.takers = layout.takers;
  policy.layer_sizes = layout.layer_sizes();
  policy.activation = keepaway::Activation::kTanh;
  policy.output_activation = keepaway::Activation::kLinear;
  policy.input_scaling = trainer_input_scaling(layout);
  policy.provenance = std::move(provenance);
  std::size_t g = 0;
  for (int k = 1; k <= layout.keepers; ++k) {
    if (layout.shared) g = 0;  // every keeper reads the same genes
    keepaway::KeeperBlock block;
    block.uniform = k;
    if (layout.tied_passes) {
      block.layers.push_back(tied_layer(layout, genome.genes, g));
      g += layout.genes_per_keeper();
      policy.blocks.push_back(std::move(block));
      continue;
    }
    for (std::size_t l = 0; l + 1 < policy.layer_sizes.size(); ++l) {
      keepaway::DenseLayer layer;
      layer.inputs = policy.layer_sizes[l];
      layer.outputs = policy.layer_sizes[l + 1];
      const auto w = static_cast<std::size_t>(layer.inputs) * static_cast<std::size_t>(layer.outputs);
      layer.weights.assign(genome.genes.begin() + static_cast<std::ptrdiff_t>(g),
                           genome.genes.begin() + static_cast<std::ptrdiff_t>(g + w));
      g += w;
      if (layout.biases) {
        const auto b = static_cast<std::size_t>(layer.outputs);
        layer.biases.assign(genome.genes.begin() + static_cast<std::ptrdiff_t>(g),
                            genome.genes.begin() + static_cast<std::ptrdiff_t>(g + b));
        g += b;
      } else {
        layer.biases.assign(static_cast<std::size_t>(layer.outputs), 0.0);
      }
      block.layers.push_back(std::move(layer));
    }
    policy.blocks.push_back(std::move(block));
  }
  return policy;
}

Genome policy_to_genome(const GenomeLayout& layout, const keepaway::PolicyFile& policy) {
  if (policy.keepers != layout.keepers || policy.takers != layout.takers ||
      policy.layer_sizes != layout.layer_sizes()) {
    throw std::invalid_argument("policy shape does not match the trainer's network layout");
  }
  Genome genome;
  for (int k = 1; k <= layout.keepers; ++k) {
    const keepaway::KeeperBlock* block = policy.block_for(k);
    if (block == nullptr) throw std::invalid_argument("policy has no block for keeper " + std::to_string(k));
    std::vector<double> genes;
    if (layout.tied_passes) {
      genes = tied_genes(layout, block->layers.front());
      const keepaway::DenseLayer again = tied_layer(layout, genes, 0);
      // Within rounding: a pass scale divided out and multiplied back in need not give the file's bits.
      const auto close = [](const std::vector<double>& a, const std::vector<double>& b) {
        return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) {
                 return std::abs(x - y) <= 1e-12 * std::max(1.0, std::abs(y));
               });
      };
      if (!close(again.weights, block->layers.front().weights) || again.biases != block->layers.front().biases) {
        throw std::invalid_argument("keeper " + std::to_string(k) +
                                    "'s network is not a tied-pass one (the hold row on the holder's inputs, pass "
                                    "rows weighing each teammate's own inputs alike, zero elsewhere, only the hold "
                                    "bias)");
      }
    } else {
      for (const keepaway::DenseLayer& layer : block->layers) {
        genes.insert(genes.end(), layer.weights.begin(), layer.weights.end());
        if (layout.biases) genes.insert(genes.end(), layer.biases.begin(), layer.biases.end());
      }
    }
    if (!layout.shared) {
      genome.genes.insert(genome.genes.end(), genes.begin(), genes.end());
    } else if (k == 1) {
      genome.genes = genes;
    } else if (genes != genome.genes) {
      throw std::invalid_argument("keeper " + std::to_string(k) +
                                  "'s network differs from keeper 1's, so the policy "
                                  "is not one shared network");
    }
  }
  if (genome.genes.size() != layout.gene_count()) throw std::invalid_argument("policy has the wrong gene count");
  return genome;
}

void write_genome_policy(const GenomeLayout& layout, const Genome& genome, const std::filesystem::path& path,
                         keepaway::Provenance provenance) {
  keepaway::save_policy_file(path, genome_to_policy(layout, genome, std::move(provenance)));
}

}  // namespace trainer
