// The (show ...) text of a cycle as rcssserver 15.0.1's SerializerMonitorStdv3/v4 print it, for the game log's show
// lines and the monitors' per-cycle shows: fixed precisions (0.0001 m, 0.001 deg) printed as %g, hex player states,
// every player slot of both sides (the unconnected parked beside the pitch).
#pragma once

#include <string>

#include "minisim/core/match_params.hpp"

namespace minisim {
class Simulation;
}

namespace minisim::server {

/// What a show carries beyond the ball and the players.
struct ShowFormat {
  bool play_mode_and_score = false;  ///< monitors: " (pm N) (tm LEFT RIGHT SL SR)" after the time
  bool stamina_capacity = true;      ///< (s stamina effort recovery capacity): monitor v4, game log v5
};

/// Appends "(show T [(pm N) (tm ...)] ((b) x y vx vy) ((l 1) type state x y vx vy body neck [ax ay] (v h 90)
/// (s ...) [(f l 2)] (c ...)) ...)" (no newline) for the state after the last step.
void append_show(std::string& out, const Simulation& sim, const ServerParams& sp, ShowFormat format);

}  // namespace minisim::server
