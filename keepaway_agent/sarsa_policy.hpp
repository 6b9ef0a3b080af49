// The sarsa:FILE keeper policy: SMDP Sarsa(lambda) over tile coding, learning online (--learn) or playing greedily
// from the weights in FILE.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "keepaway_agent/policy.hpp"
#include "keepaway_agent/sarsa_learner.hpp"
#include "keepaway_agent/sarsa_weights_file.hpp"

namespace keepaway {

/// One keeper's learner bound to its table in a weight file. The file need not exist when learning (the table starts
/// at 0 with the classic layout and parameters); greedy play needs the keeper's table.
class SarsaPolicy final : public Policy {
 public:
  /// Throws PolicyFileError on a corrupt file, one for another n vs t, or (greedy play) a missing file or table.
  SarsaPolicy(std::filesystem::path path, int keepers, int takers, int uniform, const PolicyOptions& options);
  /// Saves unsaved learning; an error is logged, never thrown (call flush() to see it).
  ~SarsaPolicy() override;
  SarsaPolicy(const SarsaPolicy&) = delete;
  SarsaPolicy& operator=(const SarsaPolicy&) = delete;

  int choose(std::span<const double> features, std::mt19937_64& rng) override;
  std::string name() const override { return "sarsa:" + path_.string(); }
  void on_step_reward(double reward_s) override { pending_reward_ = reward_s; }
  void on_episode_end(double reward_s) override;
  void flush() override;

  const SarsaLearner& learner() const { return learner_; }
  /// Episodes this keeper has learned from (those in the file included).
  long episodes() const { return episodes_; }

 private:
  std::filesystem::path path_;
  int uniform_;
  PolicyOptions options_;
  SarsaWeightsFile header_;
  SarsaLearner learner_;
  std::optional<double> pending_reward_;
  long episodes_ = 0;
  long updates_before_ = 0;  // updates in the file when loaded
  long unsaved_episodes_ = 0;
  bool dirty_ = false;
};

}  // namespace keepaway
