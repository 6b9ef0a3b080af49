// Every command the server accepts from players, the trainer and online coaches: the core's typed commands plus the
// session-level ones the server handles itself (init options, clang, compression, coach say, team_names...).
// Sample: (dash 80 45)(turn_neck -30)(say "p1 3.2")(done)
#pragma once

#include <string>
#include <variant>

#include "minisim/core/commands.hpp"

namespace minisim::server::cmd {

// Player commands applied by the core (minisim/core/commands.hpp).
using minisim::cmd::AttentionTo;
using minisim::cmd::Bye;
using minisim::cmd::Catch;
using minisim::cmd::ChangeView;
using minisim::cmd::Dash;
using minisim::cmd::Done;
using minisim::cmd::Ear;  ///< player and coach form alike: (ear on|off ...)
using minisim::cmd::Kick;
using minisim::cmd::Move;
using minisim::cmd::PointTo;
using minisim::cmd::Say;
using minisim::cmd::Score;
using minisim::cmd::SenseBodyRequest;
using minisim::cmd::SynchSee;
using minisim::cmd::Tackle;
using minisim::cmd::Turn;
using minisim::cmd::TurnNeck;
// Trainer commands applied by the core.
using minisim::trainer_cmd::ChangeMode;
using minisim::trainer_cmd::Eye;
using minisim::trainer_cmd::Look;
using minisim::trainer_cmd::MoveBall;
using minisim::trainer_cmd::MovePlayer;
using minisim::trainer_cmd::Recover;
using minisim::trainer_cmd::Start;

/// (change_focus DIST DIR), v19: counted only.
struct ChangeFocus {
  double dist_m = 0.0;
  double dir_deg = 0.0;
};
/// (compression N): accepted, never applied (replies stay plain text).
struct Compression {
  int level = 0;
};
/// (clang (ver MIN MAX)).
struct Clang {
  int min_ver = 0;
  int max_ver = 0;
};
/// (check_ball): trainer asks where the ball is.
struct CheckBall {};
/// (team_names): trainer or coach asks for the team names.
struct TeamNames {};
/// (change_player_type TEAM UNUM TYPE) from the trainer, (change_player_type UNUM TYPE) from a coach.
struct ChangePlayerType {
  std::string team;
  int unum = 0;
  int type = 0;
};
/// A trainer's or coach's (say "MSG") / (say (freeform "MSG")).
struct CoachSay {
  std::string message;
};

/// Any command a client can send.
using ClientCommand =
    std::variant<Dash, Turn, TurnNeck, Kick, Catch, Move, Tackle, Say, PointTo, AttentionTo, ChangeView, ChangeFocus,
                 SenseBodyRequest, Score, Compression, Clang, Ear, Eye, SynchSee, Done, Bye, ChangeMode, MoveBall,
                 MovePlayer, CheckBall, Start, Recover, Look, TeamNames, ChangePlayerType, CoachSay>;

}  // namespace minisim::server::cmd
