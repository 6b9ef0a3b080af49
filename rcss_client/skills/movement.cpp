// Movement skills: turn_to, go_to_point, the intercept search over the ball's predicted path.
#include "rcss_client/skills/movement.hpp"

#include <algorithm>
#include <cmath>

#include "rcss_client/world/physics.hpp"

namespace rcss::client::skills {

using protocol::normalize_deg;

cmd::Turn turn_to_angle(const WorldModel& wm, double dir_deg) {
  const double angle = normalize_deg(dir_deg - wm.self().body_deg);
  return {physics::turn_moment_for(wm.server_params(), wm.self_type(), angle, wm.self().vel.norm())};
}

cmd::Turn turn_to_point(const WorldModel& wm, Vec2 target) {
  const Vec2 from = wm.self().pos + wm.self().vel;
  return turn_to_angle(wm, (target - from).dir_deg());
}

std::optional<Command> go_to_point(const WorldModel& wm, Vec2 target, const GoToOptions& options) {
  const auto& s = wm.self();
  const Vec2 next = s.pos + s.vel;
  const Vec2 to = target - next;
  if ((target - s.pos).norm() <= options.tolerance_m && to.norm() <= options.tolerance_m) return std::nullopt;
  const double off = normalize_deg(to.dir_deg() - s.body_deg);
  // Close to the target a large angle matters less: allow the angle the tolerance circle subtends.
  const double allowed = std::max(options.turn_threshold_deg,
                                  to.norm() > options.tolerance_m ? std::asin(std::min(1.0, options.tolerance_m / to.norm())) * protocol::kDegPerRad : 90.0);
  if (std::fabs(off) > allowed) return Command{turn_to_point(wm, target)};
  // Power that carries self onto the target, not past it: displacement this step = vel + accel.
  const auto& t = wm.self_type();
  const Vec2 body_dir = Vec2::polar_deg(1.0, s.body_deg);
  const double along = to.x * body_dir.x + to.y * body_dir.y;  // remaining distance along the body after drift
  const double rate = std::max(1e-6, t.dash_power_rate * s.effort);
  const double power = std::clamp(along / rate, 0.0, options.max_power);
  if (power <= 0.0) return Command{turn_to_point(wm, target)};
  return Command{cmd::Dash{power, 0.0}};
}

int cycles_to_reach(const protocol::ServerParams& sp, const protocol::PlayerType& t, Vec2 pos, Vec2 vel,
                    double body_deg, double effort, Vec2 target, double reach_m) {
  const Vec2 to = target - (pos + vel);
  double dist = to.norm() - reach_m;
  if ((target - pos).norm() <= reach_m) return 0;
  if (dist <= 0.0) return 1;
  int n = 0;
  const double off = std::fabs(normalize_deg(to.dir_deg() - body_deg));
  const double allowed = std::asin(std::min(1.0, reach_m / std::max(reach_m, to.norm()))) * protocol::kDegPerRad;
  double speed = vel.norm();
  if (off > allowed) {
    // Turns needed at the current (decaying) speed.
    double remaining = off;
    while (remaining > allowed && n < 5) {
      remaining -= physics::max_turn_deg(sp, t, speed);
      speed *= t.player_decay;
      ++n;
    }
  }
  const double accel = std::min(sp.player_accel_max, sp.max_dash_power * t.dash_power_rate * effort);
  double v = n == 0 ? speed : 0.0;
  double covered = 0.0;
  while (covered < dist && n < 100) {
    v = std::min(v + accel, t.player_speed_max);
    covered += v;
    v *= t.player_decay;
    ++n;
  }
  return covered >= dist ? n + 1 : 1000;  // +1: the drift of this cycle was taken off the distance first
}

InterceptPlan plan_intercept(const WorldModel& wm, int max_cycles) {
  InterceptPlan plan;
  if (!wm.ball().known()) return plan;
  const auto& s = wm.self();
  const double reach = wm.kickable_distance() * 0.85;
  for (int n = 0; n <= max_cycles; ++n) {
    const Vec2 b = wm.ball_pos_after(n);
    const int need = cycles_to_reach(wm.server_params(), wm.self_type(), s.pos, s.vel, s.body_deg, s.effort, b, reach);
    if (need <= n) {
      plan = {true, n, b};
      return plan;
    }
  }
  return plan;
}

std::optional<Command> intercept(const WorldModel& wm, int max_cycles) {
  if (wm.ball_kickable()) return std::nullopt;
  const auto plan = plan_intercept(wm, max_cycles);
  const Vec2 target = plan.reachable ? plan.point : wm.ball_pos_after(max_cycles);
  GoToOptions options;
  options.tolerance_m = 0.3;
  options.turn_threshold_deg = 10.0;
  if (auto c = go_to_point(wm, target, options)) return c;
  // On the spot but the ball is not here yet: face it.
  return Command{turn_to_point(wm, wm.ball().pos)};
}

}  // namespace rcss::client::skills
