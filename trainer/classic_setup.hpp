// The classic keepaway match set-up of the literature as rcssserver tokens, shared by every evaluator.
#pragma once

#include <string>
#include <vector>

namespace trainer {

/// synch mode, keepaway with the trainer's start, 360-degree vision, stamina_inc_max 3500, synch_offset 80, no half
/// time, no offside, no stuck-ball drop; no game or text logs. Logging of the .kwy and ports are the caller's.
std::vector<std::string> classic_keepaway_tokens();

}  // namespace trainer
