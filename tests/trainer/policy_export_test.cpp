// Tests of genome -> policy file mapping: gene order, biases, scaling, a shared network, tied passes, a save/load
// round trip.
#include "trainer/policy_export.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numeric>

#include <unistd.h>

namespace trainer {
namespace {

Genome numbered(std::size_t n) {
  Genome g;
  g.genes.resize(n);
  std::iota(g.genes.begin(), g.genes.end(), 0.0);
  for (double& x : g.genes) x /= 1000.0;
  return g;
}

TEST(PolicyExport, GeneOrderIsKeeperThenRowMajorWeights) {
  const GenomeLayout layout;
  const Genome g = numbered(117);
  const keepaway::PolicyFile p = genome_to_policy(layout, g);
  ASSERT_EQ(p.blocks.size(), 3u);
  EXPECT_EQ(p.layer_sizes, (std::vector<int>{13, 3}));
  const auto& k2 = p.block_for(2)->layers.at(0);
  EXPECT_DOUBLE_EQ(k2.weights.at(0), 39 / 1000.0);              // keeper 2 starts at gene 39
  EXPECT_DOUBLE_EQ(k2.weights.at(13 + 4), (39 + 17) / 1000.0);  // row 1 (pass to K2), input 4
  EXPECT_EQ(k2.biases, (std::vector<double>{0.0, 0.0, 0.0}));
  ASSERT_TRUE(p.input_scaling.has_value());
  EXPECT_DOUBLE_EQ(p.input_scaling->scale.at(0), 0.1);
  EXPECT_DOUBLE_EQ(p.input_scaling->scale.at(12), 1.0 / 90.0);
  EXPECT_DOUBLE_EQ(p.input_scaling->scale.at(10), 0.1);
  EXPECT_EQ(policy_to_genome(layout, p), g);
  EXPECT_THROW(genome_to_policy(layout, numbered(116)), std::invalid_argument);
}

TEST(PolicyExport, BiasesAndHiddenLayersRoundTripThroughAFile) {
  GenomeLayout layout;
  layout.biases = true;
  layout.hidden_sizes = {4};
  const Genome g = numbered(layout.gene_count());
  keepaway::Provenance prov;
  prov.trainer_seed = 5;
  prov.fitness = 12.5;
  const auto path =
      std::filesystem::temp_directory_path() / ("trainer_policy_test_" + std::to_string(::getpid()) + ".json");
  write_genome_policy(layout, g, path, prov);
  const keepaway::PolicyFile loaded = keepaway::load_policy_file(path);
  std::filesystem::remove(path);
  EXPECT_EQ(loaded.layer_sizes, (std::vector<int>{13, 4, 3}));
  EXPECT_EQ(loaded.provenance.trainer_seed, std::optional<std::uint64_t>(5));
  EXPECT_EQ(policy_to_genome(layout, loaded), g);
  EXPECT_DOUBLE_EQ(loaded.block_for(1)->layers.at(0).biases.at(0), 52 / 1000.0);  // after 13 x 4 weights
}

TEST(PolicyExport, GeneCountsAreThoseOfTheFormatTable) {
  GenomeLayout layout;  // policies/FORMAT.md, "The trainer's chromosome"
  EXPECT_EQ(layout.gene_count(), 117u);
  layout.biases = true;
  EXPECT_EQ(layout.gene_count(), 126u);
  layout.biases = false;
  layout.hidden_sizes = {8};
  EXPECT_EQ(layout.gene_count(), 384u);
  layout.biases = true;
  EXPECT_EQ(layout.gene_count(), 417u);
  layout.shared = true;
  EXPECT_EQ(layout.gene_count(), 139u);
  // Keeper 1's output layer: hidden weights and biases first, then the output weights, row = action.
  const Genome g = numbered(139);
  const keepaway::PolicyFile p = genome_to_policy(layout, g);
  const auto& out = p.block_for(2)->layers.at(1);
  EXPECT_DOUBLE_EQ(out.weights.at(0), (13 * 8 + 8) / 1000.0);
  EXPECT_DOUBLE_EQ(out.biases.at(2), 138 / 1000.0);
}

TEST(PolicyExport, ASharedNetworkIsOneBlockOfGenesThatEveryKeeperUses) {
  GenomeLayout layout;
  layout.biases = true;
  layout.shared = true;
  ASSERT_EQ(layout.gene_count(), 42u);
  const Genome g = numbered(42);
  const keepaway::PolicyFile p = genome_to_policy(layout, g);
  ASSERT_EQ(p.blocks.size(), 3u);
  for (int k = 1; k <= 3; ++k) {
    const auto& layer = p.block_for(k)->layers.at(0);
    EXPECT_DOUBLE_EQ(layer.weights.at(3), 3 / 1000.0) << "keeper " << k;
    EXPECT_DOUBLE_EQ(layer.biases.at(0), 39 / 1000.0) << "keeper " << k;
  }
  EXPECT_EQ(policy_to_genome(layout, p), g);

  GenomeLayout separate = layout;
  separate.shared = false;
  keepaway::PolicyFile differs = genome_to_policy(separate, numbered(separate.gene_count()));
  try {
    (void)policy_to_genome(layout, differs);
    ADD_FAILURE() << "keepers with different networks were read as one shared network";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("keeper 2"), std::string::npos) << e.what();
  }
}

TEST(PolicyExport, TiedPassesWeighEachTeammatesOwnInputsAlike) {
  GenomeLayout layout;
  layout.biases = true;
  layout.tied_passes = true;
  EXPECT_EQ(layout.holder_inputs(), (std::vector<int>{0, 3, 4, 7, 8}));   // FORMAT.md's groups 1, 3, 5
  EXPECT_EQ(layout.teammate_inputs(2), (std::vector<int>{1, 5, 9, 11}));  // groups 2, 4, 6, 7
  EXPECT_EQ(layout.teammate_inputs(3), (std::vector<int>{2, 6, 10, 12}));
  ASSERT_EQ(layout.genes_per_keeper(), 10u);  // 5 hold weights, 4 pass weights, the hold bias
  ASSERT_EQ(layout.gene_count(), 30u);
  const Genome g = numbered(30);
  const keepaway::PolicyFile p = genome_to_policy(layout, g);
  const auto& k2 = p.block_for(2)->layers.at(0);  // genes 10..19
  const std::vector<int> hold{0, 3, 4, 7, 8};
  const std::vector<int> to_k2{1, 5, 9, 11};
  const std::vector<int> to_k3{2, 6, 10, 12};
  const auto gene_at = [](const std::vector<int>& inputs, int in, int first) {
    const auto f = std::find(inputs.begin(), inputs.end(), in);
    return f == inputs.end() ? 0.0 : static_cast<double>(first + (f - inputs.begin())) / 1000.0;
  };
  for (int in = 0; in < 13; ++in) {
    EXPECT_DOUBLE_EQ(k2.weights.at(in), gene_at(hold, in, 10)) << "hold, input " << in;
    EXPECT_DOUBLE_EQ(k2.weights.at(13 + in), gene_at(to_k2, in, 15)) << "pass to K2, input " << in;
    EXPECT_DOUBLE_EQ(k2.weights.at(26 + in), gene_at(to_k3, in, 15)) << "pass to K3, input " << in;
  }
  EXPECT_EQ(k2.biases, (std::vector<double>{19 / 1000.0, 0.0, 0.0}));
  EXPECT_EQ(policy_to_genome(layout, p), g);

  // A network that is not of this shape is refused, naming the keeper.
  keepaway::PolicyFile untied = p;
  untied.blocks.at(2).layers.at(0).weights.at(26 + 0) = 0.5;
  try {
    (void)policy_to_genome(layout, untied);
    ADD_FAILURE() << "an untied network was read as a tied one";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("keeper 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tied-pass"), std::string::npos) << e.what();
  }
  // A pass scale multiplies the pass weights only, and reading the file back divides it out.
  GenomeLayout scaled = layout;
  scaled.pass_scale = 0.01;
  const keepaway::PolicyFile ps = genome_to_policy(scaled, g);
  const auto& s2 = ps.block_for(2)->layers.at(0);
  for (int in = 0; in < 13; ++in) {
    EXPECT_DOUBLE_EQ(s2.weights.at(in), k2.weights.at(in)) << "hold, input " << in;
    EXPECT_DOUBLE_EQ(s2.weights.at(13 + in), 0.01 * k2.weights.at(13 + in)) << "pass to K2, input " << in;
    EXPECT_DOUBLE_EQ(s2.weights.at(26 + in), 0.01 * k2.weights.at(26 + in)) << "pass to K3, input " << in;
  }
  EXPECT_EQ(s2.biases, k2.biases);
  const Genome back = policy_to_genome(scaled, ps);
  ASSERT_EQ(back.genes.size(), g.genes.size());
  for (std::size_t i = 0; i < g.genes.size(); ++i) EXPECT_NEAR(back.genes[i], g.genes[i], 1e-15) << "gene " << i;

  // 4v3: 19 inputs; K4's inputs are the third of each teammate group, the holder has 1 + 2 x 3.
  GenomeLayout four{4, 3, {}, false, true, true};
  EXPECT_EQ(four.teammate_inputs(4), (std::vector<int>{3, 9, 15, 18}));
  EXPECT_EQ(four.holder_inputs(), (std::vector<int>{0, 4, 5, 6, 10, 11, 12}));
  EXPECT_EQ(four.gene_count(), 7u + 4u);
}

}  // namespace
}  // namespace trainer
