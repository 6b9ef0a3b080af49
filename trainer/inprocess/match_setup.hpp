// The classic keepaway set-up of an in-process match: server tokens, seeds of its named sub-streams, match params.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "minisim/core/match_params.hpp"

namespace trainer::inprocess {

/// What a match is: its size, its seed and any rcssserver-style overrides.
struct MatchSetup {
  int keepers = 3;                       ///< n (left side, connect first)
  int takers = 2;                        ///< t (right side)
  double region_length_m = 20.0;         ///< server::keepaway_length (m)
  double region_width_m = 20.0;          ///< server::keepaway_width (m)
  std::uint64_t seed = 1;                ///< match seed: server and agents derive their streams from it
  std::vector<std::string> server_args;  ///< extra server::name=value / player::name=value tokens (override the set-up)
  int protocol_version = 15;             ///< protocol version the agents speak
};

/// The tokens minisim gets from the process evaluator for the same match: synch mode, keepaway, keepaway_start -1,
/// visible_angle 360, stamina_inc_max 3500, synch_offset 80, half_time -1, no offside, drop_ball_time 0, region,
/// then `setup.server_args`. Ports and log files are not included (no sockets, no files).
std::vector<std::string> classic_server_tokens(const MatchSetup& setup);

/// Seed of the named sub-stream `name` ("server", "keeper1", "taker2", ...) of a match seed, as the process
/// evaluator derives it (31 bits, so it can travel on a command line).
std::uint64_t match_stream_seed(std::uint64_t match_seed, std::string_view name);

/// The match parameters minisim would build from classic_server_tokens(setup) and --seed match_stream_seed(seed,
/// "server"). Throws std::invalid_argument naming a bad token or value.
minisim::MatchParams build_match_params(const MatchSetup& setup);

/// Agent stream name of player `index` (0-based; keepers first): "keeper1".."keeperN", then "taker1"..
std::string agent_stream_name(const MatchSetup& setup, int index);

}  // namespace trainer::inprocess
