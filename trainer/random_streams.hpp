// Named random sub-streams derived from one master seed (GA init, selection, crossover, mutation, evaluation seeds).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <string_view>

namespace trainer {

/// Seed of the sub-stream `name` of master seed `seed` (independent of every other name).
std::uint64_t derive_seed(std::uint64_t seed, std::string_view name);

/// Text form of a generator's full state (std::mt19937_64 operator<<), for checkpoints.
std::string engine_state(const std::mt19937_64& engine);

/// Restores a generator from engine_state() text; throws std::invalid_argument when malformed.
std::mt19937_64 engine_from_state(const std::string& text);

}  // namespace trainer
