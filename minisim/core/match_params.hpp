// MatchParams: the immutable parameters of a match (server, player and the generated heterogeneous player types).
#pragma once

#include <cstdint>
#include <vector>

#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/protocol/params.hpp"

namespace minisim {

using rcss::protocol::PlayerParams;
using rcss::protocol::PlayerType;
using rcss::protocol::ServerParams;

/// Server parameters, player parameters and player types; built once, then passed by const&.
struct MatchParams {
  ServerParams server;
  PlayerParams player;
  std::vector<PlayerType> types;  ///< player_types entries; type 0 is the default player

  /// Builds the match parameters: checks ranges (throws std::invalid_argument naming the key and range) and draws
  /// the heterogeneous types 1..player_types-1 from `types_seed` with rcssserver's formulas. Sets player.random_seed.
  static MatchParams build(const ServerParams& server, const PlayerParams& player, std::uint64_t types_seed);

  /// Kickable distance of a player type: player_size + kickable_margin + ball_size (m).
  double kickable_area(int type) const;
};

/// The default player type (id 0) from the server parameters.
PlayerType default_player_type(const ServerParams& sp);

/// Draws heterogeneous types as rcssserver's HeteroPlayer does (each delta uniform in [min, max]).
std::vector<PlayerType> generate_player_types(const ServerParams& sp, const PlayerParams& pp, std::uint64_t seed);

}  // namespace minisim
