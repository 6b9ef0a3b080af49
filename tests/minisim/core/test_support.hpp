// Helpers for minisim_core tests: match parameters with or without noise, and keepaway set-ups.
#pragma once

#include "minisim/core/match_params.hpp"
#include "minisim/core/simulation.hpp"

namespace minisim::test {

/// rcssserver 15 defaults; `noiseless` zeroes player_rand, ball_rand and kick_rand.
inline MatchParams make_params(bool noiseless, bool keepaway = false) {
  ServerParams sp;
  PlayerParams pp;
  if (noiseless) {
    sp.player_rand = 0.0;
    sp.ball_rand = 0.0;
    sp.kick_rand = 0.0;
  }
  sp.keepaway = keepaway;
  if (keepaway) {
    sp.drop_ball_time = 0;
    sp.half_time = -1;
    sp.use_offside = false;
  }
  return MatchParams::build(sp, pp, 1);
}

/// Adds 3 keepers and 2 takers.
inline void add_keepaway_players(Simulation& sim) {
  for (int i = 0; i < 3; ++i) sim.add_player(Side::kLeft, "Keepers");
  for (int i = 0; i < 2; ++i) sim.add_player(Side::kRight, "Takers");
}

}  // namespace minisim::test
