// The (show ...) text of a cycle, as rcssserver 15.0.1's monitor serializers print it.
#include "minisim/server/show_text.hpp"

#include <array>
#include <charconv>
#include <cmath>

#include "minisim/core/play_mode.hpp"
#include "minisim/core/simulation.hpp"
#include "rcss_client/protocol/format_g.hpp"

namespace minisim::server {
namespace {

namespace rp = rcss::protocol;

constexpr double kPosPrec = 0.0001;  ///< rcssserver's SerializerMonitorStdv3::PREC (m, m/cycle)
constexpr double kDegPrec = 0.001;   ///< DPREC (deg)
constexpr int kPlayersPerSide = 11;
constexpr double kPitchWidth = 68.0;  ///< ServerParam::PITCH_WIDTH (m): disabled players wait 3 m beyond the side line

// rcssserver's PlayerState bits (types.h) that minisim's state carries.
constexpr unsigned kStand = 0x1, kKick = 0x2, kKickFault = 0x4, kGoalie = 0x8;
constexpr unsigned kBallToPlayer = 0x40, kBallCollide = 0x400, kPlayerCollide = 0x800, kTackle = 0x1000;
constexpr unsigned kPostCollide = 0x10000;

void num(std::string& out, double v) {
  out += ' ';
  rp::append_g6(out, v);
}

/// rcssserver's Quantize(v, q) = rint(v / q) * q, printed as an ostream prints a double (%g).
void quantized(std::string& out, double v, double q) { num(out, std::rint(v / q) * q); }

void integer(std::string& out, int v) {
  char buf[16];
  out += ' ';
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

/// std::hex << std::showbase: "0x1", and "0" for zero.
void hex_state(std::string& out, unsigned v) {
  out += ' ';
  if (v == 0) {
    out += '0';
    return;
  }
  char buf[16];
  out += "0x";
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v, 16).ptr);
}

char side_char(Side s) { return s == Side::kRight ? 'r' : 'l'; }

unsigned state_bits(const PlayerState& p, int time) {
  if (!p.enabled) return 0;
  unsigned s = kStand;
  if (p.goalie) s |= kGoalie;
  if (p.kicked) s |= kKick;
  if (p.kick_fault) s |= kKickFault;
  if (p.tackled || (p.tackle_until > 0 && time <= p.tackle_until)) s |= kTackle;
  if (p.collided_ball) s |= kBallToPlayer | kBallCollide;
  if (p.collided_player) s |= kPlayerCollide;
  if (p.collided_post) s |= kPostCollide;
  return s;
}

double view_angle_deg(const ServerParams& sp, ViewWidth w) {
  switch (w) {
    case ViewWidth::kNarrow: return sp.visible_angle * 0.5;
    case ViewWidth::kWide: return sp.visible_angle * 2.0;
    case ViewWidth::kNormal: break;
  }
  return sp.visible_angle;
}

}  // namespace

void append_show(std::string& o, const Simulation& sim, const ServerParams& sp, ShowFormat format) {
  const WorldState& st = sim.state();
  std::array<const PlayerState*, 2 * kPlayersPerSide> slots{};
  for (const PlayerState& p : st.players)
    if (p.unum >= 1 && p.unum <= kPlayersPerSide && p.side != Side::kNeutral)
      slots[static_cast<std::size_t>((p.side == Side::kRight ? kPlayersPerSide : 0) + p.unum - 1)] = &p;

  o += "(show ";
  o += std::to_string(st.time);
  if (format.play_mode_and_score) {
    o += " (pm";
    integer(o, static_cast<int>(st.play_mode));
    o += ") (tm ";
    const std::string_view left = sim.team_name(Side::kLeft), right = sim.team_name(Side::kRight);
    o += left.empty() ? std::string_view("null") : left;
    o += ' ';
    o += right.empty() ? std::string_view("null") : right;
    integer(o, st.score_left);
    integer(o, st.score_right);
    o += ')';
  }
  o += " ((b)";
  quantized(o, st.ball.pos.x, kPosPrec);
  quantized(o, st.ball.pos.y, kPosPrec);
  quantized(o, st.ball.vel.x, kPosPrec);
  quantized(o, st.ball.vel.y, kPosPrec);
  o += ')';
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const Side side = i < kPlayersPerSide ? Side::kLeft : Side::kRight;
    const int unum = static_cast<int>(i % kPlayersPerSide) + 1;
    const PlayerState* p = slots[i];
    const bool enabled = p && p->enabled;
    o += " ((";
    o += side_char(side);
    integer(o, unum);
    o += ')';
    integer(o, p ? p->type : 0);
    hex_state(o, p ? state_bits(*p, st.time) : 0u);
    if (enabled) {
      quantized(o, p->pos.x, kPosPrec);
      quantized(o, p->pos.y, kPosPrec);
      quantized(o, p->vel.x, kPosPrec);
      quantized(o, p->vel.y, kPosPrec);
    } else {  // rcssserver parks players that are not connected beside the pitch, still
      quantized(o, -unum * 3.0 * (side == Side::kLeft ? 1.0 : -1.0), kPosPrec);
      quantized(o, -kPitchWidth / 2.0 - 3.0, kPosPrec);
      num(o, 0.0);
      num(o, 0.0);
    }
    quantized(o, p ? p->body_deg : 0.0, kDegPrec);
    quantized(o, p ? p->neck_deg : 0.0, kDegPrec);
    if (enabled && p->pointing && p->arm_expires_at > st.time) {
      quantized(o, p->point_target.x, kPosPrec);
      quantized(o, p->point_target.y, kPosPrec);
    }
    o += " (v ";
    o += p && p->view_quality == ViewQuality::kLow ? 'l' : 'h';
    quantized(o, view_angle_deg(sp, p ? p->view_width : ViewWidth::kNormal), kDegPrec);
    o += ") (s";
    num(o, p ? p->stamina : sp.stamina_max);
    num(o, p ? p->effort : sp.effort_init);
    num(o, p ? p->recovery : sp.recover_init);
    if (format.stamina_capacity) num(o, p ? p->capacity : sp.stamina_capacity);
    o += ')';
    if (enabled && p->focus_side != Side::kNeutral) {
      o += " (f ";
      o += side_char(p->focus_side);
      integer(o, p->focus_unum);
      o += ')';
    }
    const CommandCounts c = p ? p->counts : CommandCounts{};
    o += " (c";
    for (int v : {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say, c.tackle, c.pointto,
                  c.attentionto})
      integer(o, v);
    o += "))";
  }
  o += ')';
}

}  // namespace minisim::server
