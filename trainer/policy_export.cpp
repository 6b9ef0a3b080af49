// Genome <-> policy file mapping in the documented gene order (keeper, layer, row-major weights, biases).
#include "trainer/policy_export.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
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

/// Visits, in gene order, the slots of one keeper's layers that one tied network fills (`network` 0: the hold
/// network, i - 1: the pass to K_i), each with the factor its gene is multiplied by: per layer the weights row-major
/// (rows = that network's units, columns = its subject's inputs or its units of the layer below), then with biases the
/// hidden biases. The hold output bias, the chromosome's last gene, is not visited. `Layers` may be const.
template <typename Layers, typename Visit>
void visit_tied_slots(const GenomeLayout& layout, int network, Layers& layers, Visit&& visit) {
  const bool hold = network == 0;
  std::vector<int> below = hold ? layout.holder_inputs() : layout.teammate_inputs(network + 1);
  for (std::size_t l = 0; l < layers.size(); ++l) {
    auto& layer = layers[l];
    const bool last = l + 1 == layers.size();
    const int width = last ? 1 : layout.hidden_sizes[l];
    const double factor = last && !hold ? layout.pass_scale : 1.0;
    std::vector<int> units(static_cast<std::size_t>(width));
    std::iota(units.begin(), units.end(), network * width);
    for (const int u : units) {
      for (const int b : below) {
        visit(layer.weights[static_cast<std::size_t>(u) * static_cast<std::size_t>(layer.inputs) +
                            static_cast<std::size_t>(b)],
              factor);
      }
    }
    if (layout.biases && !last) {
      for (const int u : units) visit(layer.biases[static_cast<std::size_t>(u)], 1.0);
    }
    below = units;
  }
}

/// Fills one keeper's zero layers with the tied network whose genes start at `g` (the gene order in genome.hpp).
void fill_tied_layers(const GenomeLayout& layout, const std::vector<double>& genes, std::size_t g,
                      std::vector<keepaway::DenseLayer>& layers) {
  const std::size_t pass_start = g + layout.tied_network_genes(true) - (layout.biases ? 1 : 0);
  visit_tied_slots(layout, 0, layers, [&](double& slot, double factor) { slot = factor * genes[g++]; });
  for (int network = 1; network < layout.keepers; ++network) {
    std::size_t p = pass_start;
    visit_tied_slots(layout, network, layers, [&](double& slot, double factor) { slot = factor * genes[p++]; });
  }
  if (layout.biases) layers.back().biases[0] = genes[pass_start + layout.tied_network_genes(false)];
}

/// One keeper's genes read back from tied layers (the inverse of fill_tied_layers: the pass network from K2's units).
std::vector<double> tied_genes(const GenomeLayout& layout, const std::vector<keepaway::DenseLayer>& layers) {
  std::vector<double> genes;
  const auto read = [&](const double& slot, double factor) { genes.push_back(slot / factor); };
  visit_tied_slots(layout, 0, layers, read);
  visit_tied_slots(layout, 1, layers, read);
  if (layout.biases) genes.push_back(layers.back().biases[0]);
  return genes;
}

/// Same numbers within rounding (a pass scale divided out and multiplied back in need not give the file's bits).
bool same_within_rounding(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) {
           return std::abs(x - y) <= 1e-12 * std::max(1.0, std::abs(y));
         });
}

}  // namespace

keepaway::PolicyFile genome_to_policy(const GenomeLayout& layout, const Genome& genome,
                                      keepaway::Provenance provenance) {
  if (genome.genes.size() != layout.gene_count()) {
    throw std::invalid_argument("genome has " + std::to_string(genome.genes.size()) + " genes, the layout needs " +
                                std::to_string(layout.gene_count()));
  }
  const std::vector<int> sizes = layout.layer_sizes();
  keepaway::PolicyFile policy =
      keepaway::make_zero_policy(layout.keepers, layout.takers, std::vector<int>(sizes.begin() + 1, sizes.end() - 1));
  policy.activation = keepaway::Activation::kTanh;
  policy.output_activation = keepaway::Activation::kLinear;
  policy.input_scaling = trainer_input_scaling(layout);
  policy.provenance = std::move(provenance);
  const std::vector<double>& genes = genome.genes;
  std::size_t g = 0;
  for (keepaway::KeeperBlock& block : policy.blocks) {  // uniform 1..n
    if (layout.shared) g = 0;                           // every keeper reads the same genes
    if (layout.tied_passes) {
      fill_tied_layers(layout, genes, g, block.layers);
      g += layout.genes_per_keeper();
      continue;
    }
    for (keepaway::DenseLayer& layer : block.layers) {
      std::copy_n(genes.begin() + static_cast<std::ptrdiff_t>(g), layer.weights.size(), layer.weights.begin());
      g += layer.weights.size();
      if (layout.biases) {
        std::copy_n(genes.begin() + static_cast<std::ptrdiff_t>(g), layer.biases.size(), layer.biases.begin());
        g += layer.biases.size();
      }
    }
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
      genes = tied_genes(layout, block->layers);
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
  if (layout.tied_passes) {  // the genes read every slot a tied network fills: the file must hold nothing else
    const keepaway::PolicyFile again = genome_to_policy(layout, genome);
    for (const keepaway::KeeperBlock& block : again.blocks) {
      const std::vector<keepaway::DenseLayer>& file = policy.block_for(block.uniform)->layers;
      for (std::size_t l = 0; l < file.size(); ++l) {
        if (!same_within_rounding(block.layers[l].weights, file[l].weights) ||
            !same_within_rounding(block.layers[l].biases, file[l].biases)) {
          throw std::invalid_argument("keeper " + std::to_string(block.uniform) +
                                      "'s network is not a tied-pass one (the hold network on the holder's inputs, "
                                      "pass networks weighing each teammate's own inputs alike, zero elsewhere, no "
                                      "pass output bias)");
        }
      }
    }
  }
  return genome;
}

void write_genome_policy(const GenomeLayout& layout, const Genome& genome, const std::filesystem::path& path,
                         keepaway::Provenance provenance) {
  keepaway::save_policy_file(path, genome_to_policy(layout, genome, std::move(provenance)));
}

}  // namespace trainer
