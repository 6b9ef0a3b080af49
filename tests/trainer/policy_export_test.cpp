// Tests of genome -> policy file mapping: gene order, biases, scaling, a shared network, tied passes (linear and with
// a hidden layer), a save/load round trip.
#include "trainer/policy_export.hpp"

#include <gtest/gtest.h>

#include <array>
#include <random>

#include "keepaway_agent/policy.hpp"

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

TEST(PolicyExport, TiedPassesWithAHiddenLayerGiveEachActionItsOwnSmallNetwork) {
  GenomeLayout layout{3, 2, {2}, true, true, true, 0.5};
  // Hold network: 2 x 5 weights, 2 biases, 2 output weights; pass network: 2 x 4, 2, 2; the hold output bias.
  ASSERT_EQ(layout.tied_network_genes(true), 15u);
  ASSERT_EQ(layout.tied_network_genes(false), 12u);
  ASSERT_EQ(layout.gene_count(), 27u);
  EXPECT_EQ(layout.layer_sizes(), (std::vector<int>{13, 6, 3}));
  const Genome g = numbered(27);
  const keepaway::PolicyFile p = genome_to_policy(layout, g);
  ASSERT_EQ(p.blocks.size(), 3u);
  const auto& hidden = p.block_for(3)->layers.at(0);
  const auto& out = p.block_for(3)->layers.at(1);
  const auto gene = [](int i) { return i / 1000.0; };
  // Each hidden unit reads its own subject's inputs only: units 0-1 the holder's, 2-3 K2's, 4-5 K3's.
  const std::array<std::vector<int>, 3> subject{std::vector<int>{0, 3, 4, 7, 8}, std::vector<int>{1, 5, 9, 11},
                                                std::vector<int>{2, 6, 10, 12}};
  for (int unit = 0; unit < 6; ++unit) {
    const std::vector<int>& own = subject.at(static_cast<std::size_t>(unit / 2));
    const int first = unit < 2 ? 5 * unit : 14 + 4 * (unit % 2);  // the pass units share genes 14..21
    for (int in = 0; in < 13; ++in) {
      const auto f = std::find(own.begin(), own.end(), in);
      const double want = f == own.end() ? 0.0 : gene(first + static_cast<int>(f - own.begin()));
      EXPECT_DOUBLE_EQ(hidden.weights.at(static_cast<std::size_t>(unit * 13 + in)), want)
          << "unit " << unit << ", input " << in;
    }
    EXPECT_DOUBLE_EQ(hidden.biases.at(static_cast<std::size_t>(unit)), gene(unit < 2 ? 10 + unit : 22 + unit % 2));
  }
  // The hold output reads the hold units; each pass output its teammate's units, times the pass scale; only the hold
  // output has a bias.
  const std::vector<double> want_out{gene(12),
                                     gene(13),
                                     0,
                                     0,
                                     0,
                                     0,  // hold
                                     0,
                                     0,
                                     0.5 * gene(24),
                                     0.5 * gene(25),
                                     0,
                                     0,  // pass to K2
                                     0,
                                     0,
                                     0,
                                     0,
                                     0.5 * gene(24),
                                     0.5 * gene(25)};  // pass to K3
  ASSERT_EQ(out.weights.size(), want_out.size());
  for (std::size_t i = 0; i < want_out.size(); ++i) EXPECT_DOUBLE_EQ(out.weights[i], want_out[i]) << "weight " << i;
  EXPECT_EQ(out.biases, (std::vector<double>{gene(26), 0.0, 0.0}));
  const Genome back = policy_to_genome(layout, p);
  ASSERT_EQ(back.genes.size(), g.genes.size());
  for (std::size_t i = 0; i < g.genes.size(); ++i) EXPECT_NEAR(back.genes[i], g.genes[i], 1e-15) << "gene " << i;

  // A weight from K2's input into K3's units breaks the tie and is refused.
  keepaway::PolicyFile untied = p;
  untied.blocks.at(0).layers.at(0).weights.at(4 * 13 + 1) = 0.5;
  EXPECT_THROW((void)policy_to_genome(layout, untied), std::invalid_argument);

  // What the layout can say that the linear one cannot: hold while the nearest taker is over 4 m away, or while no
  // teammate is open by 20 degrees; otherwise pass to an open one.
  GenomeLayout rule_layout = layout;
  rule_layout.pass_scale = 1.0;
  Genome rule;
  rule.genes.assign(27, 0.0);
  rule.genes[1] = 10.0;  // hold unit 0 on d(K1, T1) (x 0.1 per metre): tanh(d - 4)
  rule.genes[10] = -4.0;
  rule.genes[12] = 5.0;  // hold = 5 tanh(d - 4) + 5
  rule.genes[26] = 5.0;
  rule.genes[17] = 10.0;  // pass unit 0 on the open angle (x 1/90 per degree): tanh(10 (a - 20) / 90)
  rule.genes[22] = -10.0 * 20.0 / 90.0;
  rule.genes[24] = 5.0;  // pass = 5 tanh(...)
  const keepaway::PolicyFile rule_file = genome_to_policy(rule_layout, rule);
  keepaway::NeuralPolicy keeper(rule_file, 1, "rule");
  std::mt19937_64 rng(1);
  const auto state = [](double taker, double open_k2, double open_k3) {
    // d(K1,C), d(K1,K2), d(K1,K3), d(K1,T1), d(K1,T2), d(K2,C), d(K3,C), d(T1,C), d(T2,C), taker K2, K3, angle K2, K3
    return std::vector<double>{3, 8, 10, taker, 7, 6, 6, 4, 5, 5, 5, open_k2, open_k3};
  };
  EXPECT_EQ(keeper.choose(state(6.0, 40.0, 5.0), rng), 0) << "the nearest taker is far: hold";
  EXPECT_EQ(keeper.choose(state(2.0, 5.0, 40.0), rng), 2) << "a taker is close and K3 is open: pass to K3";
  EXPECT_EQ(keeper.choose(state(2.0, 5.0, 8.0), rng), 0) << "a taker is close but nobody is open: hold";
}

}  // namespace
}  // namespace trainer
