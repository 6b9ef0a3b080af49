// Test helper: replays a player's transcript (server lines plus the commands it sent) through a WorldModel and
// compares the model at every (think) with the trainer's see_global of the same cycle.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/world/world_model.hpp"

namespace rcss::client::test {

/// Errors collected over a replay (m and m/cycle), one entry per compared cycle (per player for others).
struct ReplayErrors {
  std::vector<double> self_pos, self_vel, self_body_deg, ball_pos, ball_vel, others_pos, others_vel;
  std::vector<double>
      others_recent_pos;  ///< players with confidence >= 0.85 (seen in the last 3 cycles, no reset since)
  int thinks = 0;
  int compared = 0;
  int decode_errors = 0;
};

/// The p-quantile (0..1) of `v` (copied and sorted); NaN when empty.
double quantile(std::vector<double> v, double p);

/// Every see_global of a trainer transcript by game time (the last one of a time wins). Time 0 is skipped.
std::map<int, protocol::SeeGlobal> load_trainer(const std::string& path);

/// Applies a line of sent commands ("(dash 100)(turn_neck 3)") to the model's prediction.
void apply_sent(WorldModel& wm, std::string_view commands);

/// Replays `received` (one server datagram per line) with `sent` ("CYCLE<TAB>command" lines, grouped by (done))
/// through a model of team `team`, comparing against `truth`.
ReplayErrors replay_split(const std::string& received, const std::string& sent, const std::string& team,
                          const std::map<int, protocol::SeeGlobal>& truth);

/// Replays a proxy log ("< CYCLE MSG" from the server, "> CYCLE MSG" from the player), team from its init.
ReplayErrors replay_proxy(const std::string& proxy, const std::map<int, protocol::SeeGlobal>& truth);

}  // namespace rcss::client::test
