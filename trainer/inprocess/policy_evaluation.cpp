// evaluate_policy_durations: one policy over seeded in-process matches, matches in parallel.
#include "trainer/inprocess/policy_evaluation.hpp"

#include <algorithm>
#include <stdexcept>

#include "keepaway_agent/policy.hpp"
#include "trainer/inprocess/in_process_match.hpp"
#include "trainer/match_seeds.hpp"
#include "trainer/parallel_requests.hpp"

namespace trainer::inprocess {

void validate(const PolicyEvaluation& e) {
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument(what);
  };
  need(e.episodes >= 1, "episodes must be >= 1, got " + std::to_string(e.episodes));
  need(e.episodes_per_match >= 1, "episodes per match must be >= 1, got " + std::to_string(e.episodes_per_match));
  need(e.jobs >= 1 && e.jobs <= 256, "jobs must be in 1..256, got " + std::to_string(e.jobs));
  need(e.keepers >= 2 && e.keepers <= 11, "keepers must be in 2..11, got " + std::to_string(e.keepers));
  need(e.takers >= 1 && e.takers <= 11, "takers must be in 1..11, got " + std::to_string(e.takers));
  (void)keepaway::parse_join_cycles(keepaway::join_cycles_name(e.join_cycles));
  if (!e.keeper_policy) (void)keepaway::make_policy(e.policy, e.keepers, e.takers, 1);
  MatchSetup probe;
  probe.keepers = e.keepers;
  probe.takers = e.takers;
  probe.server_args = e.server_args;
  (void)build_match_params(probe);
}

std::vector<double> evaluate_policy_durations(const PolicyEvaluation& e) {
  validate(e);
  const int matches = (e.episodes + e.episodes_per_match - 1) / e.episodes_per_match;
  std::vector<std::vector<double>> durations(static_cast<std::size_t>(matches));
  run_requests_in_parallel(static_cast<std::size_t>(matches), e.jobs, [&](std::size_t m) {
    MatchOptions mo;
    mo.setup.keepers = e.keepers;
    mo.setup.takers = e.takers;
    mo.setup.seed = match_stream_seed(e.seed, "evaluate" + std::to_string(m));
    mo.setup.server_args = e.server_args;
    mo.join_cycles = e.join_cycles;
    const std::string spec = e.policy;
    const int k = e.keepers, t = e.takers;
    if (e.keeper_policy) {
      mo.keeper_policy = e.keeper_policy;
    } else {
      mo.keeper_policy = [spec, k, t](int unum) { return keepaway::make_policy(spec, k, t, unum); };
    }
    const int n = std::min(e.episodes_per_match, e.episodes - static_cast<int>(m) * e.episodes_per_match);
    durations[m] = play_episode_durations_s(std::move(mo), n);
  });
  std::vector<double> all;
  for (const auto& v : durations) all.insert(all.end(), v.begin(), v.end());
  return all;
}

}  // namespace trainer::inprocess
