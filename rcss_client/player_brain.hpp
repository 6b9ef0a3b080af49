// The decision side of a player: what PlayerClient's cycle asks of a team's code (keepaway agents, tests, examples).
#pragma once

#include "rcss_client/effector.hpp"
#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/world/world_model.hpp"

namespace rcss::client {

/// Called by PlayerClient from its one thread, in message order. Every hook has a do-nothing default.
class PlayerBrain {
 public:
  virtual ~PlayerBrain() = default;
  /// The init reply arrived (the world model already has the side and number).
  virtual void on_connected(const protocol::InitReply& /*reply*/, WorldModel& /*world*/) {}
  /// After the world model took `message` (e.g. to fuse what teammates said, or to notice an episode reset).
  virtual void on_message(const protocol::Message& /*message*/, WorldModel& /*world*/) {}
  /// Once per cycle once connected: this cycle's commands, written through `out`, which tells `world` of each as it
  /// is added (so a say added last can report the state the body command leads to).
  virtual void act(const WorldModel& /*world*/, Effector& /*out*/) {}
};

}  // namespace rcss::client
