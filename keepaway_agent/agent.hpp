// A keepaway player: the agent (a PlayerBrain: policy, says, episodes) and the client cycle that runs it.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include <spdlog/logger.h>

#include "keepaway_agent/keeper.hpp"
#include "keepaway_agent/policy.hpp"
#include "keepaway_agent/taker.hpp"
#include "rcss_client/player_client.hpp"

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

/// What only a keepaway player counts (the client counts datagrams, errors and decisions).
struct AgentStats {
  long episodes = 0;        ///< episode resets heard
  long episode_cycles = 0;  ///< cycles of completed episodes, summed
  long heard_fused = 0;     ///< teammates' says that updated the world model
};

/// One keeper's or taker's decisions, run by rcss::client::PlayerClient's cycle (over UDP and in-process alike):
/// binds the keeper's policy to its uniform number, fuses teammates' says, notices episode resets, and each cycle
/// writes its body and neck commands and then a say of where it expects the ball and itself after them.
class KeepawayAgent final : public rcss::client::PlayerBrain {
 public:
  /// `policy` is required for keepers and ignored for takers; `rng` is the agent's seeded stream.
  KeepawayAgent(AgentConfig config, std::unique_ptr<Policy> policy, std::mt19937_64 rng,
                std::shared_ptr<spdlog::logger> log);

  /// Builds the keeper's policy for its uniform number once the init reply gives it (nn: files hold one block per
  /// number).
  void set_policy_factory(std::function<std::unique_ptr<Policy>(int unum)> factory) {
    policy_factory_ = std::move(factory);
  }
  /// The client options of this agent's team and protocol version.
  rcss::client::PlayerClientOptions client_options() const;

  void on_connected(const rcss::protocol::InitReply& reply, rcss::client::WorldModel& world) override;
  void on_message(const rcss::protocol::Message& message, rcss::client::WorldModel& world) override;
  void act(const rcss::client::WorldModel& world, rcss::client::Effector& out) override;

  const AgentStats& stats() const { return stats_; }
  const Keeper* keeper() const { return keeper_ ? &*keeper_ : nullptr; }
  /// Saves what the keeper's policy has learned (a no-op for takers and fixed policies); throws on an I/O error.
  void flush_policy() {
    if (keeper_) keeper_->flush_policy();
  }
  const AgentConfig& config() const { return config_; }

 private:
  void log_belief(const rcss::client::WorldModel& wm, const std::string& commands) const;
  void track_episode(const rcss::client::WorldModel& wm);

  AgentConfig config_;
  std::function<std::unique_ptr<Policy>(int)> policy_factory_;
  std::optional<Keeper> keeper_;
  Taker taker_;
  std::mt19937_64 rng_;
  std::shared_ptr<spdlog::logger> log_;
  int episode_start_time_ = -1;
  AgentStats stats_;
};

/// A keepaway player: its agent and the client cycle that runs it over `channel`, which must outlive it.
struct KeepawayPlayer {
  KeepawayPlayer(rcss::client::DatagramChannel& channel, AgentConfig config, std::unique_ptr<Policy> policy,
                 std::mt19937_64 rng, const std::shared_ptr<spdlog::logger>& log,
                 std::chrono::milliseconds server_timeout = std::chrono::milliseconds(5000));
  KeepawayAgent agent;
  rcss::client::PlayerClient client;
};

}  // namespace keepaway
