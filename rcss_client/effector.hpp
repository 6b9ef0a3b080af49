// The effector: writes one cycle's commands into the datagram to send and tells the world model what was sent.
#pragma once

#include <string>

#include "rcss_client/protocol/commands.hpp"
#include "rcss_client/skills/command.hpp"

namespace rcss::client {

class WorldModel;

/// One cycle's outgoing commands. The server executes one body command per cycle, so a second one is dropped.
class Effector {
 public:
  explicit Effector(WorldModel& world) : world_(world) {}

  /// Starts the next cycle's datagram.
  void clear() {
    writer_.clear();
    body_written_ = false;
  }
  /// Writes `c` and notes it in the world model (its next prediction includes the effect). Returns false, writing
  /// nothing, for a second body command of the cycle (counted) and for (done) and (bye), which the client sends
  /// itself.
  bool add(const Command& c);
  /// The cycle's commands so far, e.g. "(dash 100)(turn_neck -12)(say \"0GL\")".
  const std::string& text() const { return writer_.str(); }
  bool empty() const { return writer_.empty(); }
  /// Body commands refused since construction.
  long dropped_body_commands() const { return dropped_body_commands_; }

 private:
  WorldModel& world_;
  protocol::CommandWriter writer_;
  bool body_written_ = false;
  long dropped_body_commands_ = 0;
};

}  // namespace rcss::client
