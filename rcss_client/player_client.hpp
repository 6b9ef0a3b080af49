// The player's one cycle over any DatagramChannel (UDP, loopback, in-process): handshake, receive, decode, update the
// world model, let a PlayerBrain decide once per cycle, write its commands through the Effector and send them; on
// synchronous servers ((think) answered by the commands, then (done)) and real-time ones alike.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <spdlog/logger.h>

#include "rcss_client/effector.hpp"
#include "rcss_client/net/datagram_channel.hpp"
#include "rcss_client/player_brain.hpp"
#include "rcss_client/protocol/decoder.hpp"
#include "rcss_client/world/world_model.hpp"

namespace rcss::client {

/// How the client connects and how long it waits.
struct PlayerClientOptions {
  std::string team_name = "Keepers";               ///< sent in (init TEAM ...)
  int version = 15;                                ///< protocol version, 12 to 19
  bool goalie = false;                             ///< adds (goalie) to the init
  std::chrono::milliseconds server_timeout{5000};  ///< run(): no datagram this long means the server went away
  WorldModelOptions world;                         ///< tuning of the world model
};

/// Checks the options; throws std::invalid_argument naming the field and the allowed range.
void validate(const PlayerClientOptions& options);

/// Sees every decoded message after the world model and the brain took it (tools around a player: join chains,
/// recorders).
using ObserveFn = std::function<void(const protocol::Message&, const WorldModel&)>;

/// Counters of what happened, for logs and tests.
struct ClientStats {
  long datagrams = 0;              ///< received (text or decoded)
  long decode_errors = 0;          ///< dropped: did not decode (logged at warn)
  long server_errors = 0;          ///< (error ...) replies
  long server_warnings = 0;        ///< (warning ...) replies
  long decisions = 0;              ///< cycles the brain acted in
  long sent = 0;                   ///< datagrams sent
  long dropped_body_commands = 0;  ///< extra body commands of one cycle not sent
};

/// Limits of run().
struct RunControl {
  const std::atomic<bool>* stop = nullptr;     ///< set (e.g. from a signal handler) to stop cleanly
  long max_decisions = -1;                     ///< stop after this many decisions (-1: no limit)
  std::chrono::milliseconds check_every{200};  ///< how often a quiet wait looks at `stop`
};

/// Why run() returned.
struct RunResult {
  enum class Reason {
    kServerGone,
    kNoReply,
    kStopped,
    kChannelClosed,
    kRefused,
    kCycleLimit
  } reason = Reason::kStopped;
  std::string message;  ///< human-readable, e.g. "server went away: no datagram for 5 s"
};

/// One player connection. Steppable without threads (start, then poll_one / poll / handle), or blocking (run).
class PlayerClient {
 public:
  /// `channel` and `brain` must outlive the client. A null logger logs nowhere. Throws std::invalid_argument.
  PlayerClient(DatagramChannel& channel, PlayerClientOptions options, PlayerBrain& brain,
               std::shared_ptr<spdlog::logger> logger = nullptr);

  /// The init datagram: (init TEAM (version V) [(goalie)]).
  std::string init_text() const;
  /// Sends the init.
  void start();
  /// Handles one datagram's text (NUL already stripped): decode, then as handle(message).
  void handle(std::string_view datagram);
  /// Handles a decoded message: world model, brain, and on (think) or a new real-time cycle the brain's commands.
  void handle(const protocol::Message& message);
  /// Handles the oldest message waiting on the channel, without blocking; false when none waits.
  bool poll_one();
  /// Handles every message waiting on the channel without blocking; returns how many.
  int poll();
  /// start(), then receive and handle until the server goes away (server_timeout), never answers, refuses the init,
  /// the channel closes, `control` says stop, or stop() is called.
  RunResult run(const RunControl& control = {});
  /// Makes run() return after the current datagram; sends (bye) when `say_bye`.
  void stop(bool say_bye = true);

  /// Sets an observer of decoded messages.
  void set_observer(ObserveFn observe) { observe_ = std::move(observe); }

  const WorldModel& world() const { return world_; }
  WorldModel& world_mut() { return world_; }
  const ClientStats& stats() const { return stats_; }
  /// True once the init reply arrived.
  bool connected() const { return connected_; }
  /// True when the server runs in synchronous mode (synch_mode parameter, or a (think) was seen).
  bool synchronous() const { return synchronous_; }
  /// The text of the init refusal ((error ...) before the init reply), empty when none.
  const std::string& refusal() const { return refusal_; }

 private:
  void act(bool with_done);
  void send(std::string_view text);
  /// Synchronous mode from now on (the server said so, or sent a (think)); logged once.
  void set_synchronous();

  DatagramChannel& channel_;
  PlayerClientOptions options_;
  PlayerBrain& brain_;
  ObserveFn observe_;
  std::shared_ptr<spdlog::logger> log_;
  protocol::MessageDecoder decoder_;
  protocol::Message message_;
  WorldModel world_;
  Effector effector_;
  ClientStats stats_;
  std::string buffer_;
  std::string refusal_;
  bool connected_ = false;
  bool synchronous_ = false;
  bool stop_ = false;
  int acted_cycle_ = -1;
};

}  // namespace rcss::client
