// The player's cycle over any DatagramChannel: handshake, receive, decode, update the world model, decide through a
// callback, encode and send; real-time and synchronous ((think) answered by the commands then (done)) servers.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include <spdlog/logger.h>

#include "rcss_client/net/datagram_channel.hpp"
#include "rcss_client/protocol/decoder.hpp"
#include "rcss_client/skills/command.hpp"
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

/// The decision: the commands to send this cycle, from the world model (at most one body command is sent).
using DecideFn = std::function<Commands(const WorldModel&)>;
/// Sees every decoded message after the world model took it (e.g. to read teammates' says).
using ObserveFn = std::function<void(const protocol::Message&, const WorldModel&)>;

/// Counters of what happened, for logs and tests.
struct ClientStats {
  long datagrams = 0;              ///< received
  long decode_errors = 0;          ///< dropped: did not decode (logged at warn)
  long server_errors = 0;          ///< (error ...) replies
  long server_warnings = 0;        ///< (warning ...) replies
  long decisions = 0;              ///< DecideFn calls
  long sent = 0;                   ///< datagrams sent
  long dropped_body_commands = 0;  ///< extra body commands of one cycle not sent
};

/// Why run() returned.
struct RunResult {
  enum class Reason { kServerGone, kStopped, kChannelClosed, kRefused } reason = Reason::kStopped;
  std::string message;  ///< human-readable, e.g. "server went away: no datagram for 5 s"
};

/// One player connection. Steppable without threads (start, then handle or poll), or blocking (run).
class PlayerClient {
 public:
  /// `channel` must outlive the client. A null logger logs nowhere.
  PlayerClient(DatagramChannel& channel, PlayerClientOptions options, DecideFn decide,
               std::shared_ptr<spdlog::logger> logger = nullptr);

  /// Sends (init TEAM (version V) [(goalie)]).
  void start();
  /// Handles one datagram's text (NUL already stripped): decode, update, and on (think) or a new cycle decide/send.
  void handle(std::string_view datagram);
  /// Handles every datagram waiting on the channel without blocking; returns how many.
  int poll();
  /// start(), then receive and handle until the server goes away (server_timeout), stop(), or a refused init.
  RunResult run();
  /// Makes run() return after the current datagram; sends (bye) when `say_bye`.
  void stop(bool say_bye = true);

  /// Sets an observer of decoded messages.
  void set_observer(ObserveFn observe) { observe_ = std::move(observe); }

  const WorldModel& world() const { return world_; }
  /// The model for an agent that fuses extra information (e.g. teammates' says) into it.
  WorldModel& world_mut() { return world_; }
  const ClientStats& stats() const { return stats_; }
  /// True once the init reply arrived.
  bool connected() const { return connected_; }
  /// True when the server runs in synchronous mode (synch_mode parameter, or a (think) was seen).
  bool synchronous() const { return synchronous_; }
  /// The text of the last init refusal ((error ...) before the init reply), empty when none.
  const std::string& refusal() const { return refusal_; }

 private:
  void decide_and_send(bool with_done);

  DatagramChannel& channel_;
  PlayerClientOptions options_;
  DecideFn decide_;
  ObserveFn observe_;
  std::shared_ptr<spdlog::logger> log_;
  protocol::MessageDecoder decoder_;
  protocol::CommandWriter writer_;
  protocol::Message message_;
  WorldModel world_;
  ClientStats stats_;
  std::string buffer_;
  std::string refusal_;
  bool connected_ = false;
  bool synchronous_ = false;
  bool stop_ = false;
  int decided_cycle_ = -1;
};

}  // namespace rcss::client
