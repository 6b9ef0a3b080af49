// The typed player commands skills return and player_client sends (encoded to rcssserver text, fed to the world model).
// Sample wire forms: (dash 100 0), (turn 30), (turn_neck -45), (kick 80 -30), (move -10 5), (say "ab"), (done).
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "rcss_client/protocol/commands.hpp"
#include "rcss_client/protocol/geometry.hpp"

namespace rcss::client {

class WorldModel;

namespace cmd {
/// (dash POWER DIR): power in [min_dash_power, max_dash_power], direction relative to the body (deg).
struct Dash {
  double power = 0.0;
  double dir_deg = 0.0;
};
/// (turn MOMENT): moment in deg, divided by 1 + inertia_moment * speed by the server.
struct Turn {
  double moment_deg = 0.0;
};
/// (turn_neck MOMENT): relative neck turn in deg (the neck stays within minneckang..maxneckang).
struct TurnNeck {
  double moment_deg = 0.0;
};
/// (kick POWER DIR): power in [minpower, maxpower], direction relative to the body (deg).
struct Kick {
  double power = 0.0;
  double dir_deg = 0.0;
};
/// (move X Y): before kick-off, in the player's own side frame (m).
struct Move {
  protocol::Vec2 pos;
};
/// (say "MSG").
struct Say {
  std::string message;
};
/// (change_view WIDTH [QUALITY]).
struct ChangeView {
  protocol::ViewWidthCmd width = protocol::ViewWidthCmd::kNormal;
  protocol::ViewQualityCmd quality = protocol::ViewQualityCmd::kNone;  ///< kNone: the v18+ form without quality
};
/// (catch DIR).
struct Catch {
  double dir_deg = 0.0;
};
/// (tackle POWER_OR_DIR).
struct Tackle {
  double power_or_dir = 0.0;
};
/// (pointto DIST DIR) or (pointto off).
struct PointTo {
  bool off = false;
  double dist = 0.0;
  double dir_deg = 0.0;
};
/// (attentionto our|opp UNUM) or (attentionto off).
struct AttentionTo {
  bool off = false;
  bool our = true;
  int unum = 0;
};
/// (done): the end of a synchronous-mode cycle.
struct Done {};
/// (bye): leave the server.
struct Bye {};
}  // namespace cmd

/// One player command.
using Command = std::variant<cmd::Dash, cmd::Turn, cmd::TurnNeck, cmd::Kick, cmd::Move, cmd::Say, cmd::ChangeView,
                             cmd::Catch, cmd::Tackle, cmd::PointTo, cmd::AttentionTo, cmd::Done, cmd::Bye>;
/// The commands of one cycle, in sending order.
using Commands = std::vector<Command>;

/// True for the body commands of which the server executes one per cycle (dash, turn, kick, move, catch, tackle).
bool is_body_command(const Command& c);

/// Writes the command's rcssserver text through the protocol's CommandWriter, e.g. "(dash 100)".
void write_command(const Command& c, protocol::CommandWriter& writer);
/// Appends the command's text to `out`.
void append_command_text(const Command& c, std::string& out);
/// The concatenated text of several commands, as one datagram carries them.
std::string commands_text(const Commands& cs);

/// Tells the world model about a sent command so its next prediction includes the effect.
void note_sent(WorldModel& wm, const Command& c);

}  // namespace rcss::client
