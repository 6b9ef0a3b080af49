// Genome (real genes with bounds) and the layout that maps genes onto every keeper's network weights.
//
// Chromosome layout: for keeper uniform 1..n in order, for each dense layer in order (inputs -> hidden... ->
// outputs), the weight matrix row-major (row r = weights into output unit r, `inputs` numbers per row), followed by
// the layer's biases when biases are evolved. 3v2 with no hidden layer and no biases: 3 x (3 x 13) = 117 genes.
// With a shared network (an extension) the chromosome is one keeper's network, used by every keeper: 39 genes.
// With tied passes (an extension) a network is one small network per action, each reading only its subject's inputs:
// the hold network's genes (on the holder's inputs), then the pass network's (shared by every teammate), the hold
// output bias last; linear, that is the hold weights, the 4 pass weights, then the hold bias (policies/FORMAT.md).
#pragma once

#include <cstddef>
#include <random>
#include <vector>

namespace trainer {

/// Closed interval every gene lives in.
struct GeneBounds {
  double lo = -1.0;  ///< lower bound (weight units)
  double hi = 1.0;   ///< upper bound
  bool operator==(const GeneBounds&) const = default;
};

/// A chromosome: real-valued genes.
struct Genome {
  std::vector<double> genes;
  bool operator==(const Genome&) const = default;
};

/// Shape of the keepers' networks that a chromosome encodes.
struct GenomeLayout {
  int keepers = 3;                ///< n
  int takers = 2;                 ///< t
  std::vector<int> hidden_sizes;  ///< hidden layer widths (empty: a single linear layer)
  bool biases = false;            ///< biases are genes too (otherwise fixed at 0)
  bool shared = false;            ///< one network for every keeper (an extension; the thesis: one per keeper)
  /// An extension: each action is scored by its own small network (hidden_sizes wide, one output) from its own
  /// subject's inputs, holding from the ball holder's (holder_inputs), every pass with one shared network from its
  /// teammate's (teammate_inputs), so every teammate is weighed alike. The file's network holds them side by side:
  /// each hidden layer n times as wide, zero between them. Only the hold network has an output bias (a common pass
  /// bias would only shift the hold score). 3v2 linear: 5 + 4 genes (+ the hold bias with --biases) a network
  /// instead of 39 (+ 3).
  bool tied_passes = false;
  /// With tied passes (an extension): the file's pass-network output weights are this times their genes (1: the
  /// genes). A small scale makes the pass scores tie-breakers next to the hold score, so whether to hold is the sign
  /// of the hold score alone and whom to pass to the pass network alone: the two no longer trade off through one set
  /// of magnitudes.
  double pass_scale = 1.0;
  bool operator==(const GenomeLayout&) const = default;

  /// Network inputs: 4n + 2t - 3.
  int inputs() const { return 4 * keepers + 2 * takers - 3; }
  /// Network outputs: n (hold, pass to K2..Kn).
  int outputs() const { return keepers; }
  /// Layer sizes: inputs, hidden..., outputs (with tied passes each hidden width n times hidden_sizes').
  std::vector<int> layer_sizes() const;
  /// The inputs that describe teammate K_i, i = 2..n, in the order the tied pass weights use them: d(K1, K_i),
  /// d(K_i, C), min_j d(K_i, T_j), min_j ang(K_i, K1, T_j) (policies/FORMAT.md).
  std::vector<int> teammate_inputs(int i) const;
  /// The inputs that describe no teammate, in input order: d(K1, C), d(K1, T_j), d(T_j, C) (1 + 2t of them).
  std::vector<int> holder_inputs() const;
  /// With tied passes: genes of the hold network (hold) or of the pass network every teammate shares.
  std::size_t tied_network_genes(bool hold) const;
  /// Genes of one keeper's network.
  std::size_t genes_per_keeper() const;
  /// Genes of the whole chromosome.
  std::size_t gene_count() const { return genes_per_keeper() * static_cast<std::size_t>(shared ? 1 : keepers); }
};

/// A genome of `count` genes drawn uniformly within bounds.
Genome random_genome(std::size_t count, const GeneBounds& bounds, std::mt19937_64& rng);

}  // namespace trainer
