// One cycle's commands of a keepaway agent (body, neck, say) and their text form on the wire.
#pragma once

#include <optional>
#include <string>

namespace keepaway {

/// The one body command of a cycle.
struct BodyCommand {
  enum class Kind { kNone, kDash, kTurn, kKick } kind = Kind::kNone;
  double power = 0.0;    ///< dash or kick power
  double dir_deg = 0.0;  ///< kick direction relative to the body; turn moment (deg)
  static BodyCommand none() { return {}; }
  static BodyCommand dash(double power) { return {Kind::kDash, power, 0.0}; }
  static BodyCommand turn(double moment_deg) { return {Kind::kTurn, 0.0, moment_deg}; }
  static BodyCommand kick(double power, double dir_deg) { return {Kind::kKick, power, dir_deg}; }
};

/// Everything an agent sends in one cycle.
struct CycleCommands {
  BodyCommand body;
  std::optional<double> turn_neck_deg;  ///< relative neck moment
  std::string say;                      ///< at most 10 characters, empty: nothing said
};

/// The commands as one datagram, e.g. "(dash 100)(turn_neck -12)(say \"abc\")"; empty when there is nothing to send.
std::string format_commands(const CycleCommands& c);

}  // namespace keepaway
