// The player commands both ends of the protocol share, as typed values: the agents' skills send them and minisim's
// parser produces them (each side adds the few only it has). Wire forms: (dash 80 45), (kick 100 -30), (turn 30).
#pragma once

#include <string>

#include "rcss_client/protocol/geometry.hpp"

namespace rcss::protocol::cmd {

/// (move X Y): place the player before kick-off, in the player's own side frame (m; the server mirrors the right).
struct Move {
  Vec2 pos;
};
/// (dash POWER [DIR]): power in [min_dash_power, max_dash_power], direction relative to the body (deg).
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
/// (tackle POWER_OR_DIR [on|off]): foul is the v14+ second argument.
struct Tackle {
  double power_or_dir = 0.0;
  bool foul = false;
};
/// (catch DIR): deg relative to the body.
struct Catch {
  double dir_deg = 0.0;
};
/// (say "MSG"): the message text without quotes.
struct Say {
  std::string message;
};
/// (pointto DIST DIR) or (pointto off).
struct PointTo {
  bool off = false;
  double dist = 0.0;     ///< m
  double dir_deg = 0.0;  ///< relative to the body
};
/// (attentionto our|opp UNUM) or (attentionto off).
struct AttentionTo {
  bool off = false;
  bool our = true;  ///< true: own team, false: opponents
  int unum = 0;
};
/// (done): synchronous mode, the player has finished its cycle.
struct Done {};
/// (bye): the player leaves.
struct Bye {};

}  // namespace rcss::protocol::cmd
