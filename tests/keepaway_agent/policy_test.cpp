// Tests of the keeper policies: hand-coded decisions on constructed states, random, and the network forward pass.
#include "keepaway_agent/policy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace keepaway {
namespace {

StatePositions classic_3v2() {
  StatePositions pos;
  pos.keepers = {{-6, 0}, {2, 0}, {2, 6}};
  pos.k1 = 1;
  pos.takers = {{6, 3}, {2, -3}};
  return pos;
}

TEST(HandCodedPolicy, PassesToTheBestScoringTeammateWhenATakerIsClose) {
  // T1 at 3 m; pass K2 = 4 x 5 + 53.13 = 73.1 < 90; pass K3 = 4 x sqrt(73) + 90 = 124.2 > 90: pass to K3 (action 2).
  HandCodedPolicy p(3, 2);
  std::mt19937_64 rng(1);
  EXPECT_EQ(p.choose(compute_state_features(classic_3v2()).values, rng), 2);
}

TEST(HandCodedPolicy, HoldsWhenNoTakerWithinFiveMetres) {
  StatePositions pos = classic_3v2();
  pos.takers = {{7.1, 0}, {2, 5.01}};  // 5.1 m and 5.01 m from K1
  HandCodedPolicy p(3, 2);
  std::mt19937_64 rng(1);
  EXPECT_EQ(p.choose(compute_state_features(pos).values, rng), 0);
}

TEST(HandCodedPolicy, HoldsWhenEveryPassScoresBelowOrEqualNinety) {
  std::vector<double> f(13, 0.0);
  f[3] = 2.0;  // T1 within 5 m
  f[9] = 10.0;
  f[11] = 50.0;  // K2: 4 x 10 + 50 = 90, a tie goes to hold
  f[10] = 5.0;
  f[12] = 60.0;  // K3: 80
  HandCodedPolicy p(3, 2);
  std::mt19937_64 rng(1);
  EXPECT_EQ(p.choose(f, rng), 0);
  f[11] = 50.5;  // K2 now 90.5
  EXPECT_EQ(p.choose(f, rng), 1);
  f[10] = 6.0;  // K3: 84 < 90.5
  EXPECT_EQ(p.choose(f, rng), 1);
  f[12] = 70.0;  // K3: 94
  EXPECT_EQ(p.choose(f, rng), 2);
}

TEST(HandCodedPolicy, Works4v3) {
  std::vector<double> f(19, 0.0);
  const FeatureLayout L{4, 3};
  f[static_cast<std::size_t>(L.d_k1_t(1))] = 1.0;
  f[static_cast<std::size_t>(L.min_dist_k_t(4))] = 25.0;  // 100 > 90
  HandCodedPolicy p(4, 3);
  std::mt19937_64 rng(1);
  EXPECT_EQ(p.choose(f, rng), 3);
  EXPECT_THROW(p.choose(std::vector<double>(13, 0.0), rng), std::invalid_argument);
}

TEST(RandomPolicy, IsUniformAndRepeatsForASeed) {
  RandomPolicy p(3);
  std::vector<double> f(13, 0.0);
  std::mt19937_64 a(42), b(42);
  int counts[3] = {0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    const int x = p.choose(f, a);
    ASSERT_GE(x, 0);
    ASSERT_LT(x, 3);
    ++counts[x];
    EXPECT_EQ(p.choose(f, b), x);
  }
  for (int c : counts) {
    EXPECT_GT(c, 850);
    EXPECT_LT(c, 1150);
  }
}

PolicyFile two_layer_policy() {
  PolicyFile pf = make_zero_policy(3, 2, {2});
  InputScaling s;
  s.offset.assign(13, 1.0);
  s.scale.assign(13, 0.5);
  pf.input_scaling = s;
  for (auto& b : pf.blocks) {
    auto& h = b.layers[0];  // 2 x 13
    h.weights[0 * 13 + 0] = 1.0;
    h.weights[1 * 13 + 3] = 2.0;
    h.biases = {0.0, -1.0};
    auto& o = b.layers[1];  // 3 x 2
    o.weights = {1, 0, 0, 1, -1, -1};
    o.biases = {0.0, 0.1, 0.0};
  }
  pf.blocks[1].layers[1].biases = {0.0, 0.0, 5.0};  // keeper 2's own block prefers action 2
  return pf;
}

TEST(NeuralPolicy, ForwardPassMatchesHandComputation) {
  const PolicyFile pf = two_layer_policy();
  NeuralPolicy k1(pf, 1, "nn:test");
  std::vector<double> x(13, 0.0);
  x[0] = 3.0;  // scaled (3-1)*0.5 = 1 -> h0 = tanh(1)
  x[3] = 2.0;  // scaled 0.5 -> 2*0.5 - 1 = 0 -> h1 = 0
  const Eigen::VectorXd& y = k1.forward(x);
  ASSERT_EQ(y.size(), 3);
  EXPECT_NEAR(y[0], std::tanh(1.0), 1e-12);
  EXPECT_NEAR(y[1], 0.1, 1e-12);
  EXPECT_NEAR(y[2], -std::tanh(1.0), 1e-12);
  std::mt19937_64 rng(1);
  EXPECT_EQ(k1.choose(x, rng), 0);
  x[3] = 4.0;  // scaled 1.5 -> 3 - 1 = 2 -> h1 = tanh(2); y1 = tanh(2) + 0.1 > tanh(1)
  EXPECT_NEAR(k1.forward(x)[1], std::tanh(2.0) + 0.1, 1e-12);
  EXPECT_EQ(k1.choose(x, rng), 1);
  NeuralPolicy k2(pf, 2, "nn:test");
  EXPECT_EQ(k2.choose(x, rng), 2);
  EXPECT_THROW(k1.forward(std::vector<double>(12, 0.0)), std::invalid_argument);
  EXPECT_THROW(NeuralPolicy(pf, 4, "nn:test"), std::invalid_argument);
}

TEST(NeuralPolicy, ActivationsAndTiesToHold) {
  PolicyFile pf = make_zero_policy(2, 1);  // 7 inputs, 2 outputs, no hidden layer
  pf.output_activation = Activation::kRelu;
  for (auto& b : pf.blocks) b.layers[0].weights[1 * 7 + 4] = 1.0;
  NeuralPolicy p(pf, 1, "nn:x");
  std::vector<double> x(7, 0.0);
  std::mt19937_64 rng(1);
  x[4] = -3.0;  // relu -> both outputs 0: tie goes to hold
  EXPECT_EQ(p.choose(x, rng), 0);
  x[4] = 0.25;
  EXPECT_EQ(p.choose(x, rng), 1);
  pf.output_activation = Activation::kSigmoid;
  NeuralPolicy s(pf, 2, "nn:x");
  EXPECT_NEAR(s.forward(x)[1], 1.0 / (1.0 + std::exp(-0.25)), 1e-12);
  EXPECT_NEAR(s.forward(x)[0], 0.5, 1e-12);
}

TEST(MakePolicy, BuildsEachKindAndRefusesBadSpecs) {
  EXPECT_EQ(make_policy("hold", 3, 2, 1)->name(), "hold");
  EXPECT_EQ(make_policy("random", 3, 2, 1)->name(), "random");
  EXPECT_EQ(make_policy("hand", 3, 2, 1)->name(), "hand");
  EXPECT_THROW(make_policy("greedy", 3, 2, 1), std::invalid_argument);
  EXPECT_THROW(make_policy("nn:", 3, 2, 1), std::invalid_argument);
  const auto path = std::filesystem::temp_directory_path() / ("ka_make_policy_" + std::to_string(::getpid()) + ".json");
  save_policy_file(path, two_layer_policy());
  EXPECT_EQ(make_policy("nn:" + path.string(), 3, 2, 3)->name(), "nn:" + path.string());
  EXPECT_THROW(make_policy("nn:" + path.string(), 4, 3, 1), PolicyFileError);
  std::filesystem::remove(path);
  EXPECT_THROW(make_policy("nn:" + path.string(), 3, 2, 1), PolicyFileError);
}

}  // namespace
}  // namespace keepaway
