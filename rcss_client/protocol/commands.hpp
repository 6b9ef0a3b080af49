// CommandWriter: player, trainer and online-coach commands appended as text, several per datagram.
// Sample: (turn 38)(turn_neck -12)(say "0GL") then (done), each number in %.6g style without locale.
#pragma once

#include <string>
#include <string_view>

namespace rcss::protocol {

/// Which players an (attentionto ...) or (ear ...) names.
enum class TeamRef { kOur, kOpp };
/// Which players an (ear ...) command concerns for a player (v8+): all, or one team.
enum class EarTeam { kAll, kOur, kOpp };
/// Hearing partial or complete messages in (ear ...); kBoth leaves it out.
enum class EarMode { kBoth, kPartial, kComplete };
/// (change_view WIDTH [QUALITY]) widths and qualities.
enum class ViewWidthCmd { kNarrow, kNormal, kWide };
enum class ViewQualityCmd { kNone, kHigh, kLow };

/// Appends commands to a text buffer. Numbers are written like printf("%.6g") (no locale, no trailing zeros);
/// non-finite numbers are written as 0 so the server never sees nan. Commands are concatenated without
/// separators, as rcssserver clients send them: "(dash 100)(turn_neck 3)".
class CommandWriter {
 public:
  /// The commands written since the last clear().
  const std::string& str() const { return buf_; }
  std::string_view view() const { return buf_; }
  bool empty() const { return buf_.empty(); }
  /// Forgets the written commands, keeping the buffer's capacity.
  void clear() { buf_.clear(); }
  /// Moves the text out and leaves the writer empty.
  std::string take();

  // Player commands.
  /// (init TEAM (version V)) or (init TEAM (version V) (goalie)).
  CommandWriter& init(std::string_view team, double version, bool goalie = false);
  /// (reconnect TEAM UNUM).
  CommandWriter& reconnect(std::string_view team, int unum);
  /// (bye).
  CommandWriter& bye();
  /// (move X Y): X, Y in metres in the player's own-side frame (before kick-off).
  CommandWriter& move(double x, double y);
  /// (dash POWER).
  CommandWriter& dash(double power);
  /// (dash POWER DIR): dir_deg relative to the body.
  CommandWriter& dash(double power, double dir_deg);
  /// (turn MOMENT): moment in degrees.
  CommandWriter& turn(double moment_deg);
  /// (turn_neck ANGLE): angle in degrees, relative to the current neck angle.
  CommandWriter& turn_neck(double angle_deg);
  /// (kick POWER DIR): dir_deg relative to the body.
  CommandWriter& kick(double power, double dir_deg);
  /// (tackle POWER_OR_DIR) (v12+: a direction in degrees).
  CommandWriter& tackle(double power_or_dir);
  /// (tackle DIR on) with the intention to foul (v14+), else (tackle DIR), as librcsc writes it.
  CommandWriter& tackle(double dir_deg, bool foul);
  /// (catch DIR): dir_deg relative to the body.
  CommandWriter& catch_ball(double dir_deg);
  /// (change_view WIDTH) or (change_view WIDTH QUALITY).
  CommandWriter& change_view(ViewWidthCmd width, ViewQualityCmd quality = ViewQualityCmd::kNone);
  /// (say "MESSAGE"): the message must not contain '"' (the server would cut it); such characters are dropped.
  CommandWriter& say(std::string_view message);
  /// (pointto DIST DIR): dist in metres, dir_deg relative to the body.
  CommandWriter& pointto(double dist, double dir_deg);
  /// (pointto off).
  CommandWriter& pointto_off();
  /// (attentionto our|opp UNUM).
  CommandWriter& attentionto(TeamRef team, int unum);
  /// (attentionto off).
  CommandWriter& attentionto_off();
  /// (ear (on|off [our|opp] [partial|complete])).
  CommandWriter& ear(bool on, EarTeam team = EarTeam::kAll, EarMode mode = EarMode::kBoth);
  /// (synch_see).
  CommandWriter& synch_see();
  /// (done): ends the cycle's commands in synchronous mode.
  CommandWriter& done();
  /// (score).
  CommandWriter& score();
  /// (sense_body).
  CommandWriter& sense_body();

  // Trainer (offline coach) commands.
  /// (init (version V)).
  CommandWriter& trainer_init(double version);
  /// (eye on|off).
  CommandWriter& eye(bool on);
  /// (ear on|off) (the trainer's form).
  CommandWriter& trainer_ear(bool on);
  /// (start): kick off (in keepaway mode, starts play_on).
  CommandWriter& start();
  /// (move (ball) X Y): metres in the field frame.
  CommandWriter& move_ball(double x, double y);
  /// (move (ball) X Y 0 VX VY): the 0 fills the unused direction slot; velocity in m/cycle.
  CommandWriter& move_ball(double x, double y, double vx, double vy);
  /// (move (player TEAM UNUM) X Y).
  CommandWriter& move_player(std::string_view team, int unum, double x, double y);
  /// (move (player TEAM UNUM) X Y DIR): dir_deg is the body direction in the field frame.
  CommandWriter& move_player(std::string_view team, int unum, double x, double y, double dir_deg);
  /// (move (player TEAM UNUM) X Y DIR VX VY).
  CommandWriter& move_player(std::string_view team, int unum, double x, double y, double dir_deg, double vx, double vy);
  /// (change_mode PLAY_MODE), e.g. play_on.
  CommandWriter& change_mode(std::string_view play_mode);
  /// (look): ask for one see_global now.
  CommandWriter& look();
  /// (recover): restore every player's stamina, effort and recovery.
  CommandWriter& recover();
  /// (change_player_type TEAM UNUM TYPE) (trainer).
  CommandWriter& change_player_type(std::string_view team, int unum, int type);
  /// (change_player_type UNUM TYPE) (online coach).
  CommandWriter& change_player_type(int unum, int type);

  /// Appends a number as the writer formats it (%.6g, "0" for non-finite values).
  static void append_number(std::string& out, double value);

 private:
  CommandWriter& open(std::string_view head);
  CommandWriter& num(double value);
  CommandWriter& integer(int value);
  CommandWriter& word(std::string_view text);
  CommandWriter& close();

  std::string buf_;
};

}  // namespace rcss::protocol
