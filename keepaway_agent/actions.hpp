// One cycle's decision of a keeper or taker: its body command and neck turn (the agent adds the say).
#pragma once

#include <optional>

#include "rcss_client/skills/body_command.hpp"

namespace keepaway {

/// The one body command of a cycle (the client library's skills return it).
using BodyCommand = rcss::client::skills::BodyCommand;

/// What a keeper or taker decides in one cycle.
struct CycleCommands {
  BodyCommand body;
  std::optional<double> turn_neck_deg;  ///< relative neck moment
};

}  // namespace keepaway
