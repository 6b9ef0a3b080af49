// Encoders of the core's sensor records into rcssserver 15.0.1's text, one function per message kind.
#include "minisim/server/encoders.hpp"

#include <charconv>
#include <cmath>

#include "minisim/server/text_cursor.hpp"
#include "rcss_client/protocol/landmarks.hpp"

namespace minisim::server {
namespace {

namespace rp = rcss::protocol;

void append_int(std::string& out, int v) {
  char buf[16];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_rounded(std::string& out, double deg) { append_number(out, std::rint(deg)); }

std::string_view width_name(ViewWidth w) {
  switch (w) {
    case ViewWidth::kNarrow: return "narrow";
    case ViewWidth::kWide: return "wide";
    case ViewWidth::kNormal: break;
  }
  return "normal";
}

char side_char(Side s) { return s == Side::kRight ? 'r' : 'l'; }

void append_quoted(std::string& out, std::string_view text) {
  out += '"';
  out += text;
  out += '"';
}

}  // namespace

void append_number(std::string& out, double value) { rp::append_g6(out, value); }

void encode_sense_body(const BodySensation& s, int version, std::string& out) {
  TextCursor w(out, 1024 + s.card.size());
  w.lit("(sense_body ");
  w.integer(s.time);
  w.lit(" (view_mode ");
  w.lit(s.view_quality == ViewQuality::kLow ? "low " : "high ");
  w.lit(width_name(s.view_width));
  w.lit(") (stamina ");
  w.nums(s.stamina, s.effort);
  if (version >= 13) {
    w.ch(' ');
    w.num(s.capacity);
  }
  w.lit(") (speed ");
  w.nums(s.speed_amount, std::rint(s.speed_dir_deg));
  w.lit(") (head_angle ");
  w.num(std::rint(s.head_angle_deg));
  w.ch(')');
  w.counter("kick", s.kick_count);
  w.counter("dash", s.dash_count);
  w.counter("turn", s.turn_count);
  w.counter("say", s.say_count);
  w.counter("turn_neck", s.turn_neck_count);
  w.counter("catch", s.catch_count);
  w.counter("move", s.move_count);
  w.counter("change_view", s.change_view_count);
  if (version >= 18) w.counter("change_focus", s.change_focus_count);
  w.lit(" (arm (movable ");
  w.integer(s.arm.movable);
  w.lit(") (expires ");
  w.integer(s.arm.expires);
  w.lit(") (target ");
  w.nums(s.arm.target_dist, std::rint(s.arm.target_dir_deg));
  w.lit(") (count ");
  w.integer(s.arm.count);
  w.lit(")) (focus (target ");
  if (s.focus.side == Side::kNeutral) {
    w.lit("none");
  } else {
    w.ch(side_char(s.focus.side));
    w.ch(' ');
    w.integer(s.focus.unum);
  }
  w.lit(") (count ");
  w.integer(s.focus.count);
  w.lit(")) (tackle (expires ");
  w.integer(s.tackle.expires);
  w.lit(") (count ");
  w.integer(s.tackle.count);
  w.lit(")) (collision");
  if (!s.collided_ball && !s.collided_player && !s.collided_post) w.lit(" none");
  if (s.collided_ball) w.lit(" (ball)");
  if (s.collided_player) w.lit(" (player)");
  if (s.collided_post) w.lit(" (post)");
  w.ch(')');
  if (version >= 14) {
    // rcssserver 15.0.1 writes two spaces after "foul"; 19.0.0 (our v18+ form) one.
    w.lit(version >= 18 ? " (foul (charged " : " (foul  (charged ");
    w.integer(s.foul_charged);
    w.lit(") (card ");
    w.lit(s.card);
    w.lit("))");
  }
  if (version >= 18) w.lit(" (focus_point 0 0)");
  w.ch(')');
  w.finish();
}

void encode_see(const VisualSensation& s, int version, std::string& out) {
  // Room for the longest form of every object (a number takes at most 13 chars), with slack at the end.
  std::size_t room = 96 + 96 * (s.landmarks.size() + s.lines.size() + 1);
  for (const auto& p : s.players) room += 192 + p.team.size();
  TextCursor w(out, room);
  w.lit("(see ");
  w.integer(s.time);
  for (const auto& l : s.landmarks) {
    const rp::Landmark& lm = rp::landmark(l.id);
    if (l.behind) {
      w.lit(lm.is_goal ? " ((G) " : " ((F) ");
    } else {
      w.lit(" ((");
      w.lit(lm.name);
      w.lit(") ");
    }
    w.nums(l.dist, std::rint(l.dir_deg));
    if (!l.behind && l.dist_chg && l.dir_chg_deg) {
      w.ch(' ');
      w.nums(*l.dist_chg, *l.dir_chg_deg);
    }
    w.ch(')');
  }
  if (s.ball) {
    const auto& b = *s.ball;
    w.lit(b.behind ? " ((B) " : " ((b) ");
    w.nums(b.dist, std::rint(b.dir_deg));
    if (!b.behind && b.dist_chg && b.dir_chg_deg) {
      w.ch(' ');
      w.nums(*b.dist_chg, *b.dir_chg_deg);
    }
    w.ch(')');
  }
  for (const auto& p : s.players) {
    if (p.behind) {
      w.lit(" ((P) ");
    } else if (p.team.empty()) {
      w.lit(" ((p) ");
    } else {
      w.lit(" ((p \"");
      w.lit(p.team);
      w.ch('"');
      if (p.unum > 0) {
        w.ch(' ');
        w.integer(p.unum);
        if (p.goalie) w.lit(" goalie");
      }
      w.lit(") ");
    }
    w.nums(p.dist, std::rint(p.dir_deg));
    if (!p.behind) {
      if (p.dist_chg && p.dir_chg_deg) {
        w.ch(' ');
        w.nums(*p.dist_chg, *p.dir_chg_deg);
        if (p.body_dir_deg && p.head_dir_deg) {
          w.ch(' ');
          w.nums(std::rint(*p.body_dir_deg), std::rint(*p.head_dir_deg));
        }
      }
      if (p.point_dir_deg) {
        w.ch(' ');
        w.num(std::rint(*p.point_dir_deg));
      }
      if (p.tackling)
        w.lit(" t");
      else if (p.kicking && version >= 13)
        w.lit(" k");
    }
    w.ch(')');
  }
  for (const auto& l : s.lines) {
    w.lit(" ((");
    w.lit(rp::field_lines()[l.which].name);
    w.lit(") ");
    w.nums(l.dist, std::rint(l.dir_deg));
    w.ch(')');
  }
  w.ch(')');
  w.finish();
}

void encode_player_hear(const AuralSensation& s, std::string& out) {
  out += "(hear ";
  append_int(out, s.time);
  switch (s.sender) {
    case AuralSensation::Sender::kReferee:
      out += " referee ";
      out += s.message;
      out += ')';
      return;
    case AuralSensation::Sender::kSelf: out += " self "; break;
    case AuralSensation::Sender::kTeammate:
      out += ' ';
      append_rounded(out, s.dir_deg);
      out += " our ";
      append_int(out, s.unum);
      out += ' ';
      break;
    case AuralSensation::Sender::kOpponent:
      out += ' ';
      append_rounded(out, s.dir_deg);
      out += " opp ";
      break;
    case AuralSensation::Sender::kTrainer: out += " coach "; break;
  }
  append_quoted(out, s.message);
  out += ')';
}

void encode_trainer_referee_hear(int time, std::string_view message, std::string& out) {
  out += "(hear referee ";
  append_int(out, time);
  out += ' ';
  out += message;
  out += ')';
}

void encode_coach_hear_say(int time, std::string_view team, int unum, std::string_view message, std::string& out) {
  out += "(hear ";
  append_int(out, time);
  out += " (p ";
  append_quoted(out, team);
  out += ' ';
  append_int(out, unum);
  out += ") ";
  append_quoted(out, message);
  out += ')';
}

void encode_see_global(const GlobalSensation& s, int version, std::string& out, std::string_view head) {
  out += '(';
  out += head;
  out += ' ';
  append_int(out, s.time);
  out += " ((g r) 52.5 0) ((g l) -52.5 0) ((b) ";
  append_number(out, s.ball_pos.x);
  out += ' ';
  append_number(out, s.ball_pos.y);
  out += ' ';
  append_number(out, s.ball_vel.x);
  out += ' ';
  append_number(out, s.ball_vel.y);
  out += ')';
  for (const auto& p : s.players) {
    out += " ((p ";
    append_quoted(out, p.team);
    out += ' ';
    append_int(out, p.unum);
    if (p.goalie) out += " goalie";
    out += ") ";
    append_number(out, p.pos.x);
    out += ' ';
    append_number(out, p.pos.y);
    out += ' ';
    append_number(out, p.vel.x);
    out += ' ';
    append_number(out, p.vel.y);
    out += ' ';
    append_rounded(out, p.body_deg);
    out += ' ';
    append_rounded(out, p.neck_deg);
    if (p.point_dir_deg) {
      out += ' ';
      append_rounded(out, *p.point_dir_deg);
    }
    if (p.tackling)
      out += " t";
    else if (p.kicking && version >= 13)
      out += " k";
    out += ')';
  }
  out += ')';
}

}  // namespace minisim::server
