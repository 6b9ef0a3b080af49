// Visual sensation as rcssserver 15's VisualSenderPlayer (v7+): view cone, visible_distance, far rules, quantisation.
#include <cmath>
#include <numbers>
#include <string_view>

#include "minisim/core/fast_angle.hpp"
#include "minisim/core/simulation.hpp"

namespace minisim {
namespace {

constexpr double kUnumFarLength = 20.0;     // rcssserver UNUM_FAR_LENGTH
constexpr double kUnumTooFarLength = 40.0;  // rcssserver UNUM_TOOFAR_LENGTH
constexpr double kTeamFarLength = 40.0;     // rcssserver TEAM_FAR_LENGTH
constexpr double kTeamTooFarLength = 60.0;  // rcssserver TEAM_TOOFAR_LENGTH
constexpr double kDirQStep = 0.1;           // rcssserver dir_qstep
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

/// Wraps into (-180, 180] (same values as normalize_deg's fmod for |a| < 540).
inline double wrap180(double a) {
  while (a > 180.0) a -= 360.0;
  while (a <= -180.0) a += 360.0;
  return a;
}

/// A uniform draw in [0, 1) from the top 53 bits.
inline double canonical(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

inline bool decide(double prob, std::mt19937_64& rng) {
  if (prob >= 1.0) return true;
  if (prob <= 0.0) return false;
  return canonical(rng) <= prob;
}

/// rcssserver's calcVel: radial change scaled to the quantised distance and the angular change in deg/cycle
/// (computed with the reciprocal distance; rounding steps 0.02 and dir_qstep as rcssserver).
inline void calc_change(Vec2 obj_vel, Vec2 rel, const PlayerState& self, double dist, double qdist, double& dist_chg,
                        double& dir_chg) {
  if (dist == 0.0) {
    dist_chg = dir_chg = 0.0;
    return;
  }
  const double inv = 1.0 / dist;
  const Vec2 v = obj_vel - self.vel;
  const Vec2 e = rel * inv;
  const double radial = v.x * e.x + v.y * e.y;
  const double ang = (v.y * e.x - v.x * e.y) * inv * kDegPerRad;
  dir_chg = ang == 0.0 ? 0.0 : std::rint(ang * (1.0 / kDirQStep)) * kDirQStep;
  dist_chg = qdist * (std::rint(radial * inv * 50.0) * 0.02);
}

/// What one player's look needs: its view cone, visible_distance and the exact-or-fast direction of a relative
/// position (the parts of a see share it).
struct Viewer {
  const PlayerState& self;
  bool high;
  double half;       ///< half the view width, deg
  double vis2;       ///< visible_distance squared
  double head;       ///< body + neck, deg
  bool all_in_cone;  ///< a 360-degree (or wider) view
  double cos_half;   ///< cos(half), less a margin
  double ch, sh;     ///< cos and sin of head
  double unum_span;  ///< 1 / (UNUM_TOOFAR_LENGTH - UNUM_FAR_LENGTH)
  double team_span;  ///< 1 / (TEAM_TOOFAR_LENGTH - TEAM_FAR_LENGTH)

  Viewer(const PlayerState& p, const ServerParams& sp)
      : self(p),
        high(p.view_quality == ViewQuality::kHigh),
        half(0.5 * sp.visible_angle *
             (p.view_width == ViewWidth::kNarrow ? 0.5
              : p.view_width == ViewWidth::kWide ? 2.0
                                                 : 1.0)),
        vis2(sp.visible_distance * sp.visible_distance),
        head(p.body_deg + p.neck_deg),
        all_in_cone(half >= 180.0),
        cos_half(std::cos(half / kDegPerRad) - 1e-9),
        ch(std::cos(head / kDegPerRad)),
        sh(std::sin(head / kDegPerRad)),
        unum_span(1.0 / (kUnumTooFarLength - kUnumFarLength)),
        team_span(1.0 / (kTeamTooFarLength - kTeamFarLength)) {}

  /// Clearly outside the cone (by the cosine, with a margin): such objects skip the atan2 unless they are close.
  bool clearly_outside(Vec2 rel, double d2) const {
    if (all_in_cone || d2 == 0.0) return false;
    return (rel.x * ch + rel.y * sh) < cos_half * std::sqrt(d2);
  }

  /// wrap180(atan2 * 180/pi - head); the fast atan2 gives the same rounded degree and cone test unless it lands
  /// within its error bound of a rounding or cone boundary, where the exact form is computed.
  double rel_dir(Vec2 rel) const {
    const double fast = wrap180(fast_atan2_deg(rel.y, rel.x) - head);
    const double a = std::fabs(fast);
    const double frac = a - std::floor(a);
    if (std::fabs(frac - 0.5) > kFastAtanErrorDeg && std::fabs(a - half) > kFastAtanErrorDeg &&
        a < 180.0 - kFastAtanErrorDeg)
      return fast;
    const double abs_dir = (rel.x == 0.0 && rel.y == 0.0) ? 0.0 : std::atan2(rel.y, rel.x) * kDegPerRad;
    return wrap180(abs_dir - head);
  }
};

/// Flags and goals.
void see_landmarks(const Viewer& w, const QuantTable& quant_l, std::mt19937_64& rng, VisualSensation& out) {
  const auto marks = rcss::protocol::landmarks();
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const Vec2 rel = marks[i].pos - w.self.pos;
    const double d2 = rel.norm2();
    const bool outside = w.clearly_outside(rel, d2);
    if (outside && d2 > w.vis2) continue;
    const double ang = w.rel_dir(rel);
    if (!outside && std::fabs(ang) < w.half) {
      VisualLandmark& v = out.landmarks.emplace_back();
      v.id = static_cast<LandmarkId>(i);
      v.dir_deg = std::rint(ang);
      if (w.high) {
        const double d = std::sqrt(d2);
        v.dist = quant_l(d);
        if (!decide((v.dist - kUnumFarLength) * w.unum_span, rng)) {
          double dc = 0, ac = 0;
          calc_change({}, rel, w.self, d, v.dist, dc, ac);
          v.dist_chg = dc;
          v.dir_chg_deg = ac;
        }
      }
    } else if (d2 <= w.vis2) {
      VisualLandmark& v = out.landmarks.emplace_back();
      v.id = static_cast<LandmarkId>(i);
      v.dir_deg = std::rint(ang);
      v.behind = true;
      if (w.high) v.dist = quant_l(std::sqrt(d2));
    }
  }
}

/// The ball.
void see_ball(const Viewer& w, const BallState& ball, const QuantTable& quant, std::mt19937_64& rng,
              VisualSensation& out) {
  const Vec2 rel = ball.pos - w.self.pos;
  const double d2 = rel.norm2();
  const bool outside = w.clearly_outside(rel, d2);
  if (outside && d2 > w.vis2) return;
  const double ang = w.rel_dir(rel);
  if (!outside && std::fabs(ang) < w.half) {
    VisualBall& v = out.ball.emplace();
    v.dir_deg = std::rint(ang);
    if (w.high) {
      const double d = std::sqrt(d2);
      v.dist = quant(d);
      if (!decide((v.dist - kUnumFarLength) * w.unum_span, rng)) {
        double dc = 0, ac = 0;
        calc_change(ball.vel, rel, w.self, d, v.dist, dc, ac);
        v.dist_chg = dc;
        v.dir_chg_deg = ac;
      }
    }
  } else if (d2 <= w.vis2) {
    VisualBall& v = out.ball.emplace();
    v.dir_deg = std::rint(ang);
    v.behind = true;
    if (w.high) v.dist = quant(std::sqrt(d2));
  }
}

/// One other player (called in rcssserver's order: left then right by number); `team` is its side's name.
void see_player(const Viewer& w, const PlayerState& p, std::string_view team, int time, const QuantTable& quant,
                std::mt19937_64& rng, VisualSensation& out) {
  const Vec2 rel = p.pos - w.self.pos;
  const double d2 = rel.norm2();
  const bool outside = w.clearly_outside(rel, d2);
  if (outside && d2 > w.vis2) return;
  const double ang = w.rel_dir(rel);
  if (outside || std::fabs(ang) >= w.half) {
    if (d2 > w.vis2) return;
    VisualPlayer& v = out.players.emplace_back();
    v.side = p.side;
    v.dir_deg = std::rint(ang);
    v.behind = true;
    if (w.high) v.dist = quant(std::sqrt(d2));
    return;
  }
  VisualPlayer& v = out.players.emplace_back();
  v.side = p.side;
  v.dir_deg = std::rint(ang);
  const double d = std::sqrt(d2);
  const double qd = quant(d);
  if (w.high) v.dist = qd;
  if (decide((qd - kTeamFarLength) * w.team_span, rng)) return;  // (p): neither team nor number
  v.team = team;
  if (decide((qd - kUnumFarLength) * w.unum_span, rng)) return;  // team only
  v.unum = p.unum;
  v.goalie = p.goalie;
  if (w.high) {
    double dc = 0, ac = 0;
    calc_change(p.vel, rel, w.self, d, qd, dc, ac);
    v.dist_chg = dc;
    v.dir_chg_deg = ac;
    v.body_dir_deg = std::rint(wrap180(p.body_deg - w.head));
    v.head_dir_deg = std::rint(wrap180(p.body_deg + p.neck_deg - w.head));
  }
  if (p.pointing && p.arm_expires_at > time) {
    const double dir = (p.point_target - p.pos).dir_deg() - w.head;
    double sigma = std::pow(d / kTeamTooFarLength, 4);
    const double min_noise = 2.5 / kDegPerRad * 0.5;
    sigma = sigma * (std::numbers::pi - min_noise) + min_noise;
    std::normal_distribution<double> noise(0.0, sigma * kDegPerRad);
    v.point_dir_deg = std::rint(rcss::protocol::normalize_deg(dir + noise(rng)));
  }
  v.tackling = p.tackle_until > time;
  v.kicking = p.kicked;
}

/// Lines: the one the line of sight crosses (two near a corner when outside the pitch).
void see_lines(const Viewer& w, const QuantTable& quant_l, VisualSensation& out) {
  const Vec2 pos = w.self.pos;
  const auto lines = rcss::protocol::field_lines();
  const double hl = rcss::protocol::kPitchLength * 0.5, hw = rcss::protocol::kPitchWidth * 0.5;
  const bool inside = std::fabs(pos.x) < hl && std::fabs(pos.y) < hw;
  const int max_lines = inside ? 1 : 2;
  int count = 0;
  const double head_rad = w.head * std::numbers::pi / 180.0;
  for (std::size_t i = 0; i < lines.size() && count < max_lines; ++i) {
    double normal = 0.0, to_line = 0.0, start = 0.0, stop = 0.0;
    bool vert = false;
    switch (i) {
      case 0:  // l l
        normal = pos.x < -hl ? 0.0 : std::numbers::pi;
        to_line = -hl - pos.x;
        start = -hw, stop = hw, vert = true;
        break;
      case 1:  // l r
        normal = pos.x > hl ? std::numbers::pi : 0.0;
        to_line = hl - pos.x;
        start = -hw, stop = hw, vert = true;
        break;
      case 2:  // l t
        normal = pos.y < -hw ? std::numbers::pi * 0.5 : -std::numbers::pi * 0.5;
        to_line = -hw - pos.y;
        start = -hl, stop = hl, vert = false;
        break;
      default:  // l b
        normal = pos.y > hw ? -std::numbers::pi * 0.5 : std::numbers::pi * 0.5;
        to_line = hw - pos.y;
        start = -hl, stop = hl, vert = false;
        break;
    }
    double sight = std::remainder(normal - head_rad, 2.0 * std::numbers::pi);
    if (std::fabs(sight) >= std::numbers::pi * 0.5) continue;
    double intersect = to_line * std::tan(sight);
    intersect = vert ? pos.y - intersect : intersect + pos.x;
    if (intersect < start || intersect > stop) continue;
    VisualLine l;
    l.which = static_cast<std::uint8_t>(i);
    const double deg = sight * 180.0 / std::numbers::pi;
    l.dir_deg = std::rint(deg < 0.0 ? 90.0 + deg : deg - 90.0);
    if (w.high) l.dist = quant_l(std::fabs(to_line / std::cos(sight)));
    out.lines.push_back(l);
    ++count;
  }
}

}  // namespace

void Simulation::visual_sensation(PlayerId id, VisualSensation& out) {
  out.clear();
  const Viewer w(state_.players[id], params_.server);
  out.time = state_.time;
  out.high_quality = w.high;
  see_landmarks(w, quant_l_, streams_.sensor, out);
  see_ball(w, state_.ball, quant_, streams_.sensor, out);
  for (std::uint8_t oid : order_) {
    if (oid == id || !state_.players[oid].enabled) continue;
    see_player(w, state_.players[oid], team_name(state_.players[oid].side), state_.time, quant_, streams_.sensor, out);
  }
  see_lines(w, quant_l_, out);
}

}  // namespace minisim
