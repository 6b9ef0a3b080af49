// Typed player and trainer commands as the server's parser produces them; the core applies them in player order.
// Sample wire forms: (dash 80 45), (kick 100 -30), (turn 30), (move -10 5), (change_view wide high), (say "ab").
#pragma once

#include <optional>
#include <string>
#include <variant>

#include "minisim/core/play_mode.hpp"
#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/messages.hpp"

namespace minisim {

using rcss::protocol::Side;
using rcss::protocol::Vec2;
using rcss::protocol::ViewQuality;
using rcss::protocol::ViewWidth;

namespace cmd {

/// (move X Y): place the player before kick-off, in the player's own side frame (m; the core mirrors the right side).
struct Move {
  Vec2 pos;
};
/// (dash POWER [DIR]): power in [min_dash_power, max_dash_power], direction relative to the body (deg).
struct Dash {
  double power = 0.0;
  double dir_deg = 0.0;
};
/// (turn MOMENT): moment in deg, reduced by speed and inertia_moment.
struct Turn {
  double moment_deg = 0.0;
};
/// (turn_neck MOMENT): neck moment in deg, relative, within minneckmoment..maxneckmoment.
struct TurnNeck {
  double moment_deg = 0.0;
};
/// (kick POWER DIR): power in [minpower, maxpower], direction relative to the body (deg).
struct Kick {
  double power = 0.0;
  double dir_deg = 0.0;
};
/// (tackle POWER_OR_DIR [on|off]): accepted and counted; foul is the v14+ second argument.
struct Tackle {
  double power_or_dir = 0.0;
  bool foul = false;
};
/// (catch DIR): accepted and counted (deg relative to the body).
struct Catch {
  double dir_deg = 0.0;
};
/// (change_view WIDTH [QUALITY]).
struct ChangeView {
  ViewWidth width = ViewWidth::kNormal;
  std::optional<ViewQuality> quality;  ///< nullopt: unchanged (v18+ form without quality)
};
/// (say MSG): the message text without quotes.
struct Say {
  std::string message;
};
/// (pointto DIST DIR) or (pointto off).
struct PointTo {
  bool off = false;
  double dist = 0.0;     ///< m
  double dir_deg = 0.0;  ///< relative to the body
};
/// (attentionto our|opp|l|r UNUM) or (attentionto off).
struct AttentionTo {
  bool off = false;
  bool our = true;  ///< true: own team, false: opponents
  int unum = 0;
};
/// (score): asks for (score T OUR THEIR).
struct Score {};
/// (sense_body): asks for a sense_body now.
struct SenseBodyRequest {};
/// (done): synchronous mode, the player has finished its cycle.
struct Done {};
/// (bye): the player leaves.
struct Bye {};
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
