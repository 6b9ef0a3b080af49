// Applies rcssserver command-line tokens (server::name=value, player::name=value) to parameter structs.
#pragma once

#include <string_view>

#include "rcss_client/protocol/params.hpp"

namespace minisim {

/// Whether a token looks like a parameter token (starts with "server::" or "player::").
bool is_param_token(std::string_view token);

/// Sets one parameter from "server::NAME=VALUE" or "player::NAME=VALUE". Throws std::invalid_argument naming the
/// token: "unknown parameter server::NAME", "bad value for server::NAME: VALUE", or the allowed range.
void apply_param_token(std::string_view token, rcss::protocol::ServerParams& server,
                       rcss::protocol::PlayerParams& player);

}  // namespace minisim
