// Determinism: same seed and same scripted commands give the same episode log and state hash; another seed differs.
#include <cmath>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "minisim/core/episode_log.hpp"
#include "tests/minisim/core/test_support.hpp"

namespace minisim {
namespace {

struct Outcome {
  std::string log;
  std::uint64_t hash = 0;
  int episodes = 0;
  int sees = 0;
};

/// A scripted keepaway match: keepers kick the ball away from the takers, takers chase it.
Outcome run_match(std::uint64_t seed, int cycles) {
  MatchParams mp = test::make_params(false, true);
  Simulation sim(mp, seed);
  std::ostringstream log;
  sim.set_episode_log(std::make_shared<EpisodeLog>(log));
  test::add_keepaway_players(sim);
  EXPECT_TRUE(sim.apply_trainer(trainer_cmd::Start{}));
  std::vector<PlayerCommands> cmds(sim.state().players.size());
  VisualSensation vis;
  Outcome out;
  for (int c = 0; c < cycles; ++c) {
    const WorldState& w = sim.state();
    for (std::size_t i = 0; i < w.players.size(); ++i) {
      const PlayerState& p = w.players[i];
      cmds[i].player = static_cast<PlayerId>(i);
      cmds[i].commands = test::scripted_body_commands(w, p, c);
      char msg[8];
      std::snprintf(msg, sizeof msg, "k%d", c % 100);
      cmds[i].commands.push_back(cmd::Say{msg});
    }
    const StepEvents e = sim.step(cmds);
    if (e.episode_end) ++out.episodes;
    for (std::size_t i = 0; i < w.players.size(); ++i) {
      const auto id = static_cast<PlayerId>(i);
      (void)sim.body_sensation(id);
      for (int s = 0; s < sim.sees_due(id); ++s) {
        sim.visual_sensation(id, vis);
        out.sees += static_cast<int>(vis.players.size() + vis.landmarks.size());
      }
    }
  }
  out.log = log.str();
  out.hash = sim.state_hash();
  return out;
}

TEST(Determinism, SameSeedSameCommandsSameLogAndHash) {
  const Outcome a = run_match(2024, 1500);
  const Outcome b = run_match(2024, 1500);
  EXPECT_GT(a.episodes, 5);
  EXPECT_EQ(a.log, b.log);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.sees, b.sees);
  const Outcome c = run_match(2025, 1500);
  EXPECT_NE(a.hash, c.hash);
}

}  // namespace
}  // namespace minisim
