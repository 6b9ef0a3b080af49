// Sensor records (body, visual, aural, global) already quantised as rcssserver 15 computes them; the server's encoder
// turns them into (sense_body ...), (see ...), (hear ...) and (see_global ...) text per protocol version.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "minisim/core/play_mode.hpp"
#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/landmarks.hpp"
#include "rcss_client/protocol/messages.hpp"

namespace minisim {

using rcss::protocol::LandmarkId;
using rcss::protocol::Side;
using rcss::protocol::Vec2;
using rcss::protocol::ViewQuality;
using rcss::protocol::ViewWidth;

/// (sense_body T ...): every field of v12-v19 with its counter; the encoder drops what a version lacks.
struct BodySensation {
  int time = 0;  ///< cycle
  ViewQuality view_quality = ViewQuality::kHigh;
  ViewWidth view_width = ViewWidth::kNormal;
  double stamina = 0.0;
  double effort = 0.0;
  double capacity = 0.0;        ///< stamina capacity (v13+)
  double speed_amount = 0.0;    ///< m/cycle, quantised to 0.01
  double speed_dir_deg = 0.0;   ///< relative to the head direction, rounded to 1 deg
  double head_angle_deg = 0.0;  ///< neck relative to body, rounded to 1 deg
  int kick_count = 0, dash_count = 0, turn_count = 0, say_count = 0, turn_neck_count = 0;
  int catch_count = 0, move_count = 0, change_view_count = 0, change_focus_count = 0;
  struct Arm {
    int movable = 0, expires = 0;  ///< cycles
    double target_dist = 0.0;      ///< m
    double target_dir_deg = 0.0;
    int count = 0;
  } arm;
  struct Focus {
    Side side = Side::kNeutral;  ///< kNeutral: (target none)
    int unum = 0;
    int count = 0;
  } focus;
  struct Tackle {
    int expires = 0, count = 0;  ///< cycles
  } tackle;
  bool collided_ball = false, collided_player = false, collided_post = false;
  int foul_charged = 0;            ///< cycles (v14+)
  std::string_view card = "none";  ///< none, yellow, red
};

/// A flag or goal as seen: `behind` is the nameless (F)/(G) form of objects behind within visible_distance.
struct VisualLandmark {
  LandmarkId id = 0;
  bool behind = false;
  double dist = 0.0;                  ///< m, quantised (quantize_step_l)
  double dir_deg = 0.0;               ///< relative to the head, rounded to 1 deg
  std::optional<double> dist_chg;     ///< m/cycle, close landmarks only
  std::optional<double> dir_chg_deg;  ///< deg/cycle
};

/// A boundary line: index into rcss::protocol::field_lines() (l, r, t, b).
struct VisualLine {
  std::uint8_t which = 0;
  double dist = 0.0;  ///< m, quantised (quantize_step_l)
  double dir_deg = 0.0;
};

/// The ball, (b) or (B).
struct VisualBall {
  bool behind = false;  ///< (B)
  double dist = 0.0;    ///< m, quantised (quantize_step)
  double dir_deg = 0.0;
  std::optional<double> dist_chg;     ///< m/cycle
  std::optional<double> dir_chg_deg;  ///< deg/cycle
};

/// A player: what the observer can make out at that distance. (p "T" 3 goalie), (p "T"), (p), or (P) when behind.
struct VisualPlayer {
  bool behind = false;         ///< (P)
  std::string_view team;       ///< empty when not visible; points into the Simulation's team names
  Side side = Side::kNeutral;  ///< the true side (for tests and the encoder's our/opp forms)
  int unum = 0;                ///< 0 when not visible
  bool goalie = false;
  double dist = 0.0;  ///< m, quantised (quantize_step)
  double dir_deg = 0.0;
  std::optional<double> dist_chg, dir_chg_deg;
  std::optional<double> body_dir_deg, head_dir_deg;  ///< relative to the observer's head direction
  std::optional<double> point_dir_deg;
  bool tackling = false, kicking = false;
};

/// (see T ...).
struct VisualSensation {
  int time = 0;
  bool high_quality = true;  ///< false: low quality, directions only (dist fields are 0)
  std::vector<VisualLandmark> landmarks;
  std::vector<VisualLine> lines;
  std::optional<VisualBall> ball;
  std::vector<VisualPlayer> players;
  void clear() {
    landmarks.clear();
    lines.clear();
    ball.reset();
    players.clear();
  }
};

/// (hear T referee MSG) or a say: (hear T DIR our UNUM "msg"), (hear T self "msg"), (hear T DIR opp "msg").
struct AuralSensation {
  enum class Sender : std::uint8_t { kReferee, kSelf, kTeammate, kOpponent, kTrainer } sender = Sender::kReferee;
  int time = 0;
  double dir_deg = 0.0;  ///< direction of the speaker relative to the head, rounded to 1 deg
  int unum = 0;          ///< speaker's number
  std::string message;   ///< referee text ("training Keepaway 1", "play_on") or the said text
};

/// (see_global T ...): exact positions and velocities for the trainer, in the field frame.
struct GlobalSensation {
  int time = 0;
  Vec2 ball_pos, ball_vel;  ///< m, m/cycle
  struct Player {
    Side side = Side::kLeft;
    std::string_view team;
    int unum = 0;
    bool goalie = false;
    Vec2 pos, vel;
    double body_deg = 0.0;
    double neck_deg = 0.0;  ///< relative to the body
    std::optional<double> point_dir_deg;
    bool tackling = false, kicking = false;
  };
  std::vector<Player> players;
};

}  // namespace minisim
