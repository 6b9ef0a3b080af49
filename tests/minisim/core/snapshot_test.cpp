// Complete snapshots: a match restored from snapshot() in another Simulation steps in lockstep with the original
// (state, sees, hears, events, .kwy); restoring the WorldState alone does not, so the snapshot holds what it must.
#include <cmath>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "minisim/core/episode_log.hpp"
#include "tests/minisim/core/test_support.hpp"

namespace minisim {
namespace {

/// FNV-1a over what a step produced that a player or the trainer can observe, and the state.
struct Digest {
  std::uint64_t h = 1469598103934665603ULL;
  void add(std::uint64_t x) {
    for (int i = 0; i < 8; ++i) {
      h ^= (x >> (8 * i)) & 0xffU;
      h *= 1099511628211ULL;
    }
  }
  void add(double d) { add(static_cast<std::uint64_t>(std::llround(d * 1000.0))); }
  void add(const std::string& s) {
    for (const char c : s) add(static_cast<std::uint64_t>(static_cast<unsigned char>(c)));
  }
};

/// One cycle of a scripted keepaway match (keepers kick away, takers chase, everyone says and turns its neck);
/// returns the digest of the new state and of every sensation and event of the cycle.
std::uint64_t step_once(Simulation& sim, int c) {
  const WorldState& w = sim.state();
  std::vector<PlayerCommands> cmds(w.players.size());
  for (std::size_t i = 0; i < w.players.size(); ++i) {
    const PlayerState& p = w.players[i];
    cmds[i].player = static_cast<PlayerId>(i);
    cmds[i].commands = test::scripted_body_commands(w, p, c);
    if ((c + static_cast<int>(i)) % 3 == 0) {
      std::string msg = "p";
      msg += std::to_string(i);
      msg += '-';
      msg += std::to_string(c % 100);
      cmds[i].commands.push_back(cmd::Say{msg});
    }
  }
  const StepEvents e = sim.step(cmds);
  Digest d;
  d.add(sim.state_hash());
  d.add(static_cast<std::uint64_t>(e.episode_end ? e.episode_end->end * 4 + e.episode_end->reason : 0));
  d.add(static_cast<std::uint64_t>(sim.episodes_ended()));
  VisualSensation vis;
  for (std::size_t i = 0; i < w.players.size(); ++i) {
    const auto id = static_cast<PlayerId>(i);
    for (const AuralSensation& a : sim.aural_sensations(id)) {
      d.add(a.message);
      d.add(a.dir_deg);
    }
    for (int s = 0; s < sim.sees_due(id); ++s) {
      sim.visual_sensation(id, vis);
      for (const auto& p : vis.players) {
        d.add(p.dir_deg);
        d.add(p.dist);
        d.add(static_cast<std::uint64_t>(p.unum));
      }
      if (vis.ball) d.add(vis.ball->dist);
    }
  }
  for (const AuralSensation& a : sim.trainer_aural()) d.add(a.message);
  return d.h;
}

struct Match {
  MatchParams params = test::make_params(false, true);
  std::ostringstream kwy;
  Simulation sim;
  explicit Match(std::uint64_t seed) : sim(params, seed) {
    sim.set_episode_log(std::make_shared<EpisodeLog>(kwy));
    test::add_keepaway_players(sim);
  }
};

TEST(Snapshot, RestoredMatchStepsInLockstepWithTheOriginal) {
  Match a(77);
  ASSERT_TRUE(a.sim.apply_trainer(trainer_cmd::Start{}));
  constexpr int kSplit = 400, kEnd = 1600;
  for (int c = 0; c < kSplit; ++c) step_once(a.sim, c);
  const SimulationSnapshot snap = a.sim.snapshot();
  const std::string kwy_before = a.kwy.str();

  Match b(12345);  // another seed: everything random must come from the snapshot
  b.kwy << kwy_before;
  b.sim.restore(snap);
  EXPECT_EQ(b.sim.state_hash(), a.sim.state_hash());
  // What the last step made everyone hear is still to be sent: the restored match has it too.
  int heard = 0;
  for (std::size_t i = 0; i < a.sim.state().players.size(); ++i) {
    const auto ha = a.sim.aural_sensations(static_cast<PlayerId>(i));
    const auto hb = b.sim.aural_sensations(static_cast<PlayerId>(i));
    ASSERT_EQ(ha.size(), hb.size()) << "player " << i;
    for (std::size_t k = 0; k < ha.size(); ++k) EXPECT_EQ(ha[k].message, hb[k].message);
    heard += static_cast<int>(ha.size());
  }
  EXPECT_GT(heard, 0) << "cycle " << kSplit << " must have says in flight for this check to mean something";
  int episodes_after = 0;
  for (int c = kSplit; c < kEnd; ++c) {
    const int before = a.sim.episodes_ended();
    const std::uint64_t da = step_once(a.sim, c);
    const std::uint64_t db = step_once(b.sim, c);
    ASSERT_EQ(da, db) << "diverged at cycle " << c;
    episodes_after += a.sim.episodes_ended() - before;
  }
  EXPECT_GT(episodes_after, 3) << "the lockstep must cross keepaway resets (referee draws, reseeds)";
  EXPECT_EQ(a.kwy.str(), b.kwy.str());
}

TEST(Snapshot, TheWorldStateAloneIsNotEnough) {
  Match a(77);
  ASSERT_TRUE(a.sim.apply_trainer(trainer_cmd::Start{}));
  for (int c = 0; c < 400; ++c) step_once(a.sim, c);
  Match b(12345);
  b.sim.set_state(a.sim.state());
  int first_difference = -1;
  for (int c = 400; c < 1600 && first_difference < 0; ++c) {
    if (step_once(a.sim, c) != step_once(b.sim, c)) first_difference = c;
  }
  EXPECT_GE(first_difference, 400) << "without the streams the two matches must part";
}

TEST(Snapshot, RestoreRefusesAnotherMatchsPlayers) {
  Match a(1);
  const SimulationSnapshot snap = a.sim.snapshot();
  MatchParams mp = test::make_params(false, true);
  Simulation fewer(mp, 1);
  fewer.add_player(Side::kLeft, "Keepers", 1);
  EXPECT_THROW(fewer.restore(snap), std::invalid_argument);
}

}  // namespace
}  // namespace minisim
