// SplitMix64 (Steele, Lea and Flood): the one seed mixer every module derives its random streams with.
#pragma once

#include <cstdint>

namespace rcss::protocol {

/// One SplitMix64 step from state x: a well-mixed 64-bit hash of x + the golden-ratio increment.
constexpr std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

/// The increment between the states of a SplitMix64 sequence.
inline constexpr std::uint64_t kSplitMix64Increment = 0x9e3779b97f4a7c15ULL;

}  // namespace rcss::protocol
