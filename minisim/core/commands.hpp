// Typed player and trainer commands as the server's parser produces them; the core applies them in player order.
// Sample wire forms: (dash 80 45), (kick 100 -30), (turn 30), (move -10 5), (change_view wide high), (say "ab").
#pragma once

#include <optional>
#include <string>
#include <variant>

#include "minisim/core/play_mode.hpp"
#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/protocol/player_commands.hpp"

namespace minisim {

using rcss::protocol::Side;
using rcss::protocol::Vec2;
using rcss::protocol::ViewQuality;
using rcss::protocol::ViewWidth;

namespace cmd {

using rcss::protocol::cmd::AttentionTo;
using rcss::protocol::cmd::Bye;
using rcss::protocol::cmd::Catch;
using rcss::protocol::cmd::Dash;
using rcss::protocol::cmd::Done;
using rcss::protocol::cmd::Kick;
using rcss::protocol::cmd::Move;
using rcss::protocol::cmd::PointTo;
using rcss::protocol::cmd::Say;
using rcss::protocol::cmd::Tackle;
using rcss::protocol::cmd::Turn;
using rcss::protocol::cmd::TurnNeck;

/// (change_view WIDTH [QUALITY]).
struct ChangeView {
  ViewWidth width = ViewWidth::kNormal;
  std::optional<ViewQuality> quality;  ///< nullopt: unchanged (v18+ form without quality)
};
/// (score): asks for (score T OUR THEIR).
struct Score {};
/// (sense_body): asks for a sense_body now.
struct SenseBodyRequest {};
/// (synch_see): switch the player to synchronous vision.
struct SynchSee {};
/// (ear on|off [our|opp] [partial|complete]).
struct Ear {
  bool on = true;
  std::optional<bool> our;  ///< nullopt: both teams
  std::optional<bool> complete;
};

}  // namespace cmd

/// Any player command.
using PlayerCommand = std::variant<cmd::Move, cmd::Dash, cmd::Turn, cmd::TurnNeck, cmd::Kick, cmd::Tackle, cmd::Catch,
                                   cmd::ChangeView, cmd::Say, cmd::PointTo, cmd::AttentionTo, cmd::Score,
                                   cmd::SenseBodyRequest, cmd::Done, cmd::Bye, cmd::SynchSee, cmd::Ear>;

namespace trainer_cmd {

/// (move (ball) X Y [VX VY]): field frame, m and m/cycle.
struct MoveBall {
  Vec2 pos;
  std::optional<Vec2> vel;
};
/// (move (player TEAM UNUM) X Y [DIR [VX VY]]): field frame; dir in deg.
struct MovePlayer {
  std::string team;
  int unum = 0;
  Vec2 pos;
  std::optional<double> body_deg;
  std::optional<Vec2> vel;
};
/// (change_mode MODE).
struct ChangeMode {
  PlayMode mode = PlayMode::kPlayOn;
};
/// (start): kick off (play_on in keepaway).
struct Start {};
/// (recover): restore every player's stamina, effort and recovery.
struct Recover {};
/// (eye on|off): see_global every cycle.
struct Eye {
  bool on = true;
};
/// (ear on|off).
struct Ear {
  bool on = true;
};
/// (look): one see_global now.
struct Look {};

}  // namespace trainer_cmd

/// Any trainer (offline coach) command.
using TrainerCommand =
    std::variant<trainer_cmd::MoveBall, trainer_cmd::MovePlayer, trainer_cmd::ChangeMode, trainer_cmd::Start,
                 trainer_cmd::Recover, trainer_cmd::Eye, trainer_cmd::Ear, trainer_cmd::Look>;

}  // namespace minisim
