// Sets a WorldState from a game log show (rcssserver's state after a step): time, ball and each player's kinematics.
#pragma once

#include "minisim/core/world_state.hpp"
#include "rcss_client/protocol/game_log_reader.hpp"

namespace minisim {

/// Copies `show` into `w`: the time, the ball's position and velocity, and for every enabled player of the show the
/// player of `w` with its side and number: position, velocity, body and neck (deg), stamina, effort, recovery,
/// capacity, view quality and command counters. Accelerations are cleared (a show is written after the step, when
/// rcssserver has reset them) and so are the last step's kick and collision marks. The play mode is left as it is
/// (version-5 shows do not carry it). Returns the number of enabled show players `w` has no player for.
int set_state_from_show(WorldState& w, const rcss::protocol::GameLogShow& show);

}  // namespace minisim
