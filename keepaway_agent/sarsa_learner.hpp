// SMDP Sarsa(lambda) over hashed tile coding with replacing traces: the learner of Stone, Sutton and Kuhlmann's
// keepaway keepers, one per keeper.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "keepaway_agent/tile_coding.hpp"

namespace keepaway {

/// Learning parameters; the defaults are the classic keepers'.
struct SarsaParams {
  double alpha = 0.125;     ///< step size, divided by the number of active tiles of an action
  double gamma = 1.0;       ///< discount per SMDP step
  double lambda = 0.0;      ///< trace decay
  double epsilon = 0.01;    ///< exploration rate while learning (greedy play does not explore)
  double min_trace = 0.01;  ///< traces that decay below this are dropped
  bool operator==(const SarsaParams&) const = default;
};

/// One agent's action values Q(s, a) = sum of the weights of a's active tiles at s, and their SMDP Sarsa updates:
/// start_episode() at an episode's first decision, step() at every later one (the reward: time since the last
/// decision), end_episode() when the episode ends. Ties among the best actions are broken uniformly at random, so
/// untrained weights (all 0) play at random.
class SarsaLearner {
 public:
  /// Throws std::invalid_argument on a bad layout or parameters out of range.
  SarsaLearner(TileCodingLayout layout, SarsaParams params);

  /// First decision of an episode: the action at `state` (epsilon-greedy when `learn`, else greedy).
  int start_episode(std::span<const double> state, std::mt19937_64& rng, bool learn);
  /// A later decision: `reward` since the previous one, the next action; when `learn`, the previous action's value
  /// moves towards reward + gamma Q(state, next).
  int step(double reward, std::span<const double> state, std::mt19937_64& rng, bool learn);
  /// The episode ended `reward` after the last decision; when `learn`, the last action's value moves to reward.
  void end_episode(double reward, bool learn);
  /// True between start_episode() and end_episode().
  bool in_episode() const { return last_action_ >= 0; }

  /// Q of every action at the last decision's state (after its update).
  const std::vector<double>& q() const { return q_; }
  /// Action values at any state under the current weights.
  std::vector<double> values(std::span<const double> state) const;
  const std::vector<double>& weights() const { return weights_; }
  /// Replaces the weights (size: the layout's memory). Throws std::invalid_argument on a wrong size.
  void set_weights(std::vector<double> w);
  /// Eligibility trace of memory index f (0 when none).
  double trace(std::uint32_t f) const { return traces_.empty() ? 0.0 : traces_[f]; }
  /// Memory indices with a trace, in no particular order.
  const std::vector<std::uint32_t>& traced() const { return nonzero_; }
  /// Weight updates made so far.
  long updates() const { return updates_; }
  const TileCoder& coder() const { return coder_; }
  const SarsaParams& params() const { return params_; }

 private:
  void load_tiles(std::span<const double> state);
  double value(int action) const;
  int select(std::mt19937_64& rng, bool learn) const;
  void update(double delta);
  void decay_traces(double factor);
  void set_trace(std::uint32_t f, double value);
  void clear_trace(std::uint32_t f);

  TileCoder coder_;
  SarsaParams params_;
  std::vector<double> weights_;
  std::vector<double> traces_;          // allocated on the first learning decision
  std::vector<std::uint32_t> nonzero_;  // indices with traces_ > 0
  std::vector<std::int32_t> slot_;      // slot_[f] = position of f in nonzero_ (-1: none)
  std::vector<std::uint32_t> tiles_;    // actions x tiles_per_action, the last state's
  std::vector<double> q_;
  int last_action_ = -1;
  long updates_ = 0;
};

}  // namespace keepaway
