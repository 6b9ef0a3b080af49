// Seeds of a match's named sub-streams (server, keeper1.., taker1..), shared by the process and in-process evaluators.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace trainer {

/// Seed of the named sub-stream `name` ("server", "keeper1", "taker2", ...) of a match seed: derive_seed masked to
/// 31 bits, so it can travel on a command line (--seed) and as rcssserver's int random_seed.
std::uint64_t match_stream_seed(std::uint64_t match_seed, std::string_view name);

/// Stream name of player `index` (0-based, keepers first) in a match with `keepers` keepers: "keeper1".."keeperN",
/// then "taker1"..
std::string player_stream_name(int keepers, int index);

}  // namespace trainer
