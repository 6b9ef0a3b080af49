// The handshake's parameter messages as rcssserver 15.0.1 prints them per client protocol version (12-19).
// Sample: (server_param (audio_cut_dist 50)(auto_mode 0)(back_dash_rate 0.6)...(wind_random 0))
#pragma once

#include <span>
#include <string>

#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/protocol/params.hpp"

namespace minisim::server {

/// True when a server parameter is sent to a client of protocol `version` (v12 lacks the v13-v15 keys).
bool server_param_in_version(std::string_view name, int version);
/// True when a player parameter is sent to a client of protocol `version`.
bool player_param_in_version(std::string_view name, int version);

/// (server_param (name value)...) with the key set of `version`; v19 adds rcssserver 19's extra keys.
std::string server_param_text(const rcss::protocol::ServerParams& params, int version);
/// The (server_param ...) line of rcssserver 15.0.1's game log: every key, the log-only ones (coach_msg_file,
/// max_monitors) included.
std::string server_param_log_text(const rcss::protocol::ServerParams& params);
/// (player_param (name value)...) with the key set of `version`.
std::string player_param_text(const rcss::protocol::PlayerParams& params, int version);
/// (player_type (id N)(player_speed_max ...)...) in the form of `version`.
std::string player_type_text(const rcss::protocol::PlayerType& type, int version);

}  // namespace minisim::server
