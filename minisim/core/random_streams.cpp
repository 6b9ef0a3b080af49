// Derives the named random streams of a Simulation from one seed (SplitMix64 of the seed and a stream index).
#include "minisim/core/simulation.hpp"

namespace minisim {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

RandomStreams::RandomStreams(std::uint64_t seed)
    : physics(splitmix64(seed ^ 0x1ULL)),
      sensor(splitmix64(seed ^ 0x2ULL)),
      referee(splitmix64(seed ^ 0x3ULL)),
      types(splitmix64(seed ^ 0x4ULL)) {}

}  // namespace minisim
