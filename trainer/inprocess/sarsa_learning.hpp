// Online Sarsa(lambda) learning in one in-process match: every keeper plays sarsa:FILE with learning on, as in the
// classic set-up, for a given span of simulated time; the episodes are the learning curve.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "keepaway_agent/join_gaps.hpp"

namespace trainer::inprocess {

/// What to learn and for how long.
struct SarsaLearning {
  std::string weights;  ///< the weight file (created if missing, continued if present)
  int keepers = 3;
  int takers = 2;
  double hours = 25.0;                   ///< simulated hours of play to learn for
  std::uint64_t seed = 1;                ///< the match seed (server and agents derive their streams from it)
  std::vector<std::string> server_args;  ///< extra server::name=value tokens
  int join_cycles = keepaway::kSeededJoinGaps;
  int save_every_episodes = 1000;  ///< each keeper saves its table after this many episodes (and at the end)
};

/// One episode of the learning match.
struct LearningEpisode {
  int episode = 0;     ///< 1-based
  double hours = 0.0;  ///< simulated hours of play when it ended (the episodes' durations summed)
  double duration_s = 0.0;
  char reason = 'o';  ///< 'o' out of the region, 't' taken
};

/// Reports progress after every batch of episodes (episodes so far).
using LearningProgress = std::function<void(const std::vector<LearningEpisode>&)>;

/// Throws std::invalid_argument on bad options (checked before the match starts) and PolicyFileError on a weight
/// file that is corrupt or of another layout.
void validate(const SarsaLearning& learning);

/// Plays the learning match until `hours` of play have passed; saves every keeper's table and returns the episodes.
/// Throws as validate() does, std::runtime_error when the match fails, PolicyFileError when a save fails.
std::vector<LearningEpisode> learn_sarsa_in_process(const SarsaLearning& learning,
                                                    const LearningProgress& progress = {});

}  // namespace trainer::inprocess
