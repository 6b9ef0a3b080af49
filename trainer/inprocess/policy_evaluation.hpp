// Durations of a keeper policy over seeded in-process matches: what evaluate_policy prints and Python's evaluate().
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "keepaway_agent/join_gaps.hpp"
#include "trainer/inprocess/in_process_match.hpp"

namespace trainer::inprocess {

/// One policy's evaluation: `episodes` episodes in matches of `episodes_per_match` (the last one the rest), match m
/// seeded from `seed` and m alone, so a result does not depend on `jobs`.
struct PolicyEvaluation {
  std::string policy = "hand";        ///< keepaway::make_policy spec: hand, random, hold, nn:FILE, sarsa:FILE
  KeeperPolicyFactory keeper_policy;  ///< when set, builds the keepers' policies instead (`policy` names it)
  int episodes = 1000;
  int episodes_per_match = 50;
  int join_cycles = keepaway::kSeededJoinGaps;  ///< gaps between joins, or seeded per match
  std::uint64_t seed = 1;
  int jobs = 1;  ///< matches in parallel (threads)
  int keepers = 3;
  int takers = 2;
  std::vector<std::string> server_args;  ///< extra server::name=value tokens
};

/// Throws std::invalid_argument naming the first bad field (counts, sizes, the policy spec, a server token).
void validate(const PolicyEvaluation& e);

/// The episodes' durations in seconds, match by match in play order. Throws as validate() and the match do.
std::vector<double> evaluate_policy_durations(const PolicyEvaluation& e);

}  // namespace trainer::inprocess
