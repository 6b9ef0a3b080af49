// Monitor datagrams: the dispinit handshake and the monitor commands.
#include "minisim/server/monitor_commands.hpp"

#include <cstdio>
#include <cstring>
#include <string>

namespace minisim::server::mon {

namespace {

// The datagram as a C string without its trailing NULs and newlines (rcssserver compares with strcmp / sscanf).
std::string c_text(std::string_view d) {
  while (!d.empty() && (d.back() == '\0' || d.back() == '\n')) d.remove_suffix(1);
  return std::string(d.substr(0, d.find('\0')));
}

constexpr double kShowInfoScale = 16.0;  // rcssserver's SHOWINFO_SCALE: dispplayer and dispfoul count 1/16 m

}  // namespace

std::optional<int> parse_dispinit(std::string_view datagram) {
  const std::string s = c_text(datagram);
  if (std::strncmp(s.c_str(), "(dispinit)", 10) == 0) return 1;
  double version = 0.0;
  if (std::sscanf(s.c_str(), " ( dispinit version %lf ) ", &version) == 1) return static_cast<int>(version);
  return std::nullopt;
}

Command parse_command(std::string_view datagram) {
  const std::string s = c_text(datagram);
  const char* m = s.c_str();
  if (s == "(dispbye)") return Bye{};
  if (s == "(dispstart)") return Start{};
  if (std::strncmp(m, "(dispplayer", 11) == 0) {
    int side = 0, unum = 0, x = 0, y = 0, a = 0;
    if (std::sscanf(m, " ( dispplayer %d %d %d %d %d ) ", &side, &unum, &x, &y, &a) != 5) return Invalid{};
    return MovePlayer{side, unum, x / kShowInfoScale, y / kShowInfoScale, static_cast<double>(a)};
  }
  if (std::strncmp(m, "(dispdiscard", 12) == 0) {
    int side = 0, unum = 0;
    if (std::sscanf(m, " ( dispdiscard %d %d ) ", &side, &unum) != 2) return Invalid{};
    return Discard{side, unum};
  }
  if (std::strncmp(m, "(compression", 12) == 0) {
    int level = 0;
    if (std::sscanf(m, " ( compression %d ) ", &level) != 1) return Invalid{};
    return Compression{level};
  }
  if (std::strncmp(m, "(dispfoul", 9) == 0) {
    int x = 0, y = 0, side = 0;
    if (std::sscanf(m, " ( dispfoul %d %d %d ) ", &x, &y, &side) != 3) return Invalid{};
    return Foul{x / kShowInfoScale, y / kShowInfoScale, side};
  }
  if (std::strncmp(m, "(dispcard", 9) == 0) {
    int side = 0, unum = 0;
    char card[8] = {};
    if (std::sscanf(m, " ( dispcard %d %d %7[^)] ) ", &side, &unum, card) != 3) return Invalid{};
    if (std::strcmp(card, "yellow") != 0 && std::strcmp(card, "red") != 0) return Invalid{};
    return Card{side, unum, std::strcmp(card, "red") == 0};
  }
  if (std::strncmp(m, "(start)", 7) == 0) return TrainerStart{};
  return Invalid{};
}

std::string msg_text(int time, int board, std::string_view text) {
  return "(msg " + std::to_string(time) + " " + std::to_string(board) + " \"" + std::string(text) + "\")";
}

}  // namespace minisim::server::mon
