// Server: the transport-independent core of minisim's server half. Datagrams (client id, text) in, datagrams out
// through an Outbox; advanced by poll(now_ms) from whatever clock drives it (real time, synchronous, in-process).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "minisim/core/episode_log.hpp"
#include "minisim/core/match_params.hpp"
#include "minisim/core/simulation.hpp"
#include "minisim/server/command_parser.hpp"
#include "minisim/server/synch_schedule.hpp"

namespace spdlog {
class logger;
}

namespace minisim::server {

class GameLogWriter;

/// A client's identity as the transport assigns it (one per remote endpoint and port).
using ClientId = std::uint32_t;

/// Where the server's replies go. Texts carry no NUL; the transport adds the terminator rcssserver sends.
class Outbox {
 public:
  virtual ~Outbox() = default;
  /// Sends one datagram to a client.
  virtual void send(ClientId client, std::string_view text) = 0;
  /// Forgets a client (bye, refused init): its reply socket can be closed.
  virtual void drop(ClientId client) = 0;
  /// A player's see as its record, for an in-process receiver that reads records: true when taken (no text is
  /// written); false, the default, has the server send the text.
  virtual bool send_see(ClientId /*client*/, const VisualSensation& /*see*/, int /*version*/) { return false; }
  /// The same for a player's sense_body.
  virtual bool send_sense_body(ClientId /*client*/, const BodySensation& /*body*/, int /*version*/) { return false; }
};

/// Behaviour that is not an rcssserver parameter.
struct ServerOptions {
  int max_episodes = 0;                  ///< finish after this many keepaway episodes (0: never)
  std::int64_t synch_timeout_ms = 1250;  ///< synchronous mode: a cycle goes on without a client after this (ms)
  int absent_after_missed = 20;          ///< consecutive missed cycles after which a silent client is not waited for
  std::int64_t idle_cycle_ms = 100;      ///< synchronous mode with nobody connected before kick-off: cycle period (ms)
  /// Synchronous mode, game time 0: least ms between thinks. rcssserver sleeps 50 ms there, which the minisim program
  /// (wall clock) copies; drivers in virtual time (in-process matches, tests) leave it at 0.
  std::int64_t prekickoff_think_ms = 0;
  std::optional<std::uint64_t> episode_reseed;  ///< paired episodes (Simulation::set_episode_reseed); none: off
};

/// Counters for logs, tests and benchmarks.
struct ServerStats {
  std::int64_t cycles = 0;  ///< steps run
  std::int64_t datagrams_in = 0;
  std::int64_t datagrams_out = 0;
  std::int64_t bad_commands = 0;           ///< commands refused with an error reply
  std::int64_t missed_cycles = 0;          ///< synchronous cycles that went on without a client's (done)
  std::int64_t monitor_datagrams_out = 0;  ///< shows and replies to monitors
};

/// The server: sessions, handshake, command routing, per-cycle sensing, real-time and synchronous cycle rules.
class Server {
 public:
  /// `params` must outlive the server. `seed` seeds the Simulation's random streams. `logger` may be null.
  Server(const MatchParams& params, std::uint64_t seed, ServerOptions options, Outbox& outbox,
         std::shared_ptr<spdlog::logger> logger);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Handles one datagram from `client` on a `kind` port at time `now_ms` (ms of the driving clock).
  void receive(ClientKind kind, ClientId client, std::string_view datagram, std::int64_t now_ms);
  /// Runs every cycle that is due at `now_ms`; returns the time (ms) of the next thing due.
  std::int64_t poll(std::int64_t now_ms);
  /// True once max_episodes episodes have ended.
  bool finished() const { return finished_; }

