// Formats a cycle's commands in rcssserver's player command grammar.
#include "keepaway_agent/actions.hpp"

#include <cmath>

#include "rcss_client/protocol/format_g.hpp"

namespace keepaway {

namespace {

void append_number(std::string& out, double v) {
  if (!std::isfinite(v)) v = 0.0;
  if (std::fabs(v) < 5e-7) v = 0.0;
  rcss::protocol::append_g6(out, v);  // "%.6g"
}

}  // namespace

std::string format_commands(const CycleCommands& c) {
  std::string out;
  switch (c.body.kind) {
    case BodyCommand::Kind::kNone: break;
    case BodyCommand::Kind::kDash:
      out += "(dash ";
      append_number(out, c.body.power);
      out += ')';
      break;
    case BodyCommand::Kind::kTurn:
      out += "(turn ";
      append_number(out, c.body.dir_deg);
      out += ')';
      break;
    case BodyCommand::Kind::kKick:
      out += "(kick ";
      append_number(out, c.body.power);
      out += ' ';
      append_number(out, c.body.dir_deg);
      out += ')';
      break;
  }
  if (c.turn_neck_deg) {
    out += "(turn_neck ";
    append_number(out, *c.turn_neck_deg);
    out += ')';
  }
  if (!c.say.empty()) {
    out += "(say \"";
    out += c.say;
    out += "\")";
  }
  return out;
}

}  // namespace keepaway
