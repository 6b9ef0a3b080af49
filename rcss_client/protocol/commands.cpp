// CommandWriter: the text of every player and trainer command, in the forms rcssserver's parsers accept.
#include "rcss_client/protocol/commands.hpp"

#include <charconv>
#include <cmath>

#include "rcss_client/protocol/format_g.hpp"

namespace rcss::protocol {

void CommandWriter::append_number(std::string& out, double value) {
  if (!std::isfinite(value)) value = 0.0;
  // -0 prints as 0; so does a residue below %.6g's last digit of a unit (a turn of 1e-9 deg is a turn of 0).
  if (std::fabs(value) < 5e-7) value = 0.0;
  append_g6(out, value);
}

std::string CommandWriter::take() {
  std::string out = std::move(buf_);
  buf_.clear();
  return out;
}

CommandWriter& CommandWriter::open(std::string_view head) {
  buf_ += '(';
  buf_ += head;
  return *this;
}
CommandWriter& CommandWriter::num(double value) {
  buf_ += ' ';
  append_number(buf_, value);
  return *this;
}
CommandWriter& CommandWriter::integer(int value) {
  char buf[16];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  buf_ += ' ';
  buf_.append(buf, res.ptr);
  return *this;
}
CommandWriter& CommandWriter::word(std::string_view text) {
  buf_ += ' ';
  buf_ += text;
  return *this;
}
CommandWriter& CommandWriter::close() {
  buf_ += ')';
  return *this;
}

CommandWriter& CommandWriter::init(std::string_view team, double version, bool goalie) {
  open("init").word(team);
  buf_ += " (version";
  num(version).close();
  if (goalie) buf_ += " (goalie)";
  return close();
}
CommandWriter& CommandWriter::reconnect(std::string_view team, int unum) {
  return open("reconnect").word(team).integer(unum).close();
}
CommandWriter& CommandWriter::bye() { return open("bye").close(); }
CommandWriter& CommandWriter::move(double x, double y) { return open("move").num(x).num(y).close(); }
CommandWriter& CommandWriter::dash(double power) { return open("dash").num(power).close(); }
CommandWriter& CommandWriter::dash(double power, double dir_deg) {
  return open("dash").num(power).num(dir_deg).close();
}
CommandWriter& CommandWriter::turn(double moment_deg) { return open("turn").num(moment_deg).close(); }
CommandWriter& CommandWriter::turn_neck(double angle_deg) { return open("turn_neck").num(angle_deg).close(); }
CommandWriter& CommandWriter::kick(double power, double dir_deg) {
  return open("kick").num(power).num(dir_deg).close();
}
CommandWriter& CommandWriter::tackle(double power_or_dir) { return open("tackle").num(power_or_dir).close(); }
CommandWriter& CommandWriter::tackle(double dir_deg, bool foul) {
  open("tackle").num(dir_deg);
  if (foul) word("on");
  return close();
}
CommandWriter& CommandWriter::catch_ball(double dir_deg) { return open("catch").num(dir_deg).close(); }

CommandWriter& CommandWriter::change_view(ViewWidthCmd width, ViewQualityCmd quality) {
  open("change_view");
  switch (width) {
    case ViewWidthCmd::kNarrow: word("narrow"); break;
    case ViewWidthCmd::kNormal: word("normal"); break;
    case ViewWidthCmd::kWide: word("wide"); break;
  }
  if (quality == ViewQualityCmd::kHigh)
    word("high");
  else if (quality == ViewQualityCmd::kLow)
    word("low");
  return close();
}

CommandWriter& CommandWriter::say(std::string_view message) {
  open("say");
  buf_ += " \"";
  for (char c : message)
    if (c != '"' && c != '\0') buf_ += c;
  buf_ += '"';
  return close();
}

CommandWriter& CommandWriter::pointto(double dist, double dir_deg) {
  return open("pointto").num(dist).num(dir_deg).close();
}
CommandWriter& CommandWriter::pointto_off() { return open("pointto").word("off").close(); }
CommandWriter& CommandWriter::attentionto(TeamRef team, int unum) {
  return open("attentionto").word(team == TeamRef::kOur ? "our" : "opp").integer(unum).close();
}
CommandWriter& CommandWriter::attentionto_off() { return open("attentionto").word("off").close(); }

CommandWriter& CommandWriter::ear(bool on, EarTeam team, EarMode mode) {
  open("ear");
  buf_ += " (";
  buf_ += on ? "on" : "off";
  if (team == EarTeam::kOur)
    word("our");
  else if (team == EarTeam::kOpp)
    word("opp");
  if (mode == EarMode::kPartial)
    word("partial");
  else if (mode == EarMode::kComplete)
    word("complete");
  return close().close();
}

CommandWriter& CommandWriter::synch_see() { return open("synch_see").close(); }
CommandWriter& CommandWriter::done() { return open("done").close(); }
CommandWriter& CommandWriter::score() { return open("score").close(); }
CommandWriter& CommandWriter::sense_body() { return open("sense_body").close(); }

CommandWriter& CommandWriter::trainer_init(double version) {
  open("init");
  buf_ += " (version";
  return num(version).close().close();
}
CommandWriter& CommandWriter::eye(bool on) { return open("eye").word(on ? "on" : "off").close(); }
CommandWriter& CommandWriter::trainer_ear(bool on) { return open("ear").word(on ? "on" : "off").close(); }
CommandWriter& CommandWriter::start() { return open("start").close(); }
CommandWriter& CommandWriter::move_ball(double x, double y) {
  return open("move").word("(ball)").num(x).num(y).close();
}
CommandWriter& CommandWriter::move_ball(double x, double y, double vx, double vy) {
  return open("move").word("(ball)").num(x).num(y).num(0.0).num(vx).num(vy).close();
}

CommandWriter& CommandWriter::move_player(std::string_view team, int unum, double x, double y) {
  open("move");
  buf_ += " (player";
  return word(team).integer(unum).close().num(x).num(y).close();
}
CommandWriter& CommandWriter::move_player(std::string_view team, int unum, double x, double y, double dir_deg) {
  open("move");
  buf_ += " (player";
  return word(team).integer(unum).close().num(x).num(y).num(dir_deg).close();
}
CommandWriter& CommandWriter::move_player(std::string_view team, int unum, double x, double y, double dir_deg,
                                          double vx, double vy) {
  open("move");
  buf_ += " (player";
  return word(team).integer(unum).close().num(x).num(y).num(dir_deg).num(vx).num(vy).close();
}

CommandWriter& CommandWriter::change_mode(std::string_view play_mode) {
  return open("change_mode").word(play_mode).close();
}
CommandWriter& CommandWriter::look() { return open("look").close(); }
CommandWriter& CommandWriter::recover() { return open("recover").close(); }
CommandWriter& CommandWriter::change_player_type(std::string_view team, int unum, int type) {
  return open("change_player_type").word(team).integer(unum).integer(type).close();
}
CommandWriter& CommandWriter::change_player_type(int unum, int type) {
  return open("change_player_type").integer(unum).integer(type).close();
}

}  // namespace rcss::protocol
