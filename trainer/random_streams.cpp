// Named random sub-streams: seed derivation by hashing, and text round trips of generator state.
#include "trainer/random_streams.hpp"

#include <sstream>
#include <stdexcept>

#include "rcss_client/protocol/splitmix64.hpp"

namespace trainer {

using rcss::protocol::splitmix64;

std::uint64_t derive_seed(std::uint64_t seed, std::string_view name) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a over the name
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return splitmix64(splitmix64(seed) ^ h);
}

std::string engine_state(const std::mt19937_64& engine) {
  std::ostringstream out;
  out << engine;
  return out.str();
}

std::mt19937_64 engine_from_state(const std::string& text) {
  std::istringstream in(text);
  std::mt19937_64 engine;
  in >> engine;
  if (in.fail()) throw std::invalid_argument("malformed random generator state in checkpoint");
  return engine;
}

}  // namespace trainer
