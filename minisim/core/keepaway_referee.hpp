// KeepawayReferee: rcssserver's KeepawayRef. Counts keepers and takers at the first play_on, ends an episode when
// the ball leaves the region or the takers have had it TURNOVER_TIME cycles, places the players for the next.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <span>

#include "minisim/core/match_params.hpp"
#include "minisim/core/world_state.hpp"

namespace spdlog {
class logger;
}

namespace minisim {

class EpisodeLog;

/// An ended keepaway episode: `episode start end duration reason` as the .kwy line gives it.
struct EpisodeEnd {
  int episode = 0;
  int start = 0, end = 0;  ///< cycles
  char reason = 'o';       ///< 'o' out of the region, 't' taken away
};

/// The keepaway rules. Its counters are `WorldState::keepaway` (so a state snapshot holds them), its draws come
/// from the stream it is given (the Simulation's referee stream); it writes the .kwy episode log.
class KeepawayReferee {
 public:
  /// Holds `params` by reference (it must outlive the referee). `logger` may be null.
  KeepawayReferee(const MatchParams& params, std::shared_ptr<spdlog::logger> logger);

  /// Sets the .kwy log (its header is written when count() runs). May be null.
  void set_episode_log(std::shared_ptr<EpisodeLog> log) { log_ = std::move(log); }

  /// The first play_on: counts the enabled keepers (left) and takers (right), starts episode 1 at this cycle.
  void count(WorldState& state) const;
  /// One cycle of play_on after count(): the episode that has just ended (counters advanced, line logged; the
  /// caller says "training Keepaway 1" and calls reset()), or nothing (the takers' possession count updated).
  /// `order` is the players in command order (left by number, then right).
  std::optional<EpisodeEnd> step(WorldState& state, std::span<const std::uint8_t> order) const;
  /// Places keepers in the region's corners from a random one on, takers in one corner and the ball near the first
  /// keeper's (jitter from `rng`), stops everything and restores every player's stamina.
  void reset(WorldState& state, std::span<const std::uint8_t> order, std::mt19937_64& rng) const;

 private:
  const MatchParams& params_;
  std::shared_ptr<spdlog::logger> logger_;
  std::shared_ptr<EpisodeLog> log_;
};

}  // namespace minisim
