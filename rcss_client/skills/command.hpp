// The typed player commands skills return and the Effector sends (encoded to rcssserver text, fed to the world model).
// Sample wire forms: (dash 100 0), (turn 30), (turn_neck -45), (kick 80 -30), (move -10 5), (say "ab"), (done).
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "rcss_client/protocol/commands.hpp"
#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/player_commands.hpp"

namespace rcss::client {

class WorldModel;

namespace cmd {
using protocol::cmd::AttentionTo;
using protocol::cmd::Bye;
using protocol::cmd::Catch;
using protocol::cmd::Dash;
using protocol::cmd::Done;
using protocol::cmd::Kick;
using protocol::cmd::Move;
using protocol::cmd::PointTo;
using protocol::cmd::Say;
using protocol::cmd::Tackle;
using protocol::cmd::Turn;
using protocol::cmd::TurnNeck;
/// (change_view WIDTH [QUALITY]).
struct ChangeView {
  protocol::ViewWidthCmd width = protocol::ViewWidthCmd::kNormal;
  protocol::ViewQualityCmd quality = protocol::ViewQualityCmd::kNone;  ///< kNone: the v18+ form without quality
};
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
/// The concatenated text of several commands, as one datagram carries them.
std::string commands_text(const Commands& cs);

/// Tells the world model about a sent command so its next prediction includes the effect.
void note_sent(WorldModel& wm, const Command& c);

}  // namespace rcss::client
