// The keeper role: SMDP decisions with the ball (hold or pass), intercept when fastest, else get open.
#pragma once

#include <memory>
#include <optional>
#include <random>

#include "keepaway_agent/actions.hpp"
#include "keepaway_agent/policy.hpp"
#include "keepaway_agent/state_features.hpp"
#include "keepaway_agent/team_view.hpp"

namespace keepaway {

/// Counters of the keeper's SMDP loop.
struct KeeperStats {
  long decisions = 0;      ///< decision points reached
  long holds = 0;          ///< of which hold
  long passes = 0;         ///< of which pass
  long forced_holds = 0;   ///< holds because a needed player was too uncertain
  long reward_cycles = 0;  ///< cycles elapsed between decisions, summed (the SMDP reward)
};

/// The keeper's behaviour; one per agent, stateful across cycles (an ongoing pass, the last decision time).
class Keeper {
 public:
  /// `policy` decides at decision points; `min_conf` is the confidence under which a player counts as unknown.
  Keeper(int keepers, int takers, std::unique_ptr<Policy> policy, double min_conf = 0.3);

  /// One cycle's commands; draws from `rng` only through the policy.
  CycleCommands act(const WorldModel& wm, std::mt19937_64& rng);
  /// Ends the policy's SMDP episode and forgets the ongoing pass (a new episode started).
  void on_episode_start(const WorldModel& wm);

  /// Replaces the policy (e.g. with the weight block of this keeper's uniform number).
  void set_policy(std::unique_ptr<Policy> policy) { policy_ = std::move(policy); }
  const KeeperStats& stats() const { return stats_; }
  const Policy& policy() const { return *policy_; }
  /// Saves what a learning policy has learned.
  void flush_policy() { policy_->flush(); }
  /// The features of the last decision (empty before the first).
  const StateFeatures& last_features() const { return features_; }

 private:
  BodyCommand with_ball(const WorldModel& wm, std::mt19937_64& rng);
  BodyCommand without_ball(const WorldModel& wm);

  int keepers_;
  int takers_;
  std::unique_ptr<Policy> policy_;
  double min_conf_;
  // Ongoing pass: the teammate's number and the kicks done.
  int pass_to_unum_ = 0;
  int pass_kicks_ = 0;
  int last_decision_cycle_ = -1;
  int last_choice_cycle_ = -1;       // the policy's last choose() in this episode (-1: none yet)
  std::optional<Vec2> open_target_;  // the get-open point chosen last, kept unless clearly worse
  StatePositions positions_;
  StateFeatures features_;
  std::vector<int> unums_;
  KeeperStats stats_;
};

}  // namespace keepaway
