// Reader of rcssserver's text game log (.rcg, version 5, as 15.0.1 writes it) into typed per-cycle records.
// Sample: (show 100 ((b) -3.2603 -6.501 1.8082 -0.1347) ((l 1) 0 0x1 6.7748 7.6509 -0 -0 -133.393 1.86 (v h 360)
//         (s 8000 1 1 130500) (c 7 55 24 0 0 128 0 127 0 0 0)) ...)
#pragma once

#include <cstddef>
#include <cstdint>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "rcss_client/protocol/geometry.hpp"
#include "rcss_client/protocol/messages.hpp"
#include "rcss_client/protocol/params.hpp"

namespace rcss::protocol {

/// One player of a show: ((l 1) TYPE STATE x y vx vy body neck [arm_x arm_y] (v h 90) (s ...) [(f l 2)] (c ...)).
struct GameLogPlayer {
  Side side = Side::kNeutral;
  int unum = 0;                    ///< 1..11
  int type = 0;                    ///< heterogeneous player type id
  std::uint32_t state = 0;         ///< rcssserver's state bits (0: disabled, 0x1 stand, 0x2 kick, 0x8 goalie, ...)
  Vec2 pos;                        ///< m, field frame (the left side's)
  Vec2 vel;                        ///< m/cycle
  double body_deg = 0.0;           ///< body direction, field frame
  double neck_deg = 0.0;           ///< neck relative to the body
  std::optional<Vec2> arm_target;  ///< m, while pointing
  bool view_high = true;           ///< (v h|l WIDTH)
  double view_width_deg = 90.0;
  double stamina = 0.0, effort = 0.0, recovery = 0.0;
  std::optional<double> stamina_capacity;     ///< v4+ logs
  std::optional<std::pair<Side, int>> focus;  ///< (f SIDE UNUM)
  std::vector<int> counts;  ///< (c kick dash turn catch move turn_neck change_view say tackle pointto attentionto)
  /// False for a slot nobody plays (state 0).
  bool enabled() const { return state != 0; }
};

/// One (show T ...) line: the state after the step that brought the clock to T (what a sense_body of T describes).
struct GameLogShow {
  int time = 0;
  std::optional<int> play_mode_id;  ///< (pm N)
  Vec2 ball_pos;                    ///< m
  Vec2 ball_vel;                    ///< m/cycle
  std::vector<GameLogPlayer> players;
  std::size_t line = 0;  ///< 1-based line in the file
  /// The player of `side` and `unum`, or nullptr.
  const GameLogPlayer* player(Side side, int unum) const;
};

/// (playmode T NAME).
struct GameLogPlayMode {
  int time = 0;
  std::string mode;
};

/// (team T LEFT RIGHT SCORE_L SCORE_R [pen...]); "null" for a side nobody joined is kept as "null".
struct GameLogTeam {
  int time = 0;
  std::string left, right;
  int score_left = 0, score_right = 0;
};

/// (msg T BOARD "TEXT").
struct GameLogMsg {
  int time = 0;
  int board = 0;
  std::string text;
};

/// A whole game log.
struct GameLog {
  int version = 0;  ///< from the ULG header
  std::optional<ServerParams> server_params;
  std::optional<PlayerParams> player_params;
  std::vector<PlayerType> player_types;
  std::vector<GameLogShow> shows;  ///< in file order
  std::vector<GameLogPlayMode> play_modes;
  std::vector<GameLogTeam> teams;
  std::vector<GameLogMsg> msgs;
  int ignored_lines = 0;  ///< well-formed lines of other kinds ((draw ...), ...)
  /// The last show of game time `time` (the clock stands while play is stopped), or nullptr.
  const GameLogShow* show_at(int time) const;

 private:
  friend class GameLogReader;
  std::unordered_map<int, std::size_t> by_time_;
};

/// Why a game log could not be read: the line (1-based; 0 when the file could not be opened), its start and what was
/// wrong.
struct GameLogError {
  std::size_t line = 0;
  std::string snippet;  ///< up to 40 printable bytes around the fault, non-printables escaped
  std::string detail;
  /// "line 12: expected 6 numbers after the state of (l 1) near '((l 1) 0 0x1 6.77'".
  std::string to_string() const;
};

/// Reads game logs line by line with the protocol's s-expression parser. Never throws on bad input.
class GameLogReader {
 public:
  /// Parses the whole text of a log into `out` (cleared first); returns the first error, or nullopt.
  std::optional<GameLogError> read(std::string_view text, GameLog& out);
  /// Reads a stream (a file) into `out`; returns the first error, or nullopt.
  std::optional<GameLogError> read(std::istream& in, GameLog& out);
  /// Opens and reads `path`; a file that cannot be opened is an error at line 0.
  std::optional<GameLogError> read_file(const std::string& path, GameLog& out);

 private:
  std::optional<GameLogError> read_line(std::string_view line, std::size_t number, GameLog& out);
  void start(GameLog& out);

  bool header_seen_ = false;
};

}  // namespace rcss::protocol