  /// Sets the keepaway episode log (passed on to the Simulation).
  void set_episode_log(std::shared_ptr<EpisodeLog> log);
  /// Sets the game log (.rcg) written after every step. May be null.
  void set_game_log(std::shared_ptr<GameLogWriter> log) { game_log_ = std::move(log); }
  const Simulation& simulation() const { return *sim_; }
  const ServerStats& stats() const { return stats_; }
  /// Number of connected players.
  int player_count() const;
  /// Number of connected monitors.
  int monitor_count() const { return static_cast<int>(monitors_.size()); }

 private:
  struct Session {
    ClientKind kind = ClientKind::kPlayer;
    int version = 3;
    PlayerId player = 0;         ///< players only
    Side side = Side::kNeutral;  ///< players and online coaches
    bool eye = false, ear = false;
    bool awaiting_done = false;  ///< think sent, done not yet received
    int missed = 0;              ///< consecutive synchronous cycles without (done)
    int see_count = 0;           ///< synchronous mode: visual ticks since the last see (rcssserver's send count)
  };

  void handle_init(ClientKind kind, ClientId client, std::string_view datagram);
  void handle_monitor_init(ClientId client, int version);
  void handle_monitor(ClientId client, std::string_view datagram);
  void send_monitor_shows();
  void send_parameters(ClientId client, int version);
  void handle_player(ClientId client, Session& s, const cmd::ClientCommand& c);
  void handle_coach(ClientId client, Session& s, const cmd::ClientCommand& c);
  void run_cycle(std::int64_t now_ms);
  void run_synch_until_think(std::int64_t now_ms);
  void step(std::int64_t now_ms);
  void send_referee_hears();
  void send_sense_bodies();
  void send_see(ClientId client, const Session& s);
  void send_sense_body(ClientId client, const Session& s);
  void send_visual_tick();
  void send_synch_visuals();
  void send_coach_visuals();
  void send_think();
  void try_start(std::int64_t now_ms, bool in_step);
  bool apply_trainer(const TrainerCommand& command);
  void send_hear(ClientId client, const Session& s, const AuralSensation& a);
  bool all_done() const;
  void send(ClientId client, std::string_view text);
  void drop(ClientId client);

  const MatchParams& params_;
  ServerOptions options_;
  Outbox& outbox_;
  std::shared_ptr<spdlog::logger> log_;
  std::unique_ptr<Simulation> sim_;
  std::shared_ptr<GameLogWriter> game_log_;
  CommandParser parser_;
  ParsedCommands parsed_;
  std::unordered_map<ClientId, Session> sessions_;
  struct Monitor {
    ClientId client = 0;
    int version = 3;
  };
  std::vector<Monitor> monitors_;  ///< in connection order; never waited for in synchronous mode
  std::vector<ClientId> order_;    ///< clients in connection order (deterministic sending)
  struct DeferredInit {
    ClientKind kind;
    ClientId client;
    std::string datagram;
  };
  std::vector<DeferredInit> deferred_inits_;  ///< inits sent during the pause before a think, read after it
  /// Thinks to nobody before the first player's init is read: rcssserver's loop runs from its start, so the first
  /// player joins at a chance third of its 300 ms period of see ticks (which sets whose sees come after the think
  /// at synch_offset 60); minisim draws that third from its seed (0, 1 or 2).
  int first_join_thinks_ = 0;
  std::vector<PlayerCommands> pending_;  ///< per player id, commands for the next step
  std::string text_;                     ///< reusable encode buffer
  VisualSensation visual_;
  SynchSchedule schedule_;          ///< synchronous mode: rcssserver's loop in virtual time
  std::vector<SynchEvent> events_;  ///< reusable event buffer
  ServerStats stats_;
  bool started_clock_ = false;
  std::int64_t first_step_ms_ = 0;
  std::int64_t next_cycle_ms_ = 0;
  std::int64_t think_sent_ms_ = 0;
  std::int64_t next_think_ms_ = 0;  ///< before the clock starts: the earliest time of the next cycle
  bool think_outstanding_ = false;
  bool start_requested_ = false;
  bool start_wait_logged_ = false;
  bool finished_ = false;
};

}  // namespace minisim::server
