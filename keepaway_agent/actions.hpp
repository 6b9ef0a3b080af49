// One cycle's commands of a keepaway agent (body, neck, say) and their text form on the wire.
#pragma once

#include <optional>
#include <string>

#include "rcss_client/skills/body_command.hpp"

namespace keepaway {

/// The one body command of a cycle (the client library's skills return it).
using BodyCommand = rcss::client::skills::BodyCommand;

/// Everything an agent sends in one cycle.
struct CycleCommands {
  BodyCommand body;
  std::optional<double> turn_neck_deg;  ///< relative neck moment
  std::string say;                      ///< at most 10 characters, empty: nothing said
};

/// The commands as one datagram, e.g. "(dash 100)(turn_neck -12)(say \"abc\")"; empty when there is nothing to send.
std::string format_commands(const CycleCommands& c);

}  // namespace keepaway
