// InProcessMatch: minisim's Server and n + m KeepawayAgents in one thread, stepped in lockstep on a virtual clock.
#pragma once

#include <cstdint>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <spdlog/logger.h>

#include "keepaway_agent/agent.hpp"
#include "keepaway_agent/policy.hpp"
#include "minisim/core/episode_log.hpp"
#include "minisim/core/match_params.hpp"
#include "minisim/server/server.hpp"
#include "trainer/inprocess/match_setup.hpp"
#include "trainer/inprocess/player_channel.hpp"

namespace trainer::inprocess {

/// One ended episode, as its .kwy line gives it.
struct EpisodeRecord {
  int episode = 0;    ///< 1-based
  int start = 0;      ///< cycle the episode began
  int end = 0;        ///< cycle it ended
  int duration = 0;   ///< end - start (cycles)
  char reason = 'o';  ///< 'o' ball out of the region, 't' taken by the takers
  bool operator==(const EpisodeRecord&) const = default;
};

/// Builds keeper `unum`'s policy (called once the init reply gives the number).
using KeeperPolicyFactory = std::function<std::unique_ptr<keepaway::Policy>(int unum)>;

/// How a match is run.
struct MatchOptions {
  MatchSetup setup;
  KeeperPolicyFactory keeper_policy;  ///< null: the hand-coded policy
  long max_cycles = 0;                ///< safety cap on server steps (0: 20000 + 5000 per episode)
  std::string kwy_path;               ///< also write the .kwy log here (empty: none)
  /// Server cycles run after each player joins, before the next (0: none); keepaway::kSeededJoinGaps: 1-3 each,
  /// drawn from the match seed (keepaway::join_gaps), so matches cover the arrangements of vision timers.
  int join_cycles = 0;
  bool paired_episodes = false;            ///< reseed the server at every episode from the match seed (see minisim)
  std::shared_ptr<spdlog::logger> logger;  ///< server and agent logs (null: silent)
  /// Players get their sees and sense_bodies as decoded records (minisim::server::decoded_see,
  /// decoded_sense_body), not as text to parse: the same numbers bit for bit, so the same match (the golden test
  /// checks it), in about half the time. false: every message as text, the reference path.
  bool typed_messages = true;
  /// Called after every message a player received, with its text (for a record: the text it stands for), the
  /// record it got instead of the text (null when it got the text) and the datagrams it sent in answer (for the
  /// golden test; null: none).
  std::function<void(int player, std::string_view text, const rcss::protocol::Message* typed,
                     const std::vector<std::string>& sent)>
      on_delivery;
};

/// A match in one thread: no sockets, no threads, no sleeping, no wall clock. Each player is keepaway_player's
/// KeepawayPlayer (the same client cycle and agent) over a PlayerChannel, stepped; the server runs the same sessions
/// as minisim over UDP.
class InProcessMatch {
 public:
  /// Builds the params, the server and the agents (keepers first, then takers). Throws std::invalid_argument.
  explicit InProcessMatch(MatchOptions options);
  ~InProcessMatch();
  InProcessMatch(const InProcessMatch&) = delete;
  InProcessMatch& operator=(const InProcessMatch&) = delete;

  /// Plays until `episodes` episodes have ended (in total, counting earlier calls); returns every record so far.
  /// Throws std::runtime_error when the cycle cap is hit first.
  const std::vector<EpisodeRecord>& run(int episodes);
  /// One turn of the lockstep: poll the server (runs a cycle when due), then deliver every queued datagram to its
  /// agent and every reply back to the server, until all queues are empty. Returns false once the server finished.
  bool advance();

  /// Episodes ended so far.
  const std::vector<EpisodeRecord>& episodes() const { return episodes_; }
  /// The .kwy text written so far (header and one line per episode).
  std::string kwy_text() const { return kwy_text_; }
  const minisim::server::Server& server() const { return *server_; }
  const minisim::MatchParams& params() const { return params_; }
  /// Player `index` (0-based, keepers first): its agent and its client cycle.
  const keepaway::KeepawayPlayer& player(int index) const { return *players_.at(static_cast<std::size_t>(index)); }
  int player_count() const { return static_cast<int>(players_.size()); }
  /// Server steps run so far.
  std::int64_t cycles() const { return server_->stats().cycles; }
  /// The virtual clock (ms).
  std::int64_t now_ms() const { return now_ms_; }

 private:
  class ChannelOutbox;
  void connect_all();
  /// Hands player `index`'s datagrams to the server.
  void forward(std::size_t index);
  void pump();
  void collect_episodes();

  MatchOptions options_;
  minisim::MatchParams params_;
  std::vector<std::unique_ptr<PlayerChannel>> channels_;  ///< before the outbox and players that refer to them
  std::unique_ptr<ChannelOutbox> outbox_;
  std::unique_ptr<minisim::server::Server> server_;
  std::vector<std::unique_ptr<keepaway::KeepawayPlayer>> players_;
  std::ostringstream kwy_stream_;
  std::shared_ptr<minisim::EpisodeLog> kwy_log_;
  std::unique_ptr<std::ofstream> kwy_file_;
  std::string kwy_text_;
  std::vector<EpisodeRecord> episodes_;
  std::int64_t now_ms_ = 0;
  int episodes_seen_ = 0;
  bool started_ = false;
};

/// Parses the episode lines of .kwy text (lines starting with '#' are skipped). Throws std::invalid_argument.
std::vector<EpisodeRecord> parse_kwy_text(const std::string& text);

/// Plays a new match with `options` until `episodes` episodes have ended; their durations in seconds (the cycle
/// length from the match's server::simulator_step), in play order. Throws as InProcessMatch does.
std::vector<double> play_episode_durations_s(MatchOptions options, int episodes);

}  // namespace trainer::inprocess
