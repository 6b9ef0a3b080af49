// KeepawayEnv: a Gymnasium-shaped environment over an in-process match, at the SMDP decisions of one keeper.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "trainer/inprocess/in_process_match.hpp"
#include "trainer/inprocess/match_setup.hpp"

namespace trainer::inprocess {

/// How the environment's matches are set up.
struct EnvOptions {
  MatchSetup setup;                   ///< n vs t, region, overrides (the seed is reset()'s)
  int learner_unum = 1;               ///< the keeper whose decisions the environment exposes (1..n)
  KeeperPolicyFactory other_keepers;  ///< policies of the other keepers (null: hand-coded)
  long max_episode_cycles = 3000;     ///< truncation cap: cycles of one episode (300 s)
};

/// What step() returns.
struct StepResult {
  std::vector<double> observation;  ///< the next decision's features (the last ones when the episode is over)
  double reward = 0.0;              ///< s since the previous decision
  bool terminated = false;          ///< the episode ended (takers won the ball or it left the region)
  bool truncated = false;           ///< the episode hit max_episode_cycles
};

/// reset(seed) -> observation, step(action) -> {observation, reward, terminated, truncated}. One keepaway episode
/// per reset: the match runs on a helper thread that hands over strictly in turn, so results depend only on the
/// seed and the actions. Not thread-safe (one caller).
class KeepawayEnv {
 public:
  /// Throws std::invalid_argument on bad options.
  explicit KeepawayEnv(EnvOptions options);
  ~KeepawayEnv();
  KeepawayEnv(const KeepawayEnv&) = delete;
  KeepawayEnv& operator=(const KeepawayEnv&) = delete;

  /// Number of actions: n (0 = hold, i = pass to the i-th closest teammate).
  int action_count() const { return options_.setup.keepers; }
  /// Observation size: 4n + 2t - 3.
  int observation_size() const { return 4 * options_.setup.keepers + 2 * options_.setup.takers - 3; }

  /// Starts a new match from `seed`; returns the learner's first decision's features. Throws std::runtime_error
  /// when the match fails (or the learner never decides within the cap).
  std::vector<double> reset(std::uint64_t seed);
  /// Plays `action` (0..n-1) at the pending decision. Throws std::logic_error without a pending decision (call
  /// reset first, and after terminated or truncated) and std::out_of_range on a bad action.
  StepResult step(int action);
  /// Cycle of the pending decision (-1 when none).
  int decision_cycle() const;

  struct Shared;  ///< the hand-over between the caller and the match thread

 private:
  void stop_match();

  EnvOptions options_;
  double cycle_s_ = 0.1;  ///< from the match's simulator_step
  std::shared_ptr<Shared> shared_;
};

}  // namespace trainer::inprocess
