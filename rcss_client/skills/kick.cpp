// Kicking skills: rcssserver's kick effect (via the client's physics) solved for the wanted ball velocity.
#include "rcss_client/skills/kick.hpp"

#include <algorithm>
#include <cmath>

#include "rcss_client/world/physics.hpp"

namespace rcss::client::skills {

using protocol::angle_diff_deg;
using protocol::normalize_deg;

namespace {

constexpr double kHoldTakerRadius_m = 5.0;  // opponents further than this from the ball are ignored by hold_ball
constexpr double kHoldEdgeMargin_m = 1.5;   // hold points closer than this to the box's edge are avoided

}  // namespace

BodyCommand kick_to_velocity(const WorldModel& wm, Vec2 vel, bool* reached) {
  const auto& sp = wm.server_params();
  const auto& self = wm.self();
  const auto& ball = wm.ball();
  const Vec2 accel = vel - ball.vel;
  const Vec2 rel = ball.pos - self.pos;
  const double dir_diff = angle_diff_deg(rel.dir_deg(), self.body_deg);
  const double rate = physics::kick_effective_rate(sp, wm.self_type(), rel.norm(), dir_diff);
  const double accel_len = accel.norm();
  double power = rate > 1e-9 ? accel_len / rate : sp.maxpower + 1.0;
  const bool ok = power <= sp.maxpower + 1e-9 && accel_len <= sp.ball_accel_max + 1e-9;
  power = std::min(power, sp.maxpower);
  if (reached) *reached = ok;
  if (accel_len < 1e-9) return BodyCommand::kick(0.0, 0.0);
  return BodyCommand::kick(power, normalize_deg(accel.dir_deg() - self.body_deg));
}

BodyCommand hold_ball(const WorldModel& wm, std::span<const Vec2> opponents, Vec2 box_half_m, double hold_dist_m) {
  const Vec2 me = wm.self().pos + wm.self().vel;  // self after this cycle's drift
  const Vec2* closest = nullptr;
  double best = kHoldTakerRadius_m;
  for (const Vec2& o : opponents) {
    const double d = o.dist(wm.ball().pos);  // the opponent closest to the ball, as the classic players measure it
    if (d < best) {
      best = d;
      closest = &o;
    }
  }
  double dir = wm.self().body_deg;
  if (closest != nullptr) {
    // Away from that opponent, turned 45 degrees to the side it is not heading for (the classic keepaway hold);
    // with its body unknown, toward the side the own body already faces.
    const double away = (wm.self().pos - *closest).dir_deg();
    double side = normalize_deg(wm.self().body_deg - away) >= 0.0 ? 45.0 : -45.0;
    const PlayerState* seen = nullptr;
    for (const auto* p : wm.opponents())
      if (p->body_known && (seen == nullptr || p->pos.dist(*closest) < seen->pos.dist(*closest))) seen = p;
    if (seen != nullptr && seen->pos.dist(*closest) < 0.5)
      side = normalize_deg(seen->body_deg - away) > 0.0 ? -45.0 : 45.0;
    dir = normalize_deg(away + side);
    if (box_half_m.x > 0.0 && box_half_m.y > 0.0) {
      // Distance to the box's edge of a hold point; near the edge take the other side (or straight away).
      auto margin = [&](double d) {
        const Vec2 p = me + Vec2::polar_deg(hold_dist_m, d);
        return std::min(box_half_m.x - std::fabs(p.x), box_half_m.y - std::fabs(p.y));
      };
      if (margin(dir) < kHoldEdgeMargin_m) {
        for (double alt : {normalize_deg(away - side), away}) {
          if (margin(alt) > margin(dir)) dir = alt;
        }
      }
    }
  } else {
    // Nobody close: just keep the ball where it is when it stays comfortably in reach.
    const Vec2 rel_next = wm.ball().pos - me;
    if (rel_next.norm() < wm.kickable_distance() * 0.85 && rel_next.norm() > wm.self_type().player_size + 0.2) {
      return kick_to_velocity(wm, Vec2{0.0, 0.0});
    }
  }
  const Vec2 target = me + Vec2::polar_deg(hold_dist_m, dir);
  const Vec2 vel = target - wm.ball().pos;  // the ball covers vel in the next step
  return kick_to_velocity(wm, vel);
}

BodyCommand kick_to_point(const WorldModel& wm, Vec2 target, double end_speed, bool* reached) {
  const auto& sp = wm.server_params();
  const Vec2 d = target - wm.ball().pos;
  const auto shot = physics::ball_first_speed_for(d.norm(), end_speed, sp.ball_decay, sp.ball_speed_max);
  return kick_to_velocity(wm, Vec2::polar_deg(shot.first_speed, d.dir_deg()), reached);
}

}  // namespace rcss::client::skills
