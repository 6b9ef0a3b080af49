// A keepaway player without transport: datagrams in, datagrams out (decode, world update, decide, encode).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include <spdlog/logger.h>

#include "keepaway_agent/keeper.hpp"
#include "keepaway_agent/policy.hpp"
#include "keepaway_agent/taker.hpp"
#include "rcss_client/protocol/decoder.hpp"
#include "rcss_client/world/world_model.hpp"

namespace keepaway {

enum class Role { kKeeper, kTaker };

/// How an agent is set up (from the command line).
struct AgentConfig {
  Role role = Role::kKeeper;
  int keepers = 3;
  int takers = 2;
  std::string team = "keepers";
  int version = 15;       ///< protocol version sent in (init ...)
  double min_conf = 0.3;  ///< a player below this confidence counts as unknown
  bool say = true;        ///< share ball and own position with (say ...)
};

/// Counters for the log and tests.
struct AgentStats {
  long datagrams = 0;
  long decode_errors = 0;
  long server_errors = 0;  ///< (error ...) replies
  long cycles_acted = 0;
  long episodes = 0;        ///< episode resets heard
  long episode_cycles = 0;  ///< cycles of completed episodes, summed
  long heard_fused = 0;     ///< teammates' says that updated the world model
};

/// One player. Feed every received datagram to on_datagram; send what it appends, in order.
class KeepawayAgent {
 public:
  /// `policy` is required for keepers and ignored for takers; `rng` is the agent's seeded stream.
  KeepawayAgent(AgentConfig config, std::unique_ptr<Policy> policy, std::mt19937_64 rng,
                std::shared_ptr<spdlog::logger> log);

  /// Builds the keeper's policy for its uniform number once the init reply gives it (nn: files hold one block per
  /// number).
  void set_policy_factory(std::function<std::unique_ptr<Policy>(int unum)> factory) {
    policy_factory_ = std::move(factory);
  }
  /// The first datagram: (init TEAM (version V)).
  std::string init_command() const;
  /// Handles one datagram; appends the datagrams to send to `out`.
  void on_datagram(std::string_view text, std::vector<std::string>& out);
  /// The same for a message already decoded (in-process matches hand sees over as records; what the agent does
  /// with one is what it does with its text).
  void on_message(const rcss::protocol::Message& message, std::vector<std::string>& out);
  /// One cycle's decision from the current world model (what on_datagram sends on (think) or sense_body).
  CycleCommands decide();

  const rcss::client::WorldModel& world() const { return wm_; }
  rcss::client::WorldModel& world() { return wm_; }
  const AgentStats& stats() const { return stats_; }
  const Keeper* keeper() const { return keeper_ ? &*keeper_ : nullptr; }
  /// Saves what the keeper's policy has learned (a no-op for takers and fixed policies); throws on an I/O error.
  void flush_policy() {
    if (keeper_) keeper_->flush_policy();
  }
  bool synchronous() const { return synchronous_; }
  bool initialised() const { return initialised_; }
  const AgentConfig& config() const { return config_; }

 private:
  void handle_(const rcss::protocol::Message& message, std::vector<std::string>& out);
  void fuse_hear(const rcss::protocol::Hear& hear);
  void act(std::vector<std::string>& out, bool done);
  void note_commands(const CycleCommands& c);
  void log_belief(const std::string& commands) const;
  /// This cycle's say: the ball and self as predicted after the commands just noted; empty with say off.
  std::string report() const;
  void track_episode();

  AgentConfig config_;
  std::function<std::unique_ptr<Policy>(int)> policy_factory_;
  std::optional<Keeper> keeper_;
  Taker taker_;
  std::mt19937_64 rng_;
  std::shared_ptr<spdlog::logger> log_;
  rcss::protocol::MessageDecoder decoder_;
  rcss::protocol::Message msg_;
  rcss::client::WorldModel wm_;
  bool synchronous_ = false;
  bool initialised_ = false;
  int episode_start_time_ = -1;
  int last_acted_cycle_ = -1;
  AgentStats stats_;
};

}  // namespace keepaway
