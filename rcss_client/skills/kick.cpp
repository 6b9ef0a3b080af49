// Kick planning: the kick power model (kick_power_rate with rcssserver's direction and distance penalties),
// two- and three-kick searches over intermediate ball places around self's next position, and holding.
#include "rcss_client/skills/kick.hpp"

#include <algorithm>
#include <cmath>

#include "rcss_client/world/physics.hpp"

namespace rcss::client::skills {

using protocol::normalize_deg;

namespace {

/// Kick acceleration available with the ball at `ball` relative to a player at `me` with body `body_deg`.
double accel_capacity(const WorldModel& wm, Vec2 me, double body_deg, Vec2 ball) {
  const auto& sp = wm.server_params();
  const auto& t = wm.self_type();
  const Vec2 rel = ball - me;
  if (rel.norm() > physics::kickable_distance(sp, t)) return 0.0;
  const double rate = physics::kick_effective_rate(sp, t, rel.norm(), normalize_deg(rel.dir_deg() - body_deg));
  return std::min(sp.ball_accel_max, std::max(0.0, rate * sp.maxpower));
}

std::optional<cmd::Kick> kick_for(const WorldModel& wm, Vec2 me, double body_deg, Vec2 ball, Vec2 accel) {
  const auto& sp = wm.server_params();
  const auto& t = wm.self_type();
  const Vec2 rel = ball - me;
  if (rel.norm() > physics::kickable_distance(sp, t)) return std::nullopt;
  const double rate = physics::kick_effective_rate(sp, t, rel.norm(), normalize_deg(rel.dir_deg() - body_deg));
  if (rate <= 0.0 || accel.norm() > sp.ball_accel_max + 1e-9) return std::nullopt;
  const double power = accel.norm() / rate;
  if (power > sp.maxpower + 1e-9) return std::nullopt;
  return cmd::Kick{std::min(power, sp.maxpower), normalize_deg(accel.dir_deg() - body_deg)};
}

struct Candidate {
  Vec2 pos;    // ball place next cycle
  Vec2 accel;  // this cycle's kick
};

/// Intermediate places inside the next kickable area that this cycle's kick can reach.
std::vector<Candidate> places(const WorldModel& wm, Vec2 me_next) {
  const auto& s = wm.self();
  const auto& b = wm.ball();
  const auto& sp = wm.server_params();
  const auto& t = wm.self_type();
  const double cap = accel_capacity(wm, s.pos, s.body_deg, b.pos);
  const double inner = t.player_size + sp.ball_size + 0.1;
  const double outer = physics::kickable_distance(sp, t) - 0.1;
  std::vector<Candidate> out;
  for (int ri = 0; ri < 4; ++ri) {
    const double r = inner + (outer - inner) * ri / 3.0;
    for (int ai = 0; ai < 24; ++ai) {
      const Vec2 p = me_next + Vec2::polar_deg(r, s.body_deg + ai * 15.0);
      const Vec2 accel = (p - b.pos) - b.vel;  // ball pos next = pos + vel + accel
      if (accel.norm() <= cap) out.push_back({p, accel});
    }
  }
  return out;
}

}  // namespace

double max_kick_accel(const WorldModel& wm) {
  if (!wm.ball_kickable()) return 0.0;
  return accel_capacity(wm, wm.self().pos, wm.self().body_deg, wm.ball().pos);
}

std::optional<cmd::Kick> kick_for_accel(const WorldModel& wm, Vec2 accel) {
  if (!wm.ball_kickable()) return std::nullopt;
  return kick_for(wm, wm.self().pos, wm.self().body_deg, wm.ball().pos, accel);
}

std::optional<KickPlan> plan_kick_to_point(const WorldModel& wm, Vec2 target, double end_speed) {
  if (!wm.ball_kickable()) return std::nullopt;
  const auto& s = wm.self();
  const auto& b = wm.ball();
  const auto& sp = wm.server_params();
  const double decay = sp.ball_decay;
  auto want_from = [&](Vec2 from) {
    const auto shot = physics::ball_first_speed_for((target - from).norm(), end_speed, decay, sp.ball_speed_max);
    return Vec2::polar_deg(shot.first_speed, (target - from).dir_deg());
  };
  const Vec2 want = want_from(b.pos);
  // 1. One kick.
  if (auto k = kick_for(wm, s.pos, s.body_deg, b.pos, want - b.vel)) return KickPlan{*k, 1, want};

  const Vec2 me1 = s.pos + s.vel;
  // 2. Two kicks: place the ball where the final kick can give the velocity (from its new place).
  const auto first = places(wm, me1);
  const Candidate* best = nullptr;
  double best_margin = -1e9;
  for (const auto& c : first) {
    const Vec2 v1 = (b.vel + c.accel) * decay;
    const Vec2 w = want_from(c.pos);
    const double margin = accel_capacity(wm, me1, s.body_deg, c.pos) - (w - v1).norm();
    if (margin > best_margin) { best_margin = margin; best = &c; }
  }
  if (best && best_margin >= 0.0) {
    if (auto k = kick_for(wm, s.pos, s.body_deg, b.pos, best->accel)) return KickPlan{*k, 2, want_from(best->pos)};
  }
  // 3. Three kicks: first stop the ball at a place from which a two-kick plan exists (slowest ball, best power).
  const Candidate* stop = nullptr;
  double stop_score = -1e9;
  for (const auto& c : first) {
    const Vec2 v1 = (b.vel + c.accel) * decay;
    const double score = accel_capacity(wm, me1, s.body_deg, c.pos) - 2.0 * v1.norm();
    if (score > stop_score) { stop_score = score; stop = &c; }
  }
  if (stop) {
    if (auto k = kick_for(wm, s.pos, s.body_deg, b.pos, stop->accel)) return KickPlan{*k, 3, want};
  }
  // Nothing better: the strongest kick towards the wanted velocity change.
  const Vec2 need = want - b.vel;
  const double cap = accel_capacity(wm, s.pos, s.body_deg, b.pos);
  if (auto k = kick_for(wm, s.pos, s.body_deg, b.pos, need * (cap / std::max(need.norm(), 1e-9)))) return KickPlan{*k, 3, want};
  return std::nullopt;
}

std::optional<Command> kick_to_point(const WorldModel& wm, Vec2 target, double end_speed) {
  if (auto plan = plan_kick_to_point(wm, target, end_speed)) return Command{plan->kick};
  return std::nullopt;
}

double hold_distance(const WorldModel& wm) {
  const auto& t = wm.self_type();
  return t.player_size + wm.server_params().ball_size + 0.7 * t.kickable_margin;
}

std::optional<Command> hold_ball(const WorldModel& wm, double threat_m) {
  if (!wm.ball_kickable()) return std::nullopt;
  const auto& s = wm.self();
  const auto& b = wm.ball();
  const Vec2 me1 = s.pos + s.vel;
  const PlayerState* threat = nullptr;
  double best = threat_m;
  for (const auto* p : wm.opponents()) {
    const double d = p->pos.dist(s.pos);
    if (d < best) { best = d; threat = p; }
  }
  const double dir = threat ? (s.pos - threat->pos).dir_deg() : s.body_deg;
  const Vec2 spot = me1 + Vec2::polar_deg(hold_distance(wm), dir);
  const Vec2 accel = (spot - b.pos) - b.vel;
  if (auto k = kick_for_accel(wm, accel)) return Command{*k};
  // Too far to place in one kick: stop the ball as much as possible.
  const double cap = max_kick_accel(wm);
  const Vec2 stop = -b.vel;
  if (auto k = kick_for_accel(wm, stop.norm() > cap ? stop * (cap / stop.norm()) : stop)) return Command{*k};
  return std::nullopt;
}

}  // namespace rcss::client::skills
