// Derives the named random streams of a Simulation from one seed (SplitMix64 of the seed and a stream index).
#include "minisim/core/simulation.hpp"

#include "rcss_client/protocol/splitmix64.hpp"

namespace minisim {
namespace {

using rcss::protocol::splitmix64;

}  // namespace

RandomStreams::RandomStreams(std::uint64_t seed)
    : physics(splitmix64(seed ^ 0x1ULL)),
      sensor(splitmix64(seed ^ 0x2ULL)),
      referee(splitmix64(seed ^ 0x3ULL)),
      types(splitmix64(seed ^ 0x4ULL)) {}

}  // namespace minisim
