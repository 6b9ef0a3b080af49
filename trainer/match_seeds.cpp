// The named sub-stream seeds of a match.
#include "trainer/match_seeds.hpp"

#include "trainer/random_streams.hpp"

namespace trainer {

std::uint64_t match_stream_seed(std::uint64_t match_seed, std::string_view name) {
  return derive_seed(match_seed, name) & 0x7fffffffULL;
}

std::string player_stream_name(int keepers, int index) {
  return index < keepers ? "keeper" + std::to_string(index + 1) : "taker" + std::to_string(index - keepers + 1);
}

}  // namespace trainer
