// Keeper decision policies over the state variables: always hold, random, hand-coded, and evolved networks.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "keepaway_agent/policy_file.hpp"
#include "keepaway_agent/state_features.hpp"

namespace keepaway {

/// A keeper policy: state variables -> action (0 = hold, i = pass to the i-th closest teammate).
class Policy {
 public:
  virtual ~Policy() = default;
  /// Chooses an action in [0, keepers); `rng` is the caller's seeded stream (only stochastic policies draw).
  virtual int choose(std::span<const double> features, std::mt19937_64& rng) = 0;
  /// Short name for logs ("hold", "random", "hand", "nn:FILE", "sarsa:FILE").
  virtual std::string name() const = 0;
  /// SMDP hooks for learning policies (the others ignore them). The keeper calls on_step_reward() before every
  /// choose() but an episode's first, with the seconds since its previous choose(), and on_episode_end() with the
  /// seconds from its last choose() to the episode's end.
  virtual void on_step_reward(double /*reward_s*/) {}
  virtual void on_episode_end(double /*reward_s*/) {}
  /// Saves what was learned (learning policies); throws on an I/O error.
  virtual void flush() {}
};

/// How make_policy() builds learning policies.
struct PolicyOptions {
  bool learn = false;             ///< sarsa:FILE learns online (epsilon-greedy) and saves FILE; off: greedy play
  int save_every_episodes = 200;  ///< a learning keeper saves FILE after this many of its episodes (and at flush)
};

/// Always action 0.
class HoldPolicy final : public Policy {
 public:
  int choose(std::span<const double>, std::mt19937_64&) override { return 0; }
  std::string name() const override { return "hold"; }
};

/// Uniform over the n actions at every decision.
class RandomPolicy final : public Policy {
 public:
  explicit RandomPolicy(int keepers);
  int choose(std::span<const double> features, std::mt19937_64& rng) override;
  std::string name() const override { return "random"; }

 private:
  int keepers_;
};

/// The benchmark's hand-coded policy: hold unless a taker is within 5 m; else hold 90 vs pass 4 x dist + angle.
class HandCodedPolicy final : public Policy {
 public:
  static constexpr double kHoldRadius_m = 5.0;
  static constexpr double kHoldScore = 90.0;
  static constexpr double kDistWeight_per_m = 4.0;
  HandCodedPolicy(int keepers, int takers);
  int choose(std::span<const double> features, std::mt19937_64& rng) override;
  std::string name() const override { return "hand"; }

 private:
  FeatureLayout layout_;
};

/// A feed-forward network from a policy file, using the weight block of one keeper (by uniform number).
class NeuralPolicy final : public Policy {
 public:
  /// Throws std::invalid_argument when the file has no block for `uniform`.
  NeuralPolicy(const PolicyFile& file, int uniform, std::string name);
  int choose(std::span<const double> features, std::mt19937_64& rng) override;
  std::string name() const override { return name_; }
  /// The output layer's values for `features` (size keepers); throws std::invalid_argument on a wrong input size.
  const Eigen::VectorXd& forward(std::span<const double> features);

 private:
  struct Layer {
    Eigen::MatrixXd w;  ///< outputs x inputs
    Eigen::VectorXd b;
  };
  std::vector<Layer> layers_;
  Activation hidden_;
  Activation output_;
  Eigen::VectorXd offset_, scale_;
  bool scaled_ = false;
  std::vector<Eigen::VectorXd> buf_;
  std::string name_;
};

/// Builds a policy from a --policy spec: hand | random | hold | nn:FILE | sarsa:FILE. Throws std::invalid_argument
/// on an unknown spec (or `options.learn` with a policy that cannot learn) and PolicyFileError on a bad file or one
/// for another n vs t.
std::unique_ptr<Policy> make_policy(std::string_view spec, int keepers, int takers, int uniform,
                                    const PolicyOptions& options = {});

}  // namespace keepaway
