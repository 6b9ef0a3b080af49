// Helpers for minisim_core tests: match parameters with or without noise, keepaway set-ups, scripted players.
#pragma once

#include <cmath>
#include <vector>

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

/// A scripted player's body commands for `cycle`: keepers kick the ball away (towards 120 deg x unum) when they can,
/// everyone turns to the ball or dashes at it (takers harder), and turns its neck left and right by turns.
inline std::vector<PlayerCommand> scripted_body_commands(const WorldState& w, const PlayerState& p, int cycle) {
  std::vector<PlayerCommand> out;
  const Vec2 to_ball = w.ball.pos - p.pos;
  const double rel = rcss::protocol::normalize_deg(to_ball.dir_deg() - p.body_deg);
  if (p.side == Side::kLeft && to_ball.norm() < 1.0) {
    out.push_back(cmd::Kick{60.0, rcss::protocol::normalize_deg(120.0 * p.unum - p.body_deg)});
  } else if (std::fabs(rel) > 20.0) {
    out.push_back(cmd::Turn{rel});
  } else {
    out.push_back(cmd::Dash{p.side == Side::kLeft ? 40.0 : 100.0, 0.0});
  }
  out.push_back(cmd::TurnNeck{cycle % 2 ? 10.0 : -10.0});
  return out;
}

}  // namespace minisim::test
