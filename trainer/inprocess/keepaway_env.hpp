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
  std::vector<int> learners;          ///< several learning keepers (each 1..n, once); empty: {learner_unum}
  KeeperPolicyFactory other_keepers;  ///< policies of the other keepers (null: hand-coded)
  long max_episode_cycles = 3000;     ///< truncation cap: cycles of one episode (300 s)
};

/// What step() returns.
struct StepResult {
  std::vector<double> observation;  ///< the next decision's features (the last ones when the episode is over)
  double reward = 0.0;              ///< the rewards below summed (one learner: s since its previous decision)
  bool terminated = false;          ///< the episode ended (takers won the ball or it left the region)
  bool truncated = false;           ///< the episode hit max_episode_cycles
  int decider = 0;                  ///< uniform number of the keeper the next decision is for (0 when over)
  /// The SMDP steps this step ended, (keeper, s since that keeper's previous decision): the next decider's, or at
  /// the episode's end every learner's that has decided in it.
  std::vector<std::pair<int, double>> rewards;
};

/// Ground truth of the match at an event (field frame, m, degrees), for pictures.
struct EnvFrame {
  struct Player {
    bool keeper = true;
    int unum = 0;
    double x = 0.0, y = 0.0, body_deg = 0.0;
  };
  int cycle = 0;
  double ball_x = 0.0, ball_y = 0.0;
  double region_length_m = 20.0, region_width_m = 20.0;  ///< the keepaway region, centred on the origin
  std::vector<Player> players;
};

/// reset(seed) -> observation, step(action) -> {observation, reward, terminated, truncated}. One keepaway episode
/// per reset: the match runs on a helper thread that hands over strictly in turn, so results depend only on the
/// seed and the actions. With several learners each decision is one learner's (decider()), one at a time, in the
/// match's order. Not thread-safe (one caller); step_async() / step_wait() let one caller run several envs at once.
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
  /// reset() in two halves, so that several envs start their matches at once.
  void reset_async(std::uint64_t seed);
  std::vector<double> reset_wait();
  /// Plays `action` (0..n-1) at the pending decision. Throws std::logic_error without a pending decision (call
  /// reset first, and after terminated or truncated) and std::out_of_range on a bad action.
  StepResult step(int action);
  /// step() in two halves: hand `action` to the match thread and return at once; then wait for its result. Throws
  /// as step() does (step_async for a bad action or no pending decision, step_wait for a failed match).
  void step_async(int action);
  StepResult step_wait();
  /// Cycle of the pending decision (-1 when none).
  int decision_cycle() const;
  /// Uniform number of the keeper the pending decision is for (0 when none).
  int decider() const;
  /// The learners' uniform numbers, ascending.
  const std::vector<int>& learners() const { return learners_; }
  /// The match's ground truth at the last event (a decision or the episode's end); throws std::logic_error without a
  /// match.
  EnvFrame frame() const;

  struct Shared;  ///< the hand-over between the caller and the match thread

 private:
  void stop_match();

  EnvOptions options_;
  std::vector<int> learners_;
  std::uint64_t reset_seed_ = 0;
  double cycle_s_ = 0.1;  ///< from the match's simulator_step
  std::shared_ptr<Shared> shared_;
};

}  // namespace trainer::inprocess
