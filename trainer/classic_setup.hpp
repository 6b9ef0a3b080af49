// The classic keepaway match set-up of the literature as rcssserver tokens, and the cycle length they give.
#pragma once

#include <string>
#include <vector>

namespace trainer {

/// synch mode, keepaway with the trainer's start, 360-degree vision, stamina_inc_max 3500, synch_offset 80, no half
/// time, no offside, no stuck-ball drop; no game or text logs. Logging of the .kwy and ports are the caller's.
std::vector<std::string> classic_keepaway_tokens();

/// Seconds of one simulator cycle under `server_tokens`: the last server::simulator_step=MS among them, else
/// rcssserver's 100 ms. Throws std::invalid_argument when a simulator_step is not a whole number of ms in 1..100000.
double cycle_seconds(const std::vector<std::string>& server_tokens);

}  // namespace trainer
