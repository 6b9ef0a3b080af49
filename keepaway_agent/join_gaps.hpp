// The players' join gaps of a match, drawn from its seed: how their see timers fall against each other.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace keepaway {

/// `count` gaps, each 1, 2 or 3 (thinks, or held cycles, between one player's join and the next's), a pure function
/// of `match_seed`. A server's see ticks repeat every 3 cycles (send_step 150 ms), so the gaps modulo 3 set the
/// arrangement of the players' vision timers; every server and evaluator takes the gaps from here.
std::vector<int> join_gaps(std::uint64_t match_seed, int count);

/// A join setting (--join-cycles) meaning "each match draws its gaps from its seed" (join_gaps).
inline constexpr int kSeededJoinGaps = -1;

/// The gaps a match with join setting `join_cycles` uses: join_gaps(match_seed, count) for kSeededJoinGaps, else
/// `count` times join_cycles.
std::vector<int> match_join_gaps(int join_cycles, std::uint64_t match_seed, int count);

/// Parses a --join-cycles value: "seeded" or a count 0..1000. Throws std::invalid_argument naming the value.
int parse_join_cycles(const std::string& text);
/// The text parse_join_cycles reads back.
std::string join_cycles_name(int join_cycles);

}  // namespace keepaway
