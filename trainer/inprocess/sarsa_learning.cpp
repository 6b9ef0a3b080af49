// Online Sarsa(lambda) learning in one in-process match.
#include "trainer/inprocess/sarsa_learning.hpp"

#include <cmath>
#include <stdexcept>

#include "keepaway_agent/file_text.hpp"
#include "keepaway_agent/sarsa_policy.hpp"
#include "trainer/classic_setup.hpp"
#include "trainer/inprocess/in_process_match.hpp"

namespace trainer::inprocess {

namespace {

constexpr int kBatchEpisodes = 100;

}  // namespace

void validate(const SarsaLearning& l) {
  if (l.weights.empty()) throw std::invalid_argument("the weight file is not named");
  keepaway::require_writable(l.weights, "--weights");
  if (!(l.hours > 0.0) || !std::isfinite(l.hours) || l.hours > 10000.0) {
    throw std::invalid_argument("hours must be in (0, 10000], got " + std::to_string(l.hours));
  }
  if (l.keepers < 2 || l.keepers > 11 || l.takers < 1 || l.takers > 11)
    throw std::invalid_argument("keepers 2..11 and takers 1..11");
  if (l.save_every_episodes < 1) throw std::invalid_argument("save_every_episodes must be at least 1");
  (void)keepaway::parse_join_cycles(keepaway::join_cycles_name(l.join_cycles));
  keepaway::PolicyOptions o;
  o.learn = true;
  (void)keepaway::SarsaPolicy(l.weights, l.keepers, l.takers, 1, o);  // a corrupt or foreign file fails here
  MatchSetup probe;
  probe.keepers = l.keepers;
  probe.takers = l.takers;
  probe.server_args = l.server_args;
  (void)build_match_params(probe);
}

std::vector<LearningEpisode> learn_sarsa_in_process(const SarsaLearning& l, const LearningProgress& progress) {
  validate(l);
  std::vector<keepaway::SarsaPolicy*> learners;
  MatchOptions mo;
  mo.setup.keepers = l.keepers;
  mo.setup.takers = l.takers;
  mo.setup.seed = l.seed;
  mo.setup.server_args = l.server_args;
  mo.join_cycles = l.join_cycles;
  keepaway::PolicyOptions po;
  po.learn = true;
  po.save_every_episodes = l.save_every_episodes;
  mo.keeper_policy = [&, po](int unum) {
    auto p = std::make_unique<keepaway::SarsaPolicy>(l.weights, l.keepers, l.takers, unum, po);
    learners.push_back(p.get());
    return p;
  };
  const double cycle_s = trainer::cycle_seconds(classic_server_tokens(mo.setup));
  InProcessMatch match(std::move(mo));
  std::vector<LearningEpisode> out;
  double seconds = 0.0;
  int target = 0;
  while (seconds < l.hours * 3600.0) {
    target += kBatchEpisodes;
    const auto& records = match.run(target);
    for (std::size_t i = out.size(); i < records.size() && seconds < l.hours * 3600.0; ++i) {
      const double d = records[i].duration * cycle_s;
      seconds += d;
      out.push_back({records[i].episode, seconds / 3600.0, d, records[i].reason});
    }
    if (progress) progress(out);
  }
  for (auto* p : learners) p->flush();
  return out;
}

}  // namespace trainer::inprocess
