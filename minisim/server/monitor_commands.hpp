// The monitor protocol's client side as rcssserver 15.0.1 reads it (Stadium::parseMonitorInit, Monitor::parseCommand):
// (dispinit [version N]) and the commands a connected monitor may send.
#pragma once

#include <optional>
#include <string_view>
#include <variant>

namespace minisim::server::mon {

/// (dispinit) is version 1; (dispinit version N) is N (rcssserver reads a double and truncates it).
std::optional<int> parse_dispinit(std::string_view datagram);

struct Bye {};
struct Start {};     ///< (dispstart): kick off
struct MovePlayer {  ///< (dispplayer SIDE UNUM X Y ANGLE): SIDE 1 left, -1 right; X, Y in 1/16 m
  int side = 0, unum = 0;
  double x_m = 0.0, y_m = 0.0, body_deg = 0.0;
};
struct Discard {  ///< (dispdiscard SIDE UNUM)
  int side = 0, unum = 0;
};
struct Foul {  ///< (dispfoul X Y SIDE): a drop ball (SIDE 0) or a free kick
  double x_m = 0.0, y_m = 0.0;
  int side = 0;
};
struct Card {  ///< (dispcard SIDE UNUM yellow|red)
  int side = 0, unum = 0;
  bool red = false;
};
struct Compression {  ///< (compression LEVEL)
  int level = 0;
};
struct TrainerStart {};  ///< (start), accepted in coach mode
struct Invalid {};       ///< anything else: answered (error illegal_command_form)

using Command = std::variant<Bye, Start, MovePlayer, Discard, Foul, Card, Compression, TrainerStart, Invalid>;

/// One monitor datagram (a trailing NUL or newline is ignored).
Command parse_command(std::string_view datagram);

/// (msg TIME BOARD "TEXT"): how a monitor gets the server's replies; board 1 is the message board.
std::string msg_text(int time, int board, std::string_view text);

}  // namespace minisim::server::mon
