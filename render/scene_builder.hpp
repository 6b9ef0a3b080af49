// Scenes from a game log (minisim's or rcssserver's .rcg), its .kwy episode log and optionally one player's debug log
// of beliefs: which cycles an episode covers, and the picture of each.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "keepaway_agent/belief_errors.hpp"
#include "rcss_client/protocol/game_log_reader.hpp"
#include "render/scene.hpp"
#include "trainer/kwy_log.hpp"

namespace render {

/// The cycles of one episode.
struct EpisodeSpan {
  int episode = 0;
  int start = 0;
  int end = 0;  ///< the cycle it ended at: that show has the referee's reset, so the last picture is end - 1
  char reason = 'o';
};

/// The episodes of a .kwy log.
std::vector<EpisodeSpan> episode_spans(const trainer::KwyLog& kwy);
/// The longest (the first of equals); nullopt when there is none.
std::optional<EpisodeSpan> longest_episode(const std::vector<EpisodeSpan>& spans);

/// Builds scenes from one game log.
class SceneBuilder {
 public:
  /// `beliefs`: one player's belief lines (empty: no belief drawn). Throws std::invalid_argument on a log without
  /// shows.
  SceneBuilder(const rcss::protocol::GameLog& log, std::vector<EpisodeSpan> episodes,
               std::vector<keepaway::BeliefLine> beliefs = {});
  /// The scene of cycle `time`, its trail from the start of the episode it lies in (or from `trail_from`); nullopt
  /// when the log has no show of that time.
  std::optional<Scene> at(int time, std::optional<int> trail_from = std::nullopt) const;
  /// The episode holding `time`, if any.
  std::optional<EpisodeSpan> episode_at(int time) const;
  /// The times of the log's shows within [from, to], ascending, each once.
  std::vector<int> times(int from, int to) const;
  const std::vector<EpisodeSpan>& episodes() const { return episodes_; }

 private:
  const rcss::protocol::GameLog& log_;
  std::vector<EpisodeSpan> episodes_;
  std::vector<keepaway::BeliefLine> beliefs_;
  double length_m_ = 20.0, width_m_ = 20.0, cycle_s_ = 0.1;
};

}  // namespace render
