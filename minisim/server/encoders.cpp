// Encoders of the core's sensor records into rcssserver 15.0.1's text, one function per message kind.
#include "minisim/server/encoders.hpp"

#include <charconv>
#include <cmath>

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

void counter(std::string& out, std::string_view name, int value) {
  out += " (";
  out += name;
  out += ' ';
  append_int(out, value);
  out += ')';
}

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

void append_number(std::string& out, double value) {
  // std::to_chars general with precision 6 prints exactly what %g prints, several times faster.
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 6);
  out.append(buf, r.ptr);
}

void encode_sense_body(const BodySensation& s, int version, std::string& out) {
  out += "(sense_body ";
  append_int(out, s.time);
  out += " (view_mode ";
  out += s.view_quality == ViewQuality::kLow ? "low " : "high ";
  out += width_name(s.view_width);
  out += ") (stamina ";
  append_number(out, s.stamina);
  out += ' ';
  append_number(out, s.effort);
  if (version >= 13) {
    out += ' ';
    append_number(out, s.capacity);
  }
  out += ") (speed ";
  append_number(out, s.speed_amount);
  out += ' ';
  append_rounded(out, s.speed_dir_deg);
  out += ") (head_angle ";
  append_rounded(out, s.head_angle_deg);
  out += ')';
  counter(out, "kick", s.kick_count);
  counter(out, "dash", s.dash_count);
  counter(out, "turn", s.turn_count);
  counter(out, "say", s.say_count);
  counter(out, "turn_neck", s.turn_neck_count);
  counter(out, "catch", s.catch_count);
  counter(out, "move", s.move_count);
  counter(out, "change_view", s.change_view_count);
  if (version >= 18) counter(out, "change_focus", s.change_focus_count);
  out += " (arm (movable ";
  append_int(out, s.arm.movable);
  out += ") (expires ";
  append_int(out, s.arm.expires);
  out += ") (target ";
  append_number(out, s.arm.target_dist);
  out += ' ';
  append_rounded(out, s.arm.target_dir_deg);
  out += ") (count ";
  append_int(out, s.arm.count);
  out += ")) (focus (target ";
  if (s.focus.side == Side::kNeutral) {
    out += "none";
  } else {
    out += side_char(s.focus.side);
    out += ' ';
    append_int(out, s.focus.unum);
  }
  out += ") (count ";
  append_int(out, s.focus.count);
  out += ")) (tackle (expires ";
  append_int(out, s.tackle.expires);
  out += ") (count ";
  append_int(out, s.tackle.count);
  out += ")) (collision";
  if (!s.collided_ball && !s.collided_player && !s.collided_post) out += " none";
  if (s.collided_ball) out += " (ball)";
  if (s.collided_player) out += " (player)";
  if (s.collided_post) out += " (post)";
  out += ')';
  if (version >= 14) {
    // rcssserver 15.0.1 writes two spaces after "foul"; 19.0.0 (our v18+ form) one.
    out += version >= 18 ? " (foul (charged " : " (foul  (charged ";
    append_int(out, s.foul_charged);
    out += ") (card ";
    out += s.card;
    out += "))";
  }
  if (version >= 18) out += " (focus_point 0 0)";
  out += ')';
}

void encode_see(const VisualSensation& s, int version, std::string& out) {
  out += "(see ";
  append_int(out, s.time);
  for (const auto& l : s.landmarks) {
    const rp::Landmark& lm = rp::landmark(l.id);
    if (l.behind) {
      out += lm.is_goal ? " ((G) " : " ((F) ";
    } else {
      out += " ((";
      out += lm.name;
      out += ") ";
    }
    append_number(out, l.dist);
    out += ' ';
    append_rounded(out, l.dir_deg);
    if (!l.behind && l.dist_chg && l.dir_chg_deg) {
      out += ' ';
      append_number(out, *l.dist_chg);
      out += ' ';
      append_number(out, *l.dir_chg_deg);
    }
    out += ')';
  }
  if (s.ball) {
    const auto& b = *s.ball;
    out += b.behind ? " ((B) " : " ((b) ";
    append_number(out, b.dist);
    out += ' ';
    append_rounded(out, b.dir_deg);
    if (!b.behind && b.dist_chg && b.dir_chg_deg) {
      out += ' ';
      append_number(out, *b.dist_chg);
      out += ' ';
      append_number(out, *b.dir_chg_deg);
    }
    out += ')';
  }
  for (const auto& p : s.players) {
    if (p.behind) {
      out += " ((P) ";
    } else if (p.team.empty()) {
      out += " ((p) ";
    } else {
      out += " ((p ";
      append_quoted(out, p.team);
      if (p.unum > 0) {
        out += ' ';
        append_int(out, p.unum);
        if (p.goalie) out += " goalie";
      }
      out += ") ";
    }
    append_number(out, p.dist);
    out += ' ';
    append_rounded(out, p.dir_deg);
    if (!p.behind) {
      if (p.dist_chg && p.dir_chg_deg) {
        out += ' ';
        append_number(out, *p.dist_chg);
        out += ' ';
        append_number(out, *p.dir_chg_deg);
        if (p.body_dir_deg && p.head_dir_deg) {
          out += ' ';
          append_rounded(out, *p.body_dir_deg);
          out += ' ';
          append_rounded(out, *p.head_dir_deg);
        }
      }
      if (p.point_dir_deg) {
        out += ' ';
        append_rounded(out, *p.point_dir_deg);
      }
      if (p.tackling) out += " t";
      else if (p.kicking && version >= 13) out += " k";
    }
    out += ')';
  }
  for (const auto& l : s.lines) {
    out += " ((";
    out += rp::field_lines()[l.which].name;
    out += ") ";
    append_number(out, l.dist);
    out += ' ';
    append_rounded(out, l.dir_deg);
    out += ')';
  }
  out += ')';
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
    case AuralSensation::Sender::kSelf:
      out += " self ";
      break;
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
    case AuralSensation::Sender::kTrainer:
      out += " coach ";
      break;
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
    if (p.tackling) out += " t";
    else if (p.kicking && version >= 13) out += " k";
    out += ')';
  }
  out += ')';
}

}  // namespace minisim::server
