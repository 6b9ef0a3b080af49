// Typed records of every message a player, trainer or online coach receives from rcssserver 15-19.
// Sample: (sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) ...)
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/landmarks.hpp"
#include "rcss_client/protocol/params.hpp"

namespace rcss::protocol {

enum class Side : std::uint8_t { kNeutral, kLeft, kRight };

/// (init l 1 before_kick_off) or (reconnect l 1 play_on).
struct InitReply {
  Side side = Side::kNeutral;
  int unum = 0;
  std::string play_mode;  ///< as the server wrote it
  bool reconnect = false;
};

/// The trainer's or online coach's (init ok) / (init l ok).
struct CoachInitOk {
  Side side = Side::kNeutral;  ///< kNeutral for the trainer
};

/// (server_param ...): the parameters, starting from rcssserver 15 defaults; unknown keys land in `unknown`.
struct ServerParamMsg {
  ServerParams params;
  int key_count = 0;  ///< number of (name value) pairs in the message
};

/// (player_param ...).
struct PlayerParamMsg {
  PlayerParams params;
  int key_count = 0;
};

/// One heterogeneous player type, (player_type (id N) ...).
struct PlayerType {
  int id = 0;
  double player_speed_max = 1.05;  ///< m/cycle
  double stamina_inc_max = 45.0;
  double player_decay = 0.4;
  double inertia_moment = 5.0;
  double dash_power_rate = 0.006;
  double player_size = 0.3;      ///< m
  double kickable_margin = 0.7;  ///< m
  double kick_rand = 0.1;
  double extra_stamina = 50.0;
  double effort_max = 1.0;
  double effort_min = 0.6;
  double kick_power_rate = 0.027;
  double foul_detect_probability = 0.5;
  double catchable_area_l_stretch = 1.0;
  std::map<std::string, std::string, std::less<>> unknown;
};

struct PlayerTypeMsg {
  PlayerType type;
};

enum class ViewQuality : std::uint8_t { kHigh, kLow };
enum class ViewWidth : std::uint8_t { kNarrow, kNormal, kWide };

/// (sense_body T ...): every field of v12-v19; fields a version lacks stay nullopt.
struct SenseBody {
  int time = 0;
  ViewQuality view_quality = ViewQuality::kHigh;
  ViewWidth view_width = ViewWidth::kNormal;
  double stamina = 0.0;
  double effort = 0.0;
  std::optional<double> stamina_capacity;  ///< v13+
  double speed_amount = 0.0;               ///< m/cycle
  double speed_dir_deg = 0.0;              ///< relative to the head (neck) direction
  double head_angle_deg = 0.0;             ///< neck angle relative to the body
  int kick_count = 0, dash_count = 0, turn_count = 0, say_count = 0, turn_neck_count = 0;
  int catch_count = 0, move_count = 0, change_view_count = 0;
  std::optional<int> change_focus_count;  ///< v19
  struct Arm {
    int movable = 0, expires = 0;
    double target_dist = 0.0, target_dir_deg = 0.0;
    int count = 0;
    bool operator==(const Arm&) const = default;
  } arm;
  struct Focus {
    Side side = Side::kNeutral;  ///< kNeutral: (target none)
    int unum = 0;
    int count = 0;
    bool operator==(const Focus&) const = default;
  } focus;
  struct Tackle {
    int expires = 0, count = 0;
    bool operator==(const Tackle&) const = default;
  } tackle;
  /// (collision none) or any of ball, player, post.
  bool collided_ball = false, collided_player = false, collided_post = false;
  struct Foul {
    int charged = 0;
    std::string card = "none";  ///< none, yellow or red
    bool operator==(const Foul&) const = default;
  };
  std::optional<Foul> foul;  ///< v14+
  struct FocusPoint {
    double dist = 0.0, dir_deg = 0.0;
    bool operator==(const FocusPoint&) const = default;
  };
  std::optional<FocusPoint> focus_point;  ///< v19
  bool operator==(const SenseBody&) const = default;
};

/// A flag or goal in a see: (f t r 10) 13.2 -9 0 0. `behind` marks the nameless (F) / (G) forms.
struct SeenLandmark {
  std::optional<LandmarkId> id;  ///< nullopt for (F) and (G)
  bool is_goal = false;
  bool dir_only = false;  ///< low view quality: only the direction was sent, dist is 0
  double dist = 0.0;      ///< m
  double dir_deg = 0.0;   ///< relative to the head direction
  std::optional<double> dist_chg, dir_chg_deg;
  bool operator==(const SeenLandmark&) const = default;
};

/// (l l|r|t|b) dist dir.
struct SeenLine {
  enum class Which : std::uint8_t { kLeft, kRight, kTop, kBottom } which = Which::kLeft;
  bool dir_only = false;  ///< low view quality: only the direction was sent, dist is 0
  double dist = 0.0;
  double dir_deg = 0.0;
  bool operator==(const SeenLine&) const = default;
};

/// (b) or (B).
struct SeenBall {
  bool behind = false;    ///< (B): close behind, no direction detail
  bool dir_only = false;  ///< low view quality: only the direction was sent, dist is 0
  double dist = 0.0;
  double dir_deg = 0.0;
  std::optional<double> dist_chg;     ///< m/cycle radial
  std::optional<double> dir_chg_deg;  ///< deg/cycle
  bool operator==(const SeenBall&) const = default;
};

/// (p "TEAM" UNUM goalie) dist dir [distchg dirchg [body head]] [pointdir] [t|k], or (p) / (P).
struct SeenPlayer {
  bool behind = false;  ///< (P)
  std::string team;     ///< empty when the team is not given
  int unum = 0;         ///< 0 when not given
  bool goalie = false;
  bool dir_only = false;  ///< low view quality: only the direction was sent, dist is 0
  double dist = 0.0;
  double dir_deg = 0.0;
  std::optional<double> dist_chg, dir_chg_deg;
  std::optional<double> body_dir_deg, head_dir_deg;  ///< relative to the observer's head direction
  std::optional<double> point_dir_deg;
  bool tackling = false, kicking = false;
  bool operator==(const SeenPlayer&) const = default;
};

/// (see T ...).
struct See {
  int time = 0;
  std::vector<SeenLandmark> landmarks;
  std::vector<SeenLine> lines;
  std::optional<SeenBall> ball;
  std::vector<SeenPlayer> players;
  bool operator==(const See&) const = default;
};

/// Who a (hear ...) is from.
enum class HearSender : std::uint8_t {
  kReferee,
  kSelf,
  kTeammate,
  kOpponent,
  kOnlineCoachLeft,
  kOnlineCoachRight,
  kCoach,
  kPlayer
};

/// (hear T referee play_on), (hear T 30 our 2 "msg"), (hear T self "msg"), the trainer's (hear referee T ...).
struct Hear {
  int time = 0;
  HearSender sender = HearSender::kReferee;
  std::optional<double> dir_deg;  ///< direction of a player speaker
  int unum = 0;                   ///< speaker's number, 0 when not given
  std::string team;               ///< speaker's team in a trainer's or coach's (hear T (p "TEAM" N) "msg")
  std::string message;            ///< referee text ("training Keepaway 1", "play_on") or the said text without quotes
};

/// (think): synchronous mode asks for (done).
struct Think {};

/// (ok WHAT ...), e.g. (ok synch_see), (ok eye on), (ok start).
struct Ok {
  std::string what;
  std::string rest;  ///< the remaining text, verbatim
};

/// (error WHAT), e.g. (error illegal_command_form).
struct Error {
  std::string what;
};

/// (warning WHAT), e.g. (warning message_not_null_terminated).
struct Warning {
  std::string what;
};

/// (see_global T ((b) x y vx vy) ((p "TEAM" N) x y vx vy body neck) ...): exact positions for the trainer.
struct SeeGlobal {
  int time = 0;
  struct Ball {
    Vec2 pos, vel;
  };
  std::optional<Ball> ball;
  struct Player {
    std::string team;
    int unum = 0;
    bool goalie = false;
    Vec2 pos, vel;
    double body_deg = 0.0, neck_deg = 0.0;  ///< neck relative to body
    std::optional<double> point_dir_deg;
    bool tackling = false, kicking = false;
  };
  std::vector<Player> players;
};

/// (change_player_type UNUM TYPE) or (change_player_type UNUM) for opponents.
struct ChangePlayerType {
  int unum = 0;
  std::optional<int> type;
};

/// (score T OUR THEIR): the reply to a player's (score) command.
struct Score {
  int time = 0;
  int ours = 0, theirs = 0;
};

/// Any message from the server.
using Message = std::variant<InitReply, CoachInitOk, ServerParamMsg, PlayerParamMsg, PlayerTypeMsg, SenseBody, See,
                             Hear, Think, Ok, Error, Warning, SeeGlobal, ChangePlayerType, Score>;

}  // namespace rcss::protocol
