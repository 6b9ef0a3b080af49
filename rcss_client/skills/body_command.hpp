// The one body command a skill returns for a cycle (none, dash, turn or kick), and its player_client Command form.
#pragma once

#include <optional>

#include "rcss_client/skills/command.hpp"

namespace rcss::client::skills {

/// The one body command of a cycle, as the skills choose it.
struct BodyCommand {
  enum class Kind { kNone, kDash, kTurn, kKick } kind = Kind::kNone;
  double power = 0.0;    ///< dash or kick power
  double dir_deg = 0.0;  ///< kick direction relative to the body; turn moment (deg)
  static BodyCommand none() { return {}; }
  static BodyCommand dash(double power) { return {Kind::kDash, power, 0.0}; }
  static BodyCommand turn(double moment_deg) { return {Kind::kTurn, 0.0, moment_deg}; }
  static BodyCommand kick(double power, double dir_deg) { return {Kind::kKick, power, dir_deg}; }
};

/// The command player_client sends for `c` ((dash P), (turn M) or (kick P D)); nullopt for none.
inline std::optional<Command> to_command(const BodyCommand& c) {
  switch (c.kind) {
    case BodyCommand::Kind::kDash: return Command{cmd::Dash{c.power, 0.0}};
    case BodyCommand::Kind::kTurn: return Command{cmd::Turn{c.dir_deg}};
    case BodyCommand::Kind::kKick: return Command{cmd::Kick{c.power, c.dir_deg}};
    case BodyCommand::Kind::kNone: break;
  }
  return std::nullopt;
}

}  // namespace rcss::client::skills
