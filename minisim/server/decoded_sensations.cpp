// decoded_see and decoded_sense_body mirror encode_see and encode_sense_body (encoders.cpp) field for field; the golden
// test checks the two agree bit for bit.
#include "minisim/server/decoded_sensations.hpp"

#include <cmath>

#include "rcss_client/protocol/format_g.hpp"
#include "rcss_client/protocol/landmarks.hpp"

namespace minisim::server {
namespace {

namespace rp = rcss::protocol;

double g(double v) { return rp::g6_value(v); }
double whole(double deg) { return std::rint(deg); }  // written with append_rounded: an integer, read back exactly

rp::SeenLine::Which line_of(std::uint8_t which) {
  switch (rp::field_lines()[which].name.back()) {
    case 'r': return rp::SeenLine::Which::kRight;
    case 't': return rp::SeenLine::Which::kTop;
    case 'b': return rp::SeenLine::Which::kBottom;
    default: return rp::SeenLine::Which::kLeft;
  }
}

}  // namespace

bool decoded_see(const VisualSensation& s, int version, rp::See& out) {
  out.time = s.time;
  out.landmarks.resize(s.landmarks.size());
  for (std::size_t i = 0; i < s.landmarks.size(); ++i) {
    const VisualLandmark& l = s.landmarks[i];
    rp::SeenLandmark& o = out.landmarks[i];
    o.id = l.behind ? std::nullopt : std::optional<rp::LandmarkId>(l.id);
    o.is_goal = rp::landmark(l.id).is_goal;
    o.dir_only = false;
    o.dist = g(l.dist);
    o.dir_deg = whole(l.dir_deg);
    const bool chg = !l.behind && l.dist_chg && l.dir_chg_deg;
    o.dist_chg = chg ? std::optional<double>(g(*l.dist_chg)) : std::nullopt;
    o.dir_chg_deg = chg ? std::optional<double>(g(*l.dir_chg_deg)) : std::nullopt;
  }
  if (s.ball) {
    const VisualBall& b = *s.ball;
    rp::SeenBall& o = out.ball.emplace();
    o.behind = b.behind;
    o.dir_only = false;
    o.dist = g(b.dist);
    o.dir_deg = whole(b.dir_deg);
    const bool chg = !b.behind && b.dist_chg && b.dir_chg_deg;
    o.dist_chg = chg ? std::optional<double>(g(*b.dist_chg)) : std::nullopt;
    o.dir_chg_deg = chg ? std::optional<double>(g(*b.dir_chg_deg)) : std::nullopt;
  } else {
    out.ball.reset();
  }
  out.players.resize(s.players.size());
  for (std::size_t i = 0; i < s.players.size(); ++i) {
    const VisualPlayer& p = s.players[i];
    rp::SeenPlayer& o = out.players[i];
    o = rp::SeenPlayer{};
    o.behind = p.behind;
    if (!p.behind && !p.team.empty()) {
      o.team.assign(p.team);
      o.unum = p.unum > 0 ? p.unum : 0;
      o.goalie = p.unum > 0 && p.goalie;
    }
    o.dist = g(p.dist);
    o.dir_deg = whole(p.dir_deg);
    if (p.behind) continue;
    int values = 2;
    if (p.dist_chg && p.dir_chg_deg) {
      o.dist_chg = g(*p.dist_chg);
      o.dir_chg_deg = g(*p.dir_chg_deg);
      values += 2;
      if (p.body_dir_deg && p.head_dir_deg) {
        o.body_dir_deg = whole(*p.body_dir_deg);
        o.head_dir_deg = whole(*p.head_dir_deg);
        values += 2;
      }
    }
    if (p.point_dir_deg) {
      o.point_dir_deg = whole(*p.point_dir_deg);
      ++values;
    }
    if (values == 5) return false;  // the decoder refuses a player with five values
    o.tackling = p.tackling;
    o.kicking = !p.tackling && p.kicking && version >= 13;
  }
  out.lines.resize(s.lines.size());
  for (std::size_t i = 0; i < s.lines.size(); ++i) {
    out.lines[i] = rp::SeenLine{line_of(s.lines[i].which), false, g(s.lines[i].dist), whole(s.lines[i].dir_deg)};
  }
  return true;
}

void decoded_sense_body(const BodySensation& s, int version, rp::SenseBody& out) {
  out = rp::SenseBody{};
  out.time = s.time;
  out.view_quality = s.view_quality;
  out.view_width = s.view_width;
  out.stamina = g(s.stamina);
  out.effort = g(s.effort);
  if (version >= 13) out.stamina_capacity = g(s.capacity);
  out.speed_amount = g(s.speed_amount);
  out.speed_dir_deg = whole(s.speed_dir_deg);
  out.head_angle_deg = whole(s.head_angle_deg);
  out.kick_count = s.kick_count;
  out.dash_count = s.dash_count;
  out.turn_count = s.turn_count;
  out.say_count = s.say_count;
  out.turn_neck_count = s.turn_neck_count;
  out.catch_count = s.catch_count;
  out.move_count = s.move_count;
  out.change_view_count = s.change_view_count;
  if (version >= 18) out.change_focus_count = s.change_focus_count;
  out.arm =
      rp::SenseBody::Arm{s.arm.movable, s.arm.expires, g(s.arm.target_dist), whole(s.arm.target_dir_deg), s.arm.count};
  out.focus.side = s.focus.side;
  out.focus.unum = s.focus.side == Side::kNeutral ? 0 : s.focus.unum;
  out.focus.count = s.focus.count;
  out.tackle = rp::SenseBody::Tackle{s.tackle.expires, s.tackle.count};
  out.collided_ball = s.collided_ball;
  out.collided_player = s.collided_player;
  out.collided_post = s.collided_post;
  if (version >= 14) out.foul = rp::SenseBody::Foul{s.foul_charged, std::string(s.card)};
  if (version >= 18) out.focus_point = rp::SenseBody::FocusPoint{0.0, 0.0};
}

}  // namespace minisim::server
